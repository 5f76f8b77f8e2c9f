#!/bin/bash
# OpenFOAM's own tools open every case packFoam ships or writes, unchanged:
#   1. foamDictionary reads every file under system/ and constant/ of every tutorial;
#   2. a tiny case made from the binarySettling tutorial (binary fields, as shipped), set up
#      by initPack and run by packFoam: foamDictionary reads what they wrote (system/,
#      constant/polyMesh/boundary, <time>/uniform/time), foamListTimes lists packFoam's times,
#      foamToVTK converts every time with all particles and their fields;
#   3. a case with no controlDict, fvSchemes or fvSolution (the binaryBox tutorial without
#      them): initPack writes minimal ones and foamListTimes and foamToVTK open it;
#   4. ParaView's OpenFOAM reader loads case.foam of case 2 (all particles and fields of the
#      last time), where pvpython or pvbatch with paraview.simple exists.
# Usage: openfoamToolsTest.sh <project dir> <dir of packFoam> <dir of initPack> <dir of packDict>
# Exit 77 (skipped) when no OpenFOAM is found: foamDictionary on PATH, or an etc/bashrc at
# $OPENFOAM_BASHRC, /usr/share/openfoam (Debian's package), /usr/lib/openfoam/openfoam*,
# /opt/openfoam*.
set -u
src=$1
export PACKFOAM_PROJECT_DIR=$src PACKFOAM_ETC=$src/etc OMP_NUM_THREADS=1
work=$(mktemp -d /tmp/openfoamTools.XXXXXX)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
ok() { echo "ok    $*"; }

if ! command -v foamDictionary > /dev/null 2>&1; then
    for rc in ${OPENFOAM_BASHRC:-} /usr/share/openfoam/etc/bashrc /usr/lib/openfoam/openfoam*/etc/bashrc /opt/openfoam*/etc/bashrc; do
        [ -f "$rc" ] || continue
        # Debian's bashrc complains about helper scripts it does not ship; the tools work.
        set +u; . "$rc" > /dev/null 2>&1; set -u
        command -v foamDictionary > /dev/null 2>&1 && break
    done
fi
if ! command -v foamDictionary > /dev/null 2>&1; then
    echo "SKIP: no OpenFOAM found (foamDictionary not on PATH, no etc/bashrc in the usual places)"
    exit 77
fi
# OpenFOAM's tools need its etc/ (controlDict); Debian's package has it in /usr/share/openfoam.
[ -n "${WM_PROJECT_DIR:-}" ] || { [ -d /usr/share/openfoam/etc ] && export WM_PROJECT_DIR=/usr/share/openfoam; }
# packFoam's executables first (after OpenFOAM's bashrc, which rewrites PATH).
export PATH="$(realpath "$2"):$(realpath "$3"):$(realpath "$4"):$PATH"
echo "OpenFOAM: $(command -v foamDictionary) (WM_PROJECT_DIR=${WM_PROJECT_DIR:-unset}, version ${WM_PROJECT_VERSION:-unknown})"

# foam TOOL ARGS...: runs an OpenFOAM tool, its output in $work/foam.log; status as the tool's.
foam() { "$@" > "$work/foam.log" 2>&1; }
lastLines() { grep -v '^ *$' "$work/foam.log" | tail -8 | sed 's/^/      /'; }
dictOk() # FILE: foamDictionary reads it
{
    if foam foamDictionary "$1"; then ok "foamDictionary ${1#"$src"/}"; else fail "foamDictionary $1"; lastLines; fi
}

# -- 1. Every tutorial dictionary ---------------------------------------------------------
n=0
while IFS= read -r f; do
    dictOk "$f"
    n=$((n + 1))
done < <(find "$src/tutorials" \( -path '*/system/*' -o -path '*/constant/*' \) -type f \
              -not -path '*/polyMesh/*' -not -path '*/VTK/*' | sort)
[ "$n" -gt 30 ] || fail "only $n tutorial dictionaries found"

# -- 2. A tiny case initPack'ed and run by packFoam ---------------------------------------
c=$work/tiny
mkdir -p "$c"
cp -r "$src/tutorials/packFoam/binarySettling/system" "$src/tutorials/packFoam/binarySettling/constant" "$c/"
packDict "$c/system/initPackDict" -entry nParticles -set 24 > /dev/null || fail "packDict nParticles"
packDict "$c/constant/geometry" -entry max -set "(40 40 60) [um]" > /dev/null || fail "packDict max"
packDict "$c/system/controlDict" -entry endTime -set 2e-5 > /dev/null || fail "packDict endTime"
packDict "$c/system/controlDict" -entry writeInterval -set 1e-5 > /dev/null || fail "packDict writeInterval"
packDict "$c/system/controlDict" -entry solver/nThreads -add 1 > /dev/null || fail "packDict nThreads"
(cd "$c" && initPack > log.initPack 2>&1) || { fail "initPack"; tail "$c/log.initPack"; }
(cd "$c" && packFoam > log.packFoam 2>&1) || { fail "packFoam"; tail "$c/log.packFoam"; }
grep -q "Warning" "$c/log.packFoam" && { fail "packFoam warned on the tutorial's controlDict"; grep -A3 Warning "$c/log.packFoam"; }

while IFS= read -r f; do
    dictOk "$f"
