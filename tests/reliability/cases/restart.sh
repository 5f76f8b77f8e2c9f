# Restarts behave exactly as the uninterrupted run; a restart directory that lacks part of
# the state is refused; a case is locked while a run writes it; stop signals write the step.

# bouncingSphere DIR: one sphere pressed into the floor at 0.1 m/s (restart at 1.2 us is the
# deepest compression: the energy is then stored in the contact, and comes back as kinetic
# energy in the rebound).
bouncingSphere()
{
    tinyCase "$1"
    packDict "$1/system/initPackDict" -entry nParticles -set 1 > /dev/null
    packDict "$1/system/initPackDict" -entry region -set "{ min (10 10 0) [um]; max (30 30 8.05) [um]; }" > /dev/null
    packDict "$1/system/initPackDict" -entry initialVelocity -set "{ type uniform; value (0 0 -0.1); }" > /dev/null
    packDict "$1/system/controlDict" -entry endTime -set 4e-6 > /dev/null
    packDict "$1/system/controlDict" -entry writeInterval -set 1.2e-6 > /dev/null
    packDict "$1/system/controlDict" -entry solver/impactSpeed -add 0.1 > /dev/null
    (cd "$1" && initPack > log.initPack 2>&1) || fail "initPack: $(cat "$1/log.initPack")"
}

# sameTimes A B: every time directory of A is in B with identical files.
sameTimes()
{
    local t
    for t in $(cd "$1" && ls -d [0-9]*)
    do
        [ -d "$2/$t" ] || fail "$2 has no time $t (it has: $(cd "$2" && ls -d [0-9]* | tr '\n' ' '))"
        diff -r "$1/$t" "$2/$t" > /dev/null || fail "time $t differs between $1 and $2: $(diff -r "$1/$t" "$2/$t" | head -5)"
    done
}

# The energy guard's baseline is the uninterrupted run's: restarting at the deepest
# compression (K + U_g far below the start, the rest stored in the contact) passes as the
# straight run does, and ends with identical files. Control: without the carried baseline the
# same restart is stopped by the guard (the check can see the difference).
case_restartAtCompressionKeepsTheEnergyBaseline()
{
    bouncingSphere A
    cp -r A B
    (cd A && packFoam > log 2>&1) || fail "straight run: $(tail -5 A/log)"
    packDict B/system/controlDict -entry endTime -set 1.2e-6 > /dev/null
    (cd B && packFoam > log1 2>&1) || fail "first part: $(tail -5 B/log1)"
    [ -f B/1.2e-06/uniform/stabilityGuard ] || fail "no uniform/stabilityGuard in the restart directory"
    cp -r B C
    packDict B/system/controlDict -entry endTime -set 4e-6 > /dev/null
    (cd B && packFoam > log2 2>&1) || fail "the restart failed where the straight run passes: $(tail -8 B/log2)"
    sameTimes A B
    rm C/1.2e-06/uniform/stabilityGuard
    packDict C/system/controlDict -entry endTime -set 4e-6 > /dev/null
    expectFail bash -c 'cd C && packFoam'
    expectMessage "energy grew"
}

# A restart directory (one packFoam wrote: it has force and torque) without U, omega, the
# contact history or uniform/time is refused, naming the missing file; nothing is written.
restartMissing()
{
    tinyCaseWithZero c
    (cd c && packFoam > log.packFoam 2>&1) || fail "run: $(tail -5 c/log.packFoam)"
    packDict c/system/controlDict -entry endTime -set 3e-5 > /dev/null
    rm -f "c/2e-05/$1"
    refusedUnchanged c packFoam
    expectMessage "$(basename "$1") is missing" "2e-05/$1"
}
case_restartWithoutUIsRefused() { restartMissing lagrangian/particles/U; }
case_restartWithoutOmegaIsRefused() { restartMissing lagrangian/particles/omega; }
case_restartWithoutContactHistoryIsRefused() { restartMissing lagrangian/particles/contactHistory; }
case_restartWithoutUniformTimeIsRefused() { restartMissing uniform/time; }
case_restartWithoutCloudPropertiesIsRefused() { restartMissing uniform/lagrangian/particles/cloudProperties; }

# An initial state without U starts at rest, and says so loudly (a safe meaning).
case_initialStateWithoutUWarns()
{
    tinyCaseWithZero c
    rm c/0/lagrangian/particles/U
    expectOk bash -c 'cd c && packFoam'
    expectMessage "Warning" "no U in .*0/lagrangian/particles: every particle starts with zero velocity"
}

