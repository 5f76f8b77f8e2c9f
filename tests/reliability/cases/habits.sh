# What an OpenFOAM user expects of the command line and the environment: -case for every
# utility, -parallel refused with what to use instead, time selections only with
# -postProcess, foamLog-readable progress lines, Allclean from a plain shell, etc/bashrc's PATH.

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
