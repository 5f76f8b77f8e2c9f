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
