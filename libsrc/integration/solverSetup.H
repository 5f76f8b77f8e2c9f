// Small steps of the solver's set-up, shared by packFoam and its tests:
// gravity from constant/g, species radii from the cloud, the advisor's impact speed,
// and the choice of deltaT (auto, or a given value checked against the advisor).
#pragma once

#include "box.H"
#include "particleCloud.H"
#include "solverControls.H"
#include "timeStepAdvisor.H"

#include <filesystem>

namespace packFoam
{

class Time;

// constant/g: `value (0 0 -9.81);` with optional `dimensions [0 1 -2 0 0 0 0];` (OpenFOAM's
// uniformDimensionedVectorField) or unit words on the value.
vector readGravity(const std::filesystem::path& caseDir);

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

// deltaT auto: the advisor's value. A given deltaT above it: FatalError (timeStepCheck
// error, the default) or a warning (timeStepCheck warn).
void chooseDeltaT(Time& runTime, const TimeStepAdvice& advice, const SolverControls& controls);

// The corner of the box farthest along g (heights for U_g are measured from it).
vector floorPoint(const Box& box, const vector& gravity);

} // namespace packFoam
