#!/bin/bash
# packSweep on a tiny sweep (2 values of p x 2 seeds, 24 spheres, 20 us of settling): the
# cases, the entries they got (checked independently: the number of small spheres initPack
# wrote equals p N), results.dat, skipping finished cases, resuming a killed one from its
# latest time, the SLURM script, and a bad axis entry refused with the file and the entry.
#   packSweepTest.sh <project dir> <dir of packFoam> <dir of initPack> <dir of packDict>
. "$(dirname "$0")/scriptSetup.sh" packSweepTest "$@"

# the template: the reliability catalogue's tiny case (24 spheres, 20 us, ascii)
. "$src/tests/reliability/lib.sh"
t=$work/template
tinyCase "$t"
cat > "$t/system/sweepDict" << 'DICT'
output   "../sweep";
jobs     2;
commands (initPack packFoam);
collect  (phi energy);
axes
{
    p    { file system/initPackDict; entry distribution/binaryCoeffs/p; values (0.25 0.75); }
    seed { file system/initPackDict; entry seed; values (1 2); }
}
DICT

# dry run: four cases, nothing written
out=$(packSweep -case "$t" -dry-run) || fail "dry run: $out"
[ "$(echo "$out" | grep -c '^  \[')" = 4 ] || fail "dry run lists $(echo "$out" | grep -c '^  \[') cases, not 4: $out"
[ ! -d "$work/sweep" ] || fail "dry run wrote $work/sweep"
# -values replaces an axis's values; -dict reads another sweep dictionary; a wrong axis is refused
out=$(packSweep -case "$t" -values seed "7" -dry-run) || fail "-values: $out"
[ "$(echo "$out" | grep -c '^  \[')" = 2 ] && echo "$out" | grep -q 'p_0.75_seed_7' || fail "-values seed 7: $out"
cp "$t/system/sweepDict" "$work/otherSweepDict"
sed -i 's#values (0.25 0.75);#values (0.5);#' "$work/otherSweepDict"
out=$(packSweep -case "$t" -dict "$work/otherSweepDict" -dry-run) || fail "-dict: $out"
[ "$(echo "$out" | grep -c '^  \[')" = 2 ] && echo "$out" | grep -q 'p_0.5_seed_2' || fail "-dict: $out"
err=$(packSweep -case "$t" -values sed "1" -dry-run 2>&1) && fail "-values with a wrong axis accepted"
echo "$err" | grep -q "no axis 'sed'.*(axes: p seed)" || fail "-values error message: $err"

# the sweep
packSweep -case "$t" > "$work/run1.log" 2>&1 || { cat "$work/run1.log"; fail "sweep failed"; }
for c in p_0.25_seed_1 p_0.25_seed_2 p_0.75_seed_1 p_0.75_seed_2
do
    d=$work/sweep/$c
    [ -f "$d/done" ] || fail "$c not done"
    grep -q '^version' "$d/provenance" && grep -q '^host' "$d/provenance" && grep -q "^parameters p=" "$d/provenance" \
        || fail "$c provenance incomplete: $(cat "$d/provenance")"
    p=$(packDict "$d/system/initPackDict" -entry distribution/binaryCoeffs/p -value)
    s=$(packDict "$d/system/initPackDict" -entry seed -value)
    [ "$c" = "p_${p}_seed_$s" ] || fail "$c has p $p seed $s"
    # independent check of the entry: initPack (sampling exact) wrote p N small spheres (typeId 1)
    small=$(awk '/^\(/ {on = 1; next} /^\)/ {on = 0} on && $1 == 1 {n++} END {print n + 0}' "$d/0/lagrangian/particles/typeId")
    [ "$small" = "$(awk "BEGIN {print $p * 24}")" ] || fail "$c: $small small spheres for p = $p (expected $(awk "BEGIN {print $p * 24}"))"
    [ -d "$d/2e-05" ] || fail "$c has no final time 2e-05: $(ls "$d")"
done
r=$work/sweep/results.dat
[ -f "$r" ] || fail "no results.dat"
head -2 "$r" | tail -1 | grep -q '^# p seed phi:phi phi:solidVolume' || fail "results header: $(head -2 "$r")"
grep -q 'energy:K/Ug' "$r" && grep -q 'wallTime_\[s\]' "$r" || fail "results header lacks energy:K/Ug or wallTime: $(head -2 "$r")"
[ "$(grep -vc '^#' "$r")" = 4 ] || fail "results has $(grep -vc '^#' "$r") rows"
# the phi column of a row is the last row of that case's phi series
row=$(grep '^0.75 2 ' "$r") || fail "no row for p 0.75 seed 2"
phiLast=$(grep -v '^#' "$work/sweep/p_0.75_seed_2/postProcessing/phi/0/phi.dat" | tail -1 | cut -f2)
[ "$(echo "$row" | cut -d' ' -f3)" = "$phiLast" ] || fail "row phi $(echo "$row" | cut -d' ' -f3) != series $phiLast"

# a second run skips everything
packSweep -case "$t" > "$work/run2.log" 2>&1 || fail "second run failed"
[ "$(grep -c 'done already, skipped' "$work/run2.log")" = 4 ] || fail "second run did not skip: $(cat "$work/run2.log")"

# a killed case (no done, latest time gone, log cut before End) resumes from its latest time
k=$work/sweep/p_0.25_seed_1
rm -f "$k/done"
rm -rf "$k/2e-05"
before=$(stat -c %Y.%y "$k/0/lagrangian/particles/positions")
sed -i '/^End/d' "$k/log.packFoam"
packSweep -case "$t" > "$work/run3.log" 2>&1 || { cat "$work/run3.log"; fail "resume failed"; }
[ "$(grep -c 'done already, skipped' "$work/run3.log")" = 3 ] || fail "resume reran finished cases: $(cat "$work/run3.log")"
grep -q 'Starting time loop at t = 1e-05' "$k/log.packFoam" || fail "packFoam did not restart from 1e-05: $(grep 'Starting time loop' "$k/log.packFoam")"
[ -d "$k/2e-05" ] && [ -f "$k/done" ] || fail "resumed case not finished"
[ "$(stat -c %Y.%y "$k/0/lagrangian/particles/positions")" = "$before" ] || fail "initPack ran again (time 0 rewritten)"

# SLURM job array
packSweep -case "$t" -slurm > /dev/null || fail "-slurm"
grep -q '^#SBATCH --array=0-3' "$work/sweep/packSweep.slurm" || fail "slurm script: $(cat "$work/sweep/packSweep.slurm")"

# a bad axis entry is refused, naming the file and the entry
sed -i 's#entry seed;#entry sed;#' "$t/system/sweepDict"
err=$(packSweep -case "$t" -dry-run 2>&1) && fail "bad entry accepted"
echo "$err" | grep -q "axes/seed/entry: 'sed' is not an entry of system/initPackDict" || fail "error message: $err"
echo "packSweep test passed"