# uniform/time whose value does not match the directory's name (a copied time directory) is
# refused rather than silently restarting at another time.
case_uniformTimeContradictingTheNameIsRefused()
{
    tinyCaseWithZero c
    (cd c && packFoam > log.packFoam 2>&1) || fail "run: $(tail -5 c/log.packFoam)"
    mv c/2e-05 c/3e-05
    packDict c/system/controlDict -entry endTime -set 4e-5 > /dev/null
    refusedUnchanged c packFoam
    expectMessage "3e-05/uniform/time" "value" "does not match the directory's name 3e-05"
}

# Two processes on one case: the second refuses with the first one's PID; the case is
# unlocked (no lock file) when the first ends.
case_secondProcessOnALockedCaseIsRefused()
{
    tinyCaseWithZero c
    packDict c/system/controlDict -entry endTime -set 1 > /dev/null
    packDict c/system/controlDict -entry writeInterval -set 1e-3 > /dev/null
    (cd c && exec packFoam > log.first 2>&1) &
    local first=$!
    local k=0
    while [ ! -s c/.packFoam.lock ] && [ $k -lt 600 ]; do sleep 0.1; k=$((k + 1)); done
    [ -s c/.packFoam.lock ] || { kill -9 $first; fail "the first run took no lock in 60 s: $(cat c/log.first)"; }
    expectFail bash -c 'cd c && packFoam'
    kill -9 $first; wait $first 2> /dev/null
    expectMessage "in use" "PID $first" "host $(hostname)"
    # a lock left by a killed process is taken over
    expectOk bash -c 'cd c && packDict system/controlDict -entry endTime -set 3e-5 > /dev/null && packFoam'
    expectMessage "took over"
    [ ! -e c/.packFoam.lock ] || fail "the lock file stays after the run"
}

# SIGTERM: the step is finished and written, exit 143 with a message, no staging folder; the
# written time restarts.
case_sigtermWritesTheCurrentTime()
{
    tinyCaseWithZero c
    packDict c/system/controlDict -entry endTime -set 1 > /dev/null
    packDict c/system/controlDict -entry writeInterval -set 0.5 > /dev/null
    (cd c && exec packFoam > log.packFoam 2>&1) &
    local pid=$! k=0
    while ! grep -q "^Time = " c/log.packFoam 2> /dev/null && [ $k -lt 600 ]; do sleep 0.1; k=$((k + 1)); done
    sleep 0.3
    kill -TERM $pid
    wait $pid
    local status=$?
    [ $status = 143 ] || fail "exit status $status after SIGTERM, not 143: $(tail -5 c/log.packFoam)"
    grep -q "stopped by SIGTERM" c/log.packFoam || fail "no message: $(tail -5 c/log.packFoam)"
    local n
    n=$(cd c && ls -d [0-9]* | grep -vx 0 | wc -l)
    [ "$n" = 1 ] || fail "expected one written time after the signal, found: $(ls c)"
    [ -z "$(cd c && ls -A | grep '^\.' | grep -v '^\.packFoam.lock$')" ] || fail "hidden files left: $(ls -A c)"
    [ ! -e c/.packFoam.lock ] || fail "lock left"
    local t
    t=$(cd c && ls -d [0-9]* | grep -vx 0)
    packDict c/system/controlDict -entry endTime -set "$(packDict "c/$t/uniform/time" -entry value -value)" > /dev/null
    expectOk bash -c 'cd c && packFoam'
    expectMessage "at endTime already"
}

# kill -9 at random moments of a writing run: every time directory on disk is complete, the
# staging folders of the killed runs are removed at the next start, and the run then ends.
case_kill9DuringWritesLeavesCompleteTimes()
{
    tinyCaseWithZero c
    packDict c/system/controlDict -entry endTime -set 2e-4 > /dev/null
    packDict c/system/controlDict -entry writeControl -set timeStep > /dev/null
    packDict c/system/controlDict -entry writeInterval -set 20 > /dev/null
    local k pid
    for k in 1 2 3 4 5
    do
        (cd c && exec packFoam > log.packFoam 2>&1) &
        pid=$!
        sleep "0.$((RANDOM % 5 + 2))"
        kill -9 $pid 2> /dev/null
        wait $pid 2> /dev/null
        local t
        for t in $(cd c && ls -d [0-9]*)
        do
            [ "$t" = 0 ] && continue
            for f in positions U omega d origId typeId force torque contactHistory; do
                [ -s "c/$t/lagrangian/particles/$f" ] || fail "kill $k: time $t lacks $f"
            done
            [ -s "c/$t/uniform/time" ] || fail "kill $k: time $t lacks uniform/time"
        done
    done
    expectOk bash -c 'cd c && packFoam'
    expectMessage "^End"
    local last
    last=$(cd c && ls -d [0-9]* | sort -g | tail -1)
    awk -v t="$last" 'BEGIN {exit !(t >= 2e-4 * (1 - 1e-6))}' || fail "the resumed run ended at $last, before endTime 2e-4"
    [ -z "$(cd c && ls -A | grep '^\.[0-9]')" ] || fail "staging folders left: $(ls -A c)"
}

