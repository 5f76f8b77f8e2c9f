// A one-cell hexahedral polyMesh spanning the box [lo, hi] [m], written to
// <caseDir>/constant/polyMesh (points, faces, owner, neighbour, boundary; OpenFOAM ascii).
// packFoam does not need a mesh; ParaView's .foam reader does (shared/DESIGN.md): with it a
// user opens case.foam and sees the lagrangian cloud and its fields over time.
// Points are numbered as in OpenFOAM's hex cell model (0..3 at z = lo.z counter-clockwise
// from lo, 4..7 above them); each face is ordered so its right-hand normal points out of
// the cell. One patch per face: xMin xMax yMin yMax zMin zMax (type `wall`).
#pragma once

#include "primitives.H"

#include <filesystem>
#include <string>

namespace packFoam
{

// Names of the six patches, in face order.
extern const char* const boxPatchNames[6];

// Write the mesh (atomically, file by file). FatalError unless lo < hi in every component.
void writeBoxMesh(const std::filesystem::path& caseDir, const vector& lo, const vector& hi,
                  const std::string& patchType = "wall");

} // namespace packFoam