done < <(find "$c/system" "$c/constant" "$c"/*/uniform -type f -not -name points -not -name faces \
              -not -name owner -not -name neighbour | sort)
if foam foamListTimes -case "$c"; then
    times=$(grep -E '^[0-9.e+-]+$' "$work/foam.log" | tr '\n' ' ')
    [ "$times" = "1e-05 2e-05 " ] && ok "foamListTimes: $times" || fail "foamListTimes listed '$times', expected '1e-05 2e-05 '"
else
    fail "foamListTimes"; lastLines
fi
if foam foamToVTK -case "$c" -name VTK.openfoam; then
    echo "OpenFOAM $(grep -m1 '^Build' "$work/foam.log" || echo 'build: unknown')"
    nv=$(find "$c/VTK.openfoam/lagrangian/particles" -name '*.vtp' 2> /dev/null | wc -l)
    [ "$nv" = 3 ] && ok "foamToVTK: 3 times of the cloud" || fail "foamToVTK wrote $nv particle files, expected 3"
    for v in "$c"/VTK.openfoam/lagrangian/particles/*.vtp; do
        grep -q "NumberOfPoints='24'\|NumberOfPoints=\"24\"" "$v" || fail "foamToVTK: $v does not hold 24 particles"
    done
    grep -q "label: origId typeId" "$work/foam.log" || fail "foamToVTK did not read origId and typeId"
    grep -q "scalar: d" "$work/foam.log" || fail "foamToVTK did not read d"
    grep -q "vector: U force omega torque" "$work/foam.log" || fail "foamToVTK did not read U force omega torque"
    ! grep -qi "warning\|error" "$work/foam.log" || { fail "foamToVTK warned"; grep -i -A3 "warning\|error" "$work/foam.log"; }
else
    fail "foamToVTK"; lastLines
fi

# -- 3. A case without the files OpenFOAM needs: initPack writes them ---------------------
b=$work/bare
mkdir -p "$b"
cp -r "$src/tutorials/initPack/binaryBox/system" "$src/tutorials/initPack/binaryBox/constant" "$b/"
rm -f "$b/system/controlDict" "$b/system/fvSchemes" "$b/system/fvSolution"
packDict "$b/system/initPackDict" -entry nParticles -set 50 > /dev/null || fail "packDict nParticles (bare)"
(cd "$b" && initPack > log.initPack 2>&1) || { fail "initPack (bare)"; tail "$b/log.initPack"; }
for f in controlDict fvSchemes fvSolution; do
    [ -f "$b/system/$f" ] && dictOk "$b/system/$f" || fail "initPack wrote no system/$f"
done
if foam foamListTimes -case "$b" -withZero; then
    [ "$(grep -E '^[0-9.e+-]+$' "$work/foam.log" | tr '\n' ' ')" = "0 " ] && ok "foamListTimes -withZero (bare): 0" \
        || { fail "foamListTimes -withZero (bare)"; lastLines; }
else
    fail "foamListTimes (bare)"; lastLines
fi
if foam foamToVTK -case "$b" -name VTK.openfoam; then
    grep -q "NumberOfPoints='50'\|NumberOfPoints=\"50\"" "$b"/VTK.openfoam/lagrangian/particles/*_0.vtp \
        && ok "foamToVTK (bare): 50 particles at time 0" || fail "foamToVTK (bare): not 50 particles"
else
    fail "foamToVTK (bare)"; lastLines
fi
# packFoam runs on initPack's controlDict (endTime 0: nothing to do, no error).
for f in g particleProperties interactionProperties; do cp "$src/tutorials/packFoam/binarySettling/constant/$f" "$b/constant/"; done
(cd "$b" && packFoam > log.packFoam 2>&1) && ok "packFoam reads initPack's minimal controlDict" \
    || { fail "packFoam on initPack's minimal controlDict"; tail -5 "$b/log.packFoam"; }

# -- 4. ParaView's OpenFOAM reader (pvpython, or pvbatch: Debian's paraview + python3-paraview)
pv=$(command -v pvpython || command -v pvbatch || true)
if [ -n "$pv" ] && echo "import paraview.simple" > "$work/probe.py" && "$pv" "$work/probe.py" > /dev/null 2>&1; then
    cat > "$work/reader.py" << EOF
from paraview.simple import OpenFOAMReader
r = OpenFOAMReader(FileName="$c/case.foam")
r.UpdatePipelineInformation()
r.MeshRegions = ["lagrangian/particles"]
r.UpdatePipelineInformation()
times = list(r.TimestepValues)
r.UpdatePipeline(times[-1])
print("times", times, "points", r.GetDataInformation().GetNumberOfPoints(), "arrays", sorted(r.PointData.keys()))
EOF
    if "$pv" "$work/reader.py" > "$work/pv.log" 2>&1 \
       && grep -q "points 24 arrays \['U', 'd', 'force', 'omega', 'origId', 'torque', 'typeId'\]" "$work/pv.log"; then
        ok "ParaView OpenFOAMReader ($(basename "$pv")): $(grep times "$work/pv.log")"
    else
        fail "ParaView OpenFOAMReader ($pv)"; tail -5 "$work/pv.log"
    fi
else
    echo "note  no pvpython or pvbatch with paraview.simple: ParaView's OpenFOAM reader not checked"
fi

[ "$failures" = 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "all OpenFOAM tools opened the cases"
