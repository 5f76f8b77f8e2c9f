#!/bin/bash
# Side-by-side timing of packFoam, LIGGGHTS and LAMMPS on the same scenes (not run by CI).
#
#   tests/benchmarks/peers/runPeers.sh -d <dilute timeDir> -D <dense timeDir> \
#       [-b <build dir>] [-n steps] [-r repetitions] [-p "1 2"] [-w work dir]
#
# For every repetition, scene and process/thread count the three codes run back to back
# (packFoam: solverBenchmark's step/<scene>/threads:<p>, one repetition of `steps` steps;
# LIGGGHTS / LAMMPS: `steps` steps of in.liggghts / in.lammps, MPI with p ranks split
# along x), so they see the same machine load. Each line of <work>/results.txt:
#   code scene p rep seconds us_per_particle_step load1
# and a summary of medians and ratios is printed at the end.
# packFoam runs its OpenMP threads with OMP_WAIT_POLICY=passive and MPI ranks yield when
# idle (see below). Needs: liggghts, lmp (Debian packages liggghts, lammps), mpirun for p > 1, /usr/bin/python3.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
build=$root/build-bench
steps=2000
reps=5
procs="1 2"
work=/tmp/packFoamPeers
dilute=""
dense=""
dt=""
while getopts "d:D:b:n:r:p:w:t:" o; do
    case $o in
        d) dilute=$OPTARG ;;
        D) dense=$OPTARG ;;
        b) build=$OPTARG ;;
        n) steps=$OPTARG ;;
        r) reps=$OPTARG ;;
        p) procs=$OPTARG ;;
        w) work=$OPTARG ;;
        t) dt=$OPTARG ;;
        *) sed -n '2,16p' "$0"; exit 1 ;;
    esac
done
[ -n "$dilute" ] || { echo "runPeers.sh: -d <dilute time directory> is required"; exit 1; }
mkdir -p "$work"
bench=$build/tests/benchmarks/solverBenchmark
caseDir=$(cd "$dilute/.." && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
# On a shared machine, spinning waits (OpenMP barriers, MPI polling) cost a scheduler slice
# whenever the partner thread/rank is descheduled: measured 50x slower on our 2-core box.
# Both sides therefore sleep when idle (override by exporting OMP_WAIT_POLICY yourself).
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive} OMPI_MCA_mpi_yield_when_idle=1

scenes="dilute"
/usr/bin/python3 "$here/packFoamToPeers.py" "$dilute" "$work/dilute" > "$work/dilute.model.txt"
if [ -n "$dense" ]; then
    scenes="dilute dense"
    /usr/bin/python3 "$here/packFoamToPeers.py" "$dense" "$work/dense" > "$work/dense.model.txt"
fi
cat "$work/dilute.model.txt"

# dt: the packFoam advisor's (solverBenchmark prints it), unless given with -t.
if [ -z "$dt" ]; then
    dt=$("$bench" --case="$caseDir" --dilute="$dilute" --benchmark_filter=NONE 2>/dev/null |
         sed -n 's/.*dt \([0-9.e+-]*\) s (advisor).*/\1/p')
fi
echo "dt = $dt s, $steps steps, $reps repetitions, p in {$procs}, scenes: $scenes, OMP_WAIT_POLICY=$OMP_WAIT_POLICY"

mpi() { # p command...
    local p=$1; shift
    if [ "$p" = 1 ]; then "$@"; else mpirun -np "$p" --bind-to none --oversubscribe "$@"; fi
}
load1() { cut -d' ' -f1 /proc/loadavg; }
loop_time() { sed -n 's/^Loop time of \([0-9.e+-]*\) on.*/\1/p' "$1" | tail -1; }

results=$work/results.txt
: > "$results"
for rep in $(seq 1 "$reps"); do
    for scene in $scenes; do
        tdir=$dilute; [ "$scene" = dense ] && tdir=$dense
        for p in $procs; do
            # packFoam
            l=$(load1)
            out=$("$bench" --case="$caseDir" --dilute="$dilute" ${dense:+--dense="$dense"} --steps="$steps" \
                  --benchmark_filter="^step/$scene/threads:$p/" 2>/dev/null)
            us=$(echo "$out" | sed -n 's/.*us_per_pstep=\([0-9.e+-]*\).*/\1/p' | head -1)
            s=$(/usr/bin/python3 -c "print($us*$steps*5000e-6)")
            echo "packFoam $scene $p $rep $s $us $l" | tee -a "$results"
            # LIGGGHTS
            l=$(load1)
            log=$work/$scene/liggghts.p$p.log
            (cd "$work/$scene" && mpi "$p" liggghts -var dir . -var steps "$steps" -var dt "$dt" \
                 -in "$here/in.liggghts" -log "$log" -screen none) || echo "LIGGGHTS failed: $log"
            s=$(loop_time "$log"); n=$(sed -n 's/^ *\([0-9]*\) atoms$/\1/p' "$work/$scene/data.lammps")
            echo "LIGGGHTS $scene $p $rep $s $(/usr/bin/python3 -c "print($s/($steps*$n)*1e6)") $l" | tee -a "$results"
            # LAMMPS
            l=$(load1)
            log=$work/$scene/lammps.p$p.log
            (cd "$work/$scene" && mpi "$p" lmp -var dir . -var steps "$steps" -var dt "$dt" \
                 -in "$here/in.lammps" -log "$log" -screen none) || echo "LAMMPS failed: $log"
            s=$(loop_time "$log")
            echo "LAMMPS $scene $p $rep $s $(/usr/bin/python3 -c "print($s/($steps*$n)*1e6)") $l" | tee -a "$results"
        done
    done
done

/usr/bin/python3 - "$results" <<'EOF'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1]) if l.strip()]
med = {}
for code, scene, p, rep, s, us, load in rows:
    med.setdefault((code, scene, p), []).append((float(us), float(load)))
print('\nmedians (us per particle-step; load = median 1-min load average at start):')
print('%-8s %-7s %2s %10s %6s %14s' % ('code', 'scene', 'p', 'us/p-step', 'load', 'peer/packFoam'))
for (code, scene, p), v in sorted(med.items(), key=lambda kv: (kv[0][1], kv[0][2], kv[0][0])):
    us = statistics.median(x for x, _ in v)
    load = statistics.median(l for _, l in v)
    ref = statistics.median(x for x, _ in med[('packFoam', scene, p)])
    print('%-8s %-7s %2s %10.4f %6.2f %14.2f' % (code, scene, p, us, load, us / ref))
EOF
