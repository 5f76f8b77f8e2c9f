# What an OpenFOAM user expects of the command line and the environment: -case for every
# utility, -parallel refused with what to use instead, time selections only with
# -postProcess, foamLog-readable progress lines, Allclean from a plain shell, etc/bashrc's PATH.

# packDict -case DIR: a relative FILE is the case's; an absolute one is used as it is.
case_packDictCaseRelativeFile()
{
    tinyCase c
    mkdir elsewhere
    expectOk bash -c 'cd elsewhere && packDict -case ../c system/controlDict -entry endTime -value'
    [ "$out" = 2e-5 ] || fail "packDict -case ../c system/controlDict gave '$out'"
    expectOk packDict -case c system/controlDict -entry endTime -set 3e-5
    [ "$(packDict c/system/controlDict -entry endTime -value)" = 3e-5 ] || fail "-case edit not in c/system/controlDict"
    expectOk packDict -case elsewhere "$PWD/c/system/controlDict" -entry endTime -value
    [ "$out" = 3e-5 ] || fail "an absolute FILE with -case gave '$out'"
    expectFail packDict -case c constant/noSuchDict
    expectMessage "c/constant/noSuchDict"
    expectFail packDict -case noSuchCase system/controlDict
    expectMessage "noSuchCase" "does not exist"
    expectOk packDict -help
    expectMessage "-case"
}

# postFit -case DIR: relative -files and -output are the case's.
case_postFitCaseRelativeFiles()
{
    mkdir -p c/post
    printf '# x [-] y [-]\n1 2\n2 4\n3 6.1\n' > c/post/t.dat
    expectOk postFit linear -case c -files post/t.dat -x x -y y -output post/fit.dat
    [ -f c/post/fit.dat ] || fail "postFit -case c -output post/fit.dat did not write c/post/fit.dat: $out"
    [ ! -e post ] || fail "postFit -case wrote into the current directory"
    expectMessage "c/post/fit.dat"
    grep -q "c/post/t.dat" c/post/fit.dat || fail "the output does not name its input c/post/t.dat"
    expectOk postFit linear -case c -files "$PWD/c/post/t.dat" -x x -y y
    expectMessage "^# +a "
    # The output that is an input is still refused through -case.
    expectFail postFit linear -case c -files post/t.dat -x x -y y -output post/t.dat
    expectMessage "overwrite the input"
    expectFail postFit linear -case c -files nothere.dat -x x -y y
    expectMessage "c/nothere.dat"
    expectOk postFit -help
    expectMessage "-case"
}

# -parallel: no MPI decomposition yet; every application says so and what to use instead.
case_parallelRefusedWithAdvice()
{
    tinyCaseWithZero c
    local app
    for app in packFoam initPack packDict postRDF postG6 postVoronoi postFit restitutionCurve
    do
        refusedUnchanged c "$app" -parallel
        expectMessage "-parallel" "MPI domain decomposition is not available" "nThreads" "packSweep"
    done
}

# -time, -latestTime, -noZero, -func without -postProcess: an error, not ignored; nothing run.
case_timeSelectionNeedsPostProcess()
{
    tinyCaseWithZero c
    local opt
    for opt in "-time 0.005" "-latestTime" "-noZero" "-func phi"
    do
        # shellcheck disable=SC2086
        refusedUnchanged c packFoam $opt
        expectMessage "${opt%% *} without -postProcess" "-postProcess" "startFrom" "startTime"
    done
}

# -postProcess -latestTime says which time it processes (the run's start line is controlDict's).
case_postProcessNamesTheProcessedTime()
{
    tinyCaseWithZero c
    (cd c && packFoam > log.packFoam 2>&1) || fail "packFoam failed: $(tail -5 c/log.packFoam)"
    packDict c/system/controlDict -entry startFrom -set startTime > /dev/null || fail "startFrom"
    expectOk bash -c 'cd c && packFoam -postProcess -latestTime'
    expectMessage "processing 1 time\(s\): 2e-05 s \(selected by -latestTime\)" "^Create time"
    # Not controlDict's start time (0 with startFrom startTime), which -postProcess does not use.
    expectNoMessage "Starting time loop"
    expectOk bash -c 'cd c && packFoam -postProcess -time 1e-05:'
    expectMessage "processing 2 time\(s\): 1e-05 2e-05 s"
}

# The progress line: `deltaT = ` (foamLog's pattern) and the percent of endTime on `Time = `.
case_progressLineForFoamLog()
{
    tinyCaseWithZero c
    (cd c && packFoam > log.packFoam 2>&1) || fail "packFoam failed: $(tail -5 c/log.packFoam)"
    out=$(cat c/log.packFoam)
    expectMessage "^Time = 1e-05  \(50\.0 %\)$" "^Time = 2e-05  \(100\.0 %\)$" "deltaT = [0-9.e+-]+ s"
    expectNoMessage "deltaT [0-9]"
    # foamLog's deltaT key: the number after `deltaT = `.
    [ "$(sed -n 's/.*deltaT = \([^ ]*\) s.*/\1/p' c/log.packFoam | head -1)" != "" ] || fail "no deltaT = value"
}

# Allclean from a plain shell (no etc/bashrc sourced), as Allrun: in a copy of the tree's
# layout, each packFoam tutorial's Allclean removes the outputs.
case_allcleanFromPlainShell()
{
    local t=tree d
    mkdir -p "$t/bin" "$t/etc" "$t/tutorials"
    cp -r "$src/bin/tools" "$t/bin/"
    cp "$src/etc/bashrc" "$t/etc/"
    cp -r "$src/tutorials/packFoam" "$src/tutorials/initPack" "$t/tutorials/"
    for d in "$t"/tutorials/*/*/
    do
        mkdir -p "$d/0" "$d/1e-05" "$d/VTK" "$d/postProcessing/phi"
        touch "$d/log.packFoam"
        expectOk env -i PATH=/usr/bin:/bin HOME="$PWD" sh "$d/Allclean"
        for f in 0 1e-05 VTK postProcessing log.packFoam
        do
            [ ! -e "$d/$f" ] || fail "$d/Allclean from a plain shell left $f: $out"
        done
        [ -d "$d/system" ] && [ -d "$d/constant" ] || fail "$d/Allclean removed system or constant"
    done
}

# etc/bashrc puts platforms/bin (where Allwmake installs the executables) on PATH, not bin/.
case_bashrcPath()
{
    expectOk env -i PATH=/usr/bin:/bin bash -c ". '$src/etc/bashrc' && echo \"\$PATH\""
    expectMessage "^$src/platforms/bin:/usr/bin:/bin$"
    # Sourced twice: platforms/bin once.
    expectOk env -i PATH=/usr/bin:/bin bash -c ". '$src/etc/bashrc' && . '$src/etc/bashrc' && echo \"\$PATH\""
    expectMessage "^$src/platforms/bin:/usr/bin:/bin$"
}
