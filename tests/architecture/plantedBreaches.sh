#!/bin/bash
# The layer check must fail on a planted breach: a copy of the source tree where one observer
# includes a kernel, and a compile command where one observer has a solver folder on its path.
set -u
src=${1:?usage: plantedBreaches.sh SOURCE_DIR}
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/applications/utilities"
cp -r "$src/libsrc" "$tmp/libsrc"
for u in postRDF postG6 postVoronoi postFit; do
    [ -d "$src/applications/utilities/$u" ] && cp -r "$src/applications/utilities/$u" "$tmp/applications/utilities/"
done
status=0
bash "$here/checkLayers.sh" "$tmp" > "$tmp/clean.log" 2>&1 || { echo "the unmodified copy fails:"; cat "$tmp/clean.log"; status=1; }

# 1. an include
sed -i '1i #include "contactForces.H"' "$tmp/libsrc/analysis/observables.C"
if bash "$here/checkLayers.sh" "$tmp" > "$tmp/include.log" 2>&1; then
    echo "a planted #include \"contactForces.H\" in libsrc/analysis/observables.C passed the check"; status=1
elif ! grep -q 'libsrc/analysis/observables.C:1: includes the solver.s libsrc/interactions/.*contactForces.H' "$tmp/include.log"; then
    echo "the planted include failed without naming it:"; cat "$tmp/include.log"; status=1
fi
sed -i '1d' "$tmp/libsrc/analysis/observables.C"

# 2. a link (the solver's include folder on an observer's command line)
cat > "$tmp/compile_commands.json" <<JSON
[
{
  "directory": "$tmp/build",
  "command": "/usr/bin/c++ -I$tmp/libsrc/analysis -I$tmp/libsrc/interactions -O3 -o x.o -c $tmp/libsrc/analysis/observables.C",
  "file": "$tmp/libsrc/analysis/observables.C",
  "output": "x.o"
}
]
JSON
if bash "$here/checkLayers.sh" "$tmp" "$tmp/compile_commands.json" > "$tmp/link.log" 2>&1; then
    echo "a planted link (libsrc/interactions on observables.C's include path) passed the check"; status=1
elif ! grep -q 'libsrc/analysis/observables.C: compiled with libsrc/interactions' "$tmp/link.log"; then
    echo "the planted link failed without naming it:"; cat "$tmp/link.log"; status=1
fi
[ $status -eq 0 ] && echo "plantedBreaches: both planted breaches are caught"
exit $status
