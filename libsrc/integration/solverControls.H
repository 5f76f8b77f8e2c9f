// The solver's controls, from the `solver` sub-dictionary of system/controlDict:
//     timeStepCheck   error;          // or warn: a deltaT above the advisor's limit
//     solver
//     {
//         skin            0.4 [um];   // neighbour-list skin (default 0.1 x smallest diameter)
//         resortInterval  1000;       // steps between spatial re-sorts (0: never)
//         reportInterval  1000;       // steps between log lines
//         checkInterval   100;        // steps between stability checks (and before writes)
//         impactSpeed     0.063 [m/s];// for the advisor; default sqrt(2 |g| H) + initial max
//         cRayleigh       0.2;        // advisor safety factors
//         stepsPerContact 50;
//         nThreads        0;          // 0: OMP_NUM_THREADS / all cores
//         parallelThreshold 2048;     // fewer particles: force passes run on one thread
//         threadPolicy    adaptive;   // or fixed: each force pass keeps the faster of 1 and
//                                     // nThreads threads, measured as it runs (same results)
//         stability { maxOverlapRatio 0.05; maxSpeed 1 [m/s]; energyTolerance 0.01; }
//     }
#pragma once

#include "dictionary.H"
#include "stabilityGuard.H"
#include "timeStepAdvisor.H"

namespace packFoam
{

struct SolverControls
{
    bool timeStepCheckError = true;
    scalar skin = 0;
    label resortInterval = 1000;
    label reportInterval = 1000;
    label checkInterval = 100;
    scalar impactSpeed = 0; // 0: from the box height
    int nThreads = 0;
    label parallelThreshold = 2048;
    bool adaptiveThreads = true; // threadPolicy adaptive (threadChooser.H) or fixed
    TimeStepAdvisorSettings advisor;
    GuardSettings guards;

    static SolverControls read(const Dictionary& controlDict);
};

} // namespace packFoam
