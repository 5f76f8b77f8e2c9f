# Steering a run as OpenFOAM's users do: system/controlDict edited during the run
# (runTimeModifiable) is re-read at the next progress report; a typo in the edit never
# kills the run; restarting from an earlier time says what happens to the later output.

# longRun DIR: tinyCaseWithZero with endTime 1 s (never reached here), writes every 0.5 s,
# a report every 200 steps; starts packFoam in the background ($pid) and waits for the
# first progress report.
longRun()
{
    tinyCaseWithZero "$1"
    packDict "$1/system/controlDict" -entry endTime -set 1 > /dev/null
    packDict "$1/system/controlDict" -entry writeInterval -set 0.5 > /dev/null
    packDict "$1/system/controlDict" -entry solver/reportInterval -set 200 > /dev/null
    (cd "$1" && exec packFoam > log.packFoam 2>&1) &
    pid=$!
    waitForLog "$1/log.packFoam" "^Time = "
}

# waitForLog FILE REGEX: up to 60 s for a line matching REGEX in FILE.
waitForLog()
{
    local k=0
    while ! grep -Eq -- "$2" "$1" 2> /dev/null && [ $k -lt 600 ]; do sleep 0.1; k=$((k + 1)); done
    grep -Eq -- "$2" "$1" || { kill -9 $pid 2> /dev/null; fail "no '$2' in $1 after 60 s: $(tail -5 "$1")"; }
}

# waitForExit: up to 60 s for $pid to end; sets $status.
waitForExit()
{
    local k=0
    while kill -0 $pid 2> /dev/null && [ $k -lt 600 ]; do sleep 0.1; k=$((k + 1)); done
    kill -0 $pid 2> /dev/null && { kill -9 $pid; fail "the run did not stop within 60 s of the edit"; }
    wait $pid
    status=$?
}

# stopAt writeNow edited in during the run: the run writes the step of the next report, says
# why and exits 0. An edit that does not parse before it is warned about, and the run goes on
# with its settings.
case_stopAtWriteNowEditedDuringRun()
{
    local pid status
    longRun c
    cp c/system/controlDict good
    sed -i 's/^endTime .*/endTime 1 ((;/' c/system/controlDict
    waitForLog c/log.packFoam "cannot be read"
    kill -0 $pid 2> /dev/null || fail "a controlDict that does not parse killed the run: $(tail -8 c/log.packFoam)"
    grep -q "the run goes on with the settings it had" c/log.packFoam || fail "no 'goes on' in: $(tail -8 c/log.packFoam)"
    cp good c/system/controlDict.new
    packDict c/system/controlDict.new -entry stopAt -set writeNow > /dev/null
    mv c/system/controlDict.new c/system/controlDict
    waitForExit
    [ "$status" = 0 ] || fail "exit status $status after stopAt writeNow: $(tail -8 c/log.packFoam)"
    grep -q "stopAt writeNow (was endTime)" c/log.packFoam || fail "the log does not name the edit: $(tail -12 c/log.packFoam)"
    local line t
    line=$(grep "^stopAt writeNow in .*controlDict: the run ends at t = " c/log.packFoam) \
        || fail "no line saying why the run ended: $(tail -12 c/log.packFoam)"
    t=$(printf '%s\n' "$line" | sed 's/.*the run ends at t = \([^ ]*\) s.*/\1/')
    [ -d "c/$t" ] || fail "the time $t the log names was not written: $(ls c)"
    [ "$(cd c && ls -d [0-9]* | grep -vx 0)" = "$t" ] || fail "expected only time $t written, found: $(ls c)"
    grep -q "^End" c/log.packFoam || fail "no End: $(tail -5 c/log.packFoam)"
    [ ! -e c/.packFoam.lock ] || fail "lock left"
    # Control: without the edit the run would have gone on (endTime 1 s).
    awk -v t="$t" 'BEGIN { exit !(t < 0.5) }' || fail "stopped at $t, not early"
}

