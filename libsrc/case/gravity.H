// Gravity of a case: constant/g, as OpenFOAM writes it (a uniformDimensionedVectorField).
#pragma once

#include "primitives.H"

#include <filesystem>

namespace packFoam
{

// constant/g: `value (0 0 -9.81);` with optional `dimensions [0 1 -2 0 0 0 0];` (OpenFOAM's
// uniformDimensionedVectorField) or unit words on the value.
vector readGravity(const std::filesystem::path& caseDir);

} // namespace packFoam