# A binary field cut short is refused with the file, not read as garbage.
case_truncatedBinaryFieldIsRefused()
{
    tinyCase c
    packDict c/system/controlDict -entry writeFormat -set binary > /dev/null
    (cd c && initPack > log.initPack 2>&1) || fail "initPack: $(tail -3 c/log.initPack)"
    local f=c/0/lagrangian/particles/U
    head -c $(($(stat -c %s $f) - 120)) $f > c/u && mv c/u $f
    refusedUnchanged c packFoam
    expectMessage "0/lagrangian/particles/U"
}

# A misspelt controlDict keyword: a warning naming it and the keyword meant.
case_misspeltKeywordIsNamedWithTheSuggestion()
{
    tinyCaseWithZero c
    sed -i 's/^purgeWrite/purgeWrites/' c/system/controlDict
    expectOk bash -c 'cd c && packFoam -dry-run'
    expectMessage "purgeWrites" "purgeWrite"
}

# -dry-run reads and checks everything and writes nothing.
case_dryRunWritesNothing()
{
    tinyCaseWithZero c
    local before
    before=$(snapshot c)
    expectOk bash -c 'cd c && packFoam -dry-run'
    [ "$before" = "$(snapshot c)" ] || fail "-dry-run changed the case: $(diff <(echo "$before") <(snapshot c))"
}

# An unstable run stops with the particle and the safe deltaT, and keeps the last good time.
case_unstableRunStopsWithADiagnosis()
{
    tinyCaseWithZero c
    packDict c/system/controlDict -entry adjustTimeStep -set no > /dev/null
    packDict c/system/controlDict -entry deltaT -set 2e-6 > /dev/null
    packDict c/system/controlDict -entry timeStepCheck -set warn > /dev/null 2>&1 || true
    packDict c/system/controlDict -entry endTime -set 2e-3 > /dev/null
    expectFail bash -c 'cd c && packFoam'
    expectMessage "unstable|time-step advisor|deltaT"
    local t
    for t in $(cd c && ls -d [0-9]*); do
        grep -qi "nan" "c/$t/lagrangian/particles/positions" && fail "NaN written at $t"
    done
    return 0
}

# settleControl's window below the threshold goes on across a restart: a run stopped in the
# middle of the window and restarted stops at the same time as the uninterrupted run (it
# would otherwise wait for a whole new window), with the same files.
case_settleControlWindowContinuesAcrossARestart()
{
    tinyCase A
    packDict A/system/initPackDict -entry nParticles -set 1 > /dev/null
    packDict A/system/initPackDict -entry region -set "{ min (10 10 0) [um]; max (30 30 8.01) [um]; }" > /dev/null
    packDict A/system/controlDict -entry endTime -set 1e-4 > /dev/null
    packDict A/system/controlDict -entry writeInterval -set 6e-6 > /dev/null
    packDict A/system/controlDict -entry functions -set \
        "{ settle { type settleControl; writeControl runTime; writeInterval 1 [us]; KUgBelow 0.5; duration 10 [us]; } }" > /dev/null
    (cd A && initPack > log.initPack 2>&1) || fail "initPack: $(cat A/log.initPack)"
    cp -r A B
    (cd A && packFoam > log 2>&1) || fail "straight run: $(tail -5 A/log)"
    grep -q "the pile is at rest" A/log || fail "the straight run did not settle: $(tail -5 A/log)"
    packDict B/system/controlDict -entry endTime -set 6e-6 > /dev/null
    (cd B && packFoam > log1 2>&1) || fail "first part: $(tail -5 B/log1)"
    packDict B/system/controlDict -entry endTime -set 1e-4 > /dev/null
    (cd B && packFoam > log2 2>&1) || fail "restart: $(tail -5 B/log2)"
    local ta tb
    ta=$(cd A && ls -d [0-9]* | sort -g | tail -1)
    tb=$(cd B && ls -d [0-9]* | sort -g | tail -1)
    [ "$ta" = "$tb" ] || fail "the straight run stopped at $ta, the restarted one at $tb"
    sameTimes A B
}
