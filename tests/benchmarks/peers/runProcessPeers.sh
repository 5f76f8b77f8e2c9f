#!/bin/bash
# Whole processes side by side: the `packFoam` executable on a case against `lmp` (LAMMPS,
# in.lammps / in.lammpsCohesion) on the same state, for the same steps at the same dt,
# interleaved (packFoam, LAMMPS, packFoam, LAMMPS, ...), each timed from exec to exit by
# /usr/bin/time: start-up, reading the state, the steps and the final write included.
# Medians of the repetitions and the median of the per-repetition ratios.
#
#   runProcessPeers.sh -D <time directory> [-b <bin dir with packFoam>] [-n steps] [-r reps]
#                      [-c cutoff | -c off] [-k updateInterval] [-t threads] [-w work]
#
#   -D  a packFoam time directory (its case's constant/ and system/ are used), e.g. a settled
#       state of tutorials/packFoam/binarySettling
#   -c  the cohesion cutoff rc/(Ri+Rj) (bondNumber 1 on every species pair, walls off, plain
#       cutoff, default skin: solverBenchmark's cohesion scene), or `off` for contacts only
#   -t  OpenMP threads for packFoam (solver { nThreads }) and MPI ranks for LAMMPS
# Writes <work>/results.txt (one row per run) and prints the medians with the load average.
# Not run by CI: it needs lmp (apt-get install --no-install-recommends lammps).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
bin=$root/platforms/bin
steps=2000
reps=5
cutoff=3
interval=1
threads=1
work=/tmp/packFoamProcessPeers
state=""
while getopts "D:b:n:r:c:k:t:w:" o; do
    case $o in
        D) state=$OPTARG ;;
        b) bin=$OPTARG ;;
        n) steps=$OPTARG ;;
        r) reps=$OPTARG ;;
        c) cutoff=$OPTARG ;;
        k) interval=$OPTARG ;;
        t) threads=$OPTARG ;;
        w) work=$OPTARG ;;
        *) sed -n '2,17p' "$0"; exit 1 ;;
    esac
done
[ -n "$state" ] || { echo "runProcessPeers.sh: -D <time directory> is required"; exit 1; }
[ -x "$bin/packFoam" ] || { echo "runProcessPeers.sh: no packFoam in $bin (-b)"; exit 1; }
command -v lmp > /dev/null || { echo "runProcessPeers.sh: lmp not found (apt-get install --no-install-recommends lammps)"; exit 1; }
state=$(cd "$state" && pwd)
src=$(cd "$state/.." && pwd)
t0=$(basename "$state")
rm -rf "$work"
mkdir -p "$work"
work=$(cd "$work" && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none

# LAMMPS's scene from the same state (packFoamToPeers.py: matched contact model; Eq 9 tables).
if [ "$cutoff" = off ]; then
    /usr/bin/python3 "$here/packFoamToPeers.py" "$state" "$work/lammps" > "$work/model.txt"
    lammpsIn=$here/in.lammps
else
    /usr/bin/python3 "$here/packFoamToPeers.py" "$state" "$work/lammps" --cutoff "$cutoff" > "$work/model.txt"
    lammpsIn=$here/in.lammpsCohesion
fi
n=$(sed -n 's/^ *\([0-9]*\) atoms$/\1/p' "$work/lammps/data.lammps")

# packFoam's case: the state, constant/ and system/, cohesion as in the benchmark scene.
template=$work/case
mkdir -p "$template"
cp -r "$src/constant" "$src/system" "$template/"
cp -r "$state" "$template/$t0"
dt=$(cd "$template" && "$bin/packFoam" -dry-run 2>&1 | sed -n 's/.*dt <= \([0-9.e+-]*\).*/\1/p' | head -1)
[ -n "$dt" ] || { echo "runProcessPeers.sh: no advisor dt from packFoam -dry-run"; exit 1; }
if [ "$cutoff" != off ]; then
    cat >> "$template/constant/interactionProperties" <<EOF

cohesion
{
    type        lennardJonesGap;
    lennardJonesGapCoeffs
    {
        bondNumber      1;
        cutoff          $cutoff;
        updateInterval  $interval;
    }
}
EOF
fi
end=$(/usr/bin/python3 -c "print(repr($t0 + $steps * $dt))")
set_() { # set an entry, or add it when the case has none
    "$bin/packDict" "$template/system/controlDict" -entry "$1" -set "$2" > /dev/null 2>&1 ||
        "$bin/packDict" "$template/system/controlDict" -entry "$1" -add "$2" > /dev/null
}
set_ startFrom latestTime
set_ endTime "$end"
set_ deltaT "$dt"
set_ adjustTimeStep no
set_ timeStepCheck warn # cohesion lowers the advisor's limit: both codes run the contact-only dt
set_ writeControl timeStep
set_ writeInterval "$steps"
set_ solver/nThreads "$threads"
set_ solver/reportInterval "$steps"

load1() { cut -d' ' -f1 /proc/loadavg; }
lmpRun=(lmp)
[ "$threads" = 1 ] || lmpRun=(mpirun -np "$threads" --bind-to none --oversubscribe lmp)
results=$work/results.txt
: > "$results"
echo "dt = $dt s, $steps steps, $reps repetitions, cutoff $cutoff, k $interval, $threads thread(s)/rank(s), $n particles"
for rep in $(seq 1 "$reps"); do
    run=$work/run.$rep
    rm -rf "$run"
    cp -r "$template" "$run"
    l=$(load1)
    (cd "$run" && /usr/bin/time -f "%e %U %S" -o time.txt "$bin/packFoam" -noFunctionObjects > log.packFoam 2>&1) ||
        { tail "$run/log.packFoam"; exit 1; }
    echo "packFoam $rep $(cat "$run/time.txt") $l" | tee -a "$results"
    l=$(load1)
    (cd "$work/lammps" && /usr/bin/time -f "%e %U %S" -o time.txt "${lmpRun[@]}" -var dir . -var steps "$steps" -var dt "$dt" \
         -in "$lammpsIn" -log lammps.log -screen none) || { tail "$work/lammps/lammps.log"; exit 1; }
    echo "LAMMPS $rep $(cat "$work/lammps/time.txt") $l" | tee -a "$results"
done

/usr/bin/python3 - "$results" "$steps" "$n" <<'PYEOF'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
steps, n = int(sys.argv[2]), int(sys.argv[3])
runs = {}
for code, rep, wall, user, system, load in rows:
    runs.setdefault(code, {})[int(rep)] = (float(wall), float(user) + float(system), float(load))
ps = steps * n
for code, r in runs.items():
    walls = [w for w, c, l in r.values()]
    cpus = [c for w, c, l in r.values()]
    loads = [l for w, c, l in r.values()]
    print(f"{code:9s} wall {statistics.median(walls):8.3f} s ({statistics.median(walls) / ps * 1e6:.4f} us per particle-step), "
          f"CPU {statistics.median(cpus):8.3f} s, n {len(walls)}, load {min(loads)}-{max(loads)}")
reps = sorted(set(runs["packFoam"]) & set(runs["LAMMPS"]))
ratios = [runs["LAMMPS"][k][0] / runs["packFoam"][k][0] for k in reps]
print(f"LAMMPS / packFoam wall: median {statistics.median(ratios):.2f} [{min(ratios):.2f}-{max(ratios):.2f}] over {len(reps)} pairs")
PYEOF
