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
    std::vector<scalar> magnitude;  // sum over its pairs (and walls) of |F_pair| [N]
    std::vector<vector> pairForce;  // scratch of the threaded path (per listed pair)
    std::vector<scalar> pairMagnitude;
};

} // namespace packFoam
