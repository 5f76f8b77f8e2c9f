#!/bin/bash
# tutorials/paper in CI, cheaply: every sweep dictionary of the binaryPack template is read and
# expanded by packSweep (-dry-run: axes, files and entries exist), and the template itself
# runs, shrunk to 40 spheres and 20 us, at eps = 0 (the log must say cohesion is off: zero
# strength on every pair) and at the paper's eps = 10 with kappa (lennardJonesGap on, zeta > 0
# once two spheres are within the cutoff: they start 0-minGap apart in a dense little box).
#   paperTutorialsTest.sh <project dir> <dir of packFoam> <dir of initPack> <dir of packDict>
. "$(dirname "$0")/scriptSetup.sh" paperTutorialsTest "$@"

t=$work/binaryPack
cp -r "$src/tutorials/paper/binaryPack" "$t" || fail "copy"
n=0
for d in "$t"/system/sweepDict.*
do
    out=$(packSweep -case "$t" -dict "$d" -dry-run 2>&1) || fail "$(basename "$d"): $out"
    [ "$(echo "$out" | grep -c '^  \[')" -ge 1 ] || fail "$(basename "$d") lists no case: $out"
    n=$((n + 1))
done
[ $n -ge 6 ] || fail "only $n sweep dictionaries in tutorials/paper/binaryPack/system"

packDict "$t/system/initPackDict" -entry nParticles -set 40 > /dev/null || fail "nParticles"
packDict "$t/constant/geometry" -entry max -set "(30 30 40) [um]" > /dev/null || fail "max"
packDict "$t/system/controlDict" -entry endTime -set "20 [us]" > /dev/null || fail "endTime"
packDict "$t/system/controlDict" -entry writeInterval -set 2e-5 > /dev/null || fail "writeInterval"
for eps in 0 10e-6
do
    c=$work/eps_$eps
    mkdir -p "$c" && cp -r "$t/system" "$t/constant" "$c/"
    packDict "$c/constant/interactionProperties" -entry cohesion/lennardJonesGapCoeffs/epsilon -set "$eps" > /dev/null || fail "epsilon"
    (cd "$c" && initPack > log.initPack 2>&1 && packFoam > log.packFoam 2>&1) || fail "eps $eps: $(tail -20 "$c/log.packFoam" "$c/log.initPack")"
    tail -n 3 "$c/log.packFoam" | grep -q '^End' || fail "eps $eps: packFoam did not end"
    zeta=$(grep -v '^#' "$c/postProcessing/zeta/0/zeta.dat" | tail -1 | cut -f2)
    if [ "$eps" = 0 ]
    then
        grep -q 'zero strength on every pair: off' "$c/log.packFoam" || fail "eps 0: cohesion not reported off"
        [ "$zeta" = 0 ] || fail "eps 0: zeta $zeta"
    else
        grep -q 'Cohesion lennardJonesGap' "$c/log.packFoam" || fail "eps 10e-6: no cohesion in the log"
        awk -v z="$zeta" 'BEGIN { exit !(z > 0) }' || fail "eps 10e-6: zeta $zeta not > 0"
    fi
done
echo "paper tutorials test passed"