# endTime lowered below the current time during the run: the run ends at the next report,
# writes that step and exits 0; runTimeModifiable no leaves the run alone.
case_endTimeEditedDuringRun()
{
    local pid status
    longRun c
    packDict c/system/controlDict -entry endTime -set 1e-9 > /dev/null
    waitForExit
    [ "$status" = 0 ] || fail "exit status $status after the endTime edit: $(tail -8 c/log.packFoam)"
    grep -q "endTime 1e-09 s (was 1 s)" c/log.packFoam || fail "the log does not name the edit: $(tail -12 c/log.packFoam)"
    [ "$(cd c && ls -d [0-9]* | grep -vx 0 | wc -l)" = 1 ] || fail "expected one written time: $(ls c)"

    tinyCaseWithZero d
    packDict d/system/controlDict -entry endTime -set 1 > /dev/null
    packDict d/system/controlDict -entry writeInterval -set 0.5 > /dev/null
    packDict d/system/controlDict -entry solver/reportInterval -set 200 > /dev/null
    packDict d/system/controlDict -entry runTimeModifiable -add no > /dev/null
    (cd d && exec packFoam > log.packFoam 2>&1) &
    pid=$!
    waitForLog d/log.packFoam "^Time = "
    packDict d/system/controlDict -entry endTime -set 1e-9 > /dev/null
    local n k=0
    n=$(grep -c "^Time = " d/log.packFoam)
    while [ "$(grep -c "^Time = " d/log.packFoam)" -lt $((n + 3)) ] && [ $k -lt 600 ]; do sleep 0.1; k=$((k + 1)); done
    kill -0 $pid 2> /dev/null || fail "runTimeModifiable no: the edit was applied: $(tail -8 d/log.packFoam)"
    kill -TERM $pid; wait $pid 2> /dev/null
    grep -q "modified at t" d/log.packFoam && fail "runTimeModifiable no: the file was re-read: $(tail -8 d/log.packFoam)"
    return 0
}

# A restart from an earlier time says what happens to the later output: the .pvd steps it
# drops and the later time directories it leaves in place (as OpenFOAM does). Those it
# reaches are overwritten, one it does not reach stays as the earlier run left it; the .pvd
# names only the restarted run's steps after the restart time. Control: a restart from the
# latest time warns about nothing.
case_restartFromEarlierTimeNamesTheLaterOutput()
{
    tinyCaseWithZero c
    packDict c/system/controlDict -entry endTime -set 3e-5 > /dev/null
    (cd c && packFoam > log.first 2>&1) || fail "first run: $(tail -5 c/log.first)"
    [ -d c/3e-05 ] && [ -d c/2e-05 ] || fail "the first run did not write 2e-05 and 3e-05: $(ls c)"
    local before3
    before3=$(cd c/3e-05 && find . -type f -print0 | sort -z | xargs -0 sha256sum)
    cp -r c latest
    packDict c/system/controlDict -entry startFrom -set startTime > /dev/null
    packDict c/system/controlDict -entry startTime -set 1e-5 > /dev/null
    packDict c/system/controlDict -entry endTime -set 2e-5 > /dev/null
    expectOk bash -c 'cd c && packFoam'
    expectMessage "Warning" "restart from t = 1e-05 s" "particles.pvd: dropped the 2 later step\(s\) 2e-05 \(particles_[0-9]+\.vtp\) 3e-05" \
        "the 2 later time directories 2e-05 3e-05 are left in place" "overwritten" "endTime 2e-05 s"
    [ "$(cd c/3e-05 && find . -type f -print0 | sort -z | xargs -0 sha256sum)" = "$before3" ] \
        || fail "time 3e-05, which the restart does not reach, was changed"
    grep -q 'timestep="3' c/VTK/particles.pvd && fail "the .pvd still names 3e-05: $(cat c/VTK/particles.pvd)"
    grep -q 'timestep="2' c/VTK/particles.pvd || fail "the .pvd lacks the restarted run's 2e-05: $(cat c/VTK/particles.pvd)"
    packDict latest/system/controlDict -entry endTime -set 4e-5 > /dev/null
    expectOk bash -c 'cd latest && packFoam'
    expectNoMessage "restart from t" "left in place"
}
