// Small steps of the solver's set-up, shared by packFoam and its tests:
// species radii from the cloud, the advisor's impact speed,
// and the choice of deltaT (adjustTimeStep yes: the advisor's; otherwise the given value, checked
// against the advisor).
#pragma once

#include "box.H"
#include "gravity.H"
#include "particleCloud.H"
#include "solverControls.H"
#include "timeStepAdvisor.H"

#include <filesystem>

namespace packFoam
{

class Time;

struct SpeciesRadii
{
    std::vector<scalar> mean, min, max;
};
SpeciesRadii speciesRadii(const ParticleCloud& cloud);

// The advisor's largest expected impact speed: solver.impactSpeed, else free fall over the
// box's extent along g, sqrt(2 |g| H). It depends on the case only, never on the state,
// so a restart chooses the same deltaT as the uninterrupted run.
scalar expectedImpactSpeed(const SolverControls& controls, const ParticleCloud& cloud, const Box& box,
                           const vector& gravity);

// adjustTimeStep yes (or the older deltaT auto): the advisor's value. A given deltaT above it: FatalError (timeStepCheck
// error, the default) or a warning (timeStepCheck warn).
void chooseDeltaT(Time& runTime, const TimeStepAdvice& advice, const SolverControls& controls);

} // namespace packFoam
