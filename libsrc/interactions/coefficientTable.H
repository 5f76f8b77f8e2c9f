// Per species-pair and species-wall contact coefficients, precomputed at start-up so the
// pair loop only indexes a table (typeI * nTypes + typeJ).
#pragma once

#include "contact.H"

#include <vector>

namespace packFoam
{

struct CoefficientTable
{
    int nTypes = 0;
    std::vector<PairCoefficients> pair; // nTypes x nTypes, symmetric
    std::vector<PairCoefficients> wall; // nTypes

    const PairCoefficients& between(int ti, int tj) const { return pair[std::size_t(ti * nTypes + tj)]; }
    const PairCoefficients& withWall(int ti) const { return wall[std::size_t(ti)]; }
};

} // namespace packFoam
