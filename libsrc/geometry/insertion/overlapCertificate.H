// Overlap certificate: an independent check, after insertion, that no two spheres overlap
// and every sphere lies inside its walls. It shares no code with the insertion grid:
// - allPairs: every pair i < j, O(N^2) (minimum image on periodic axes);
// - a single-level sorted-cell sweep for large N (cells >= the largest diameter, the 27
//   neighbouring cells), exact for every gap below the cell width minus 2 Rmax.
// Result: the minimum surface gap  min_{i<j} |ri - rj| - Ri - Rj  (negative = overlap) and
// the minimum wall gap  min_i,wall (distance of centre to the wall face) - Ri.
// Units: metres.
#pragma once

#include "box.H"

#include <cstdint>
#include <limits>
#include <vector>

namespace packFoam
{

struct OverlapCertificate
{
    scalar minPairGap = std::numeric_limits<scalar>::infinity(); // inf: no pair within reach
    std::int64_t pairI = -1, pairJ = -1;                          // the closest pair
    scalar minWallGap = std::numeric_limits<scalar>::infinity(); // inf: no wall
    std::int64_t wallParticle = -1;
    int wallFace = -1;
    std::int64_t overlaps = 0;                                    // pairs with gap < 0
    bool allPairs = false;                                        // method used
    scalar reach = 0;             // grid: gaps above this are not resolved (minPairGap = inf)
    bool ok(scalar tolerance = 0) const { return minPairGap >= -tolerance && minWallGap >= -tolerance; }
};

// All pairs, O(N^2).
OverlapCertificate certifyAllPairs(const std::vector<vector>& position, const std::vector<scalar>& radius,
                                   const Box& box);
// Cell sweep, O(N); exact for gaps below `reach` (reported).
OverlapCertificate certifyCells(const std::vector<vector>& position, const std::vector<scalar>& radius,
                                const Box& box);
// allPairs up to maxAllPairs spheres, else the cell sweep.
OverlapCertificate certify(const std::vector<vector>& position, const std::vector<scalar>& radius,
                           const Box& box, std::size_t maxAllPairs = 20000);

} // namespace packFoam
