// What the cohesion pass (cohesionForces.H) leaves per particle and reports per step: result
// types of their own, so that the function objects read them without the kernel.
#pragma once

#include "primitives.H"

#include <vector>

namespace packFoam
{

struct CohesionStatistics
{
    long activePairs = 0;  // pairs in the gap range (Ri + Rj < r < rc) with a force
    long activeWalls = 0;
    scalar maxForce = 0;   // largest |F| of one pair [N]
};

// Per-particle results of the pass.
struct CohesionField
{
    std::vector<vector> force;      // net Lennard-Jones force on each particle [N]
    // Sum over its pairs (and walls) of |F_pair| [N]: one square root per pair, so the pass
    // fills it only when asked (a sample); empty otherwise.
    std::vector<scalar> magnitude;
};

} // namespace packFoam
