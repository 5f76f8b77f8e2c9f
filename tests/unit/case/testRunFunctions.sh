#!/bin/bash
# Facts checked: runApplication writes log.<app>[.<suffix>], returns the application's
# exit status, refuses (status 0, application not run) when the log exists unless -o;
# getApplication reads controlDict; cleanCase removes time dirs, staging dirs, logs,
# postProcessing and VTK, removes 0 unless 0.orig exists, and keeps constant/system/0.orig.
# Usage: testRunFunctions.sh SOURCE_DIR
set -u
src=$1
. "$src/bin/tools/RunFunctions"
. "$src/bin/tools/CleanFunctions"
fail() { echo "FAIL: $*"; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
mkdir -p system constant
printf 'application     packFoam; // the solver\nendTime 1;\n' > system/controlDict

[ "$(getApplication)" = packFoam ] || fail "getApplication gave '$(getApplication)'"

runApplication echo hello > /dev/null || fail "runApplication echo failed"
[ "$(cat log.echo)" = hello ] || fail "log.echo has '$(cat log.echo)'"
runApplication echo again > /dev/null; rc=$?
[ $rc -eq 0 ] || fail "refusal returned $rc"
[ "$(cat log.echo)" = hello ] || fail "refused run overwrote the log"
runApplication -o echo again > /dev/null
[ "$(cat log.echo)" = again ] || fail "-o did not re-run"
runApplication -s 2 echo two > /dev/null
[ "$(cat log.echo.2)" = two ] || fail "-s suffix log missing"
runApplication -a echo more > /dev/null
[ "$(tail -n 1 log.echo)" = more ] || fail "-a did not append"
runApplication sh -c 'echo oops 1>&2; exit 3' 2> /dev/null; rc=$?
[ $rc -eq 3 ] || fail "exit status $rc instead of 3"
grep -q oops log.sh || fail "stderr not in the log"

mkdir -p 0 0.001 1e-05 10 .0.002.writing-123 postProcessing/rdf VTK 0.orig notATime 1.5e
touch constant/g
cleanTimeDirectories
[ -d 0 ] || fail "cleanTimeDirectories removed 0"
for d in 0.001 1e-05 10 .0.002.writing-123; do [ ! -e "$d" ] || fail "$d not removed"; done
[ -d notATime ] && [ -d 1.5e ] || fail "removed a directory that is no time"

mkdir -p 0.5
cleanCase
[ -d 0 ] || fail "cleanCase removed 0 although 0.orig exists"
rm -rf 0.orig
cleanCase
for d in 0 0.5 postProcessing VTK log.echo log.sh; do [ ! -e "$d" ] || fail "cleanCase left $d"; done
[ -f constant/g ] && [ -f system/controlDict ] || fail "cleanCase touched constant or system"
echo "RunFunctions/CleanFunctions: all checks passed"
