// A one-cell hexahedral polyMesh spanning the box [lo, hi] [m], written to
// <caseDir>/constant/polyMesh (points, faces, owner, neighbour, boundary; OpenFOAM ascii).
// packFoam does not need a mesh; ParaView's .foam reader does (doc/output-formats.md): with it a
// user opens case.foam and sees the lagrangian cloud and its fields over time.
// Points are numbered as in OpenFOAM's hex cell model (0..3 at z = lo.z counter-clockwise
// from lo, 4..7 above them); each face is ordered so its right-hand normal points out of
// the cell. One patch per face: xMin xMax yMin yMax zMin zMax, each with its own type:
// `wall` (inGroups 1(wall)), `cyclic` for a periodic side (inGroups 1(cyclic), neighbourPatch
// the opposite face of the axis, which must be cyclic too; no transform entry, so OpenFOAM
// derives the translation from the two faces), or any other OpenFOAM patch type (`patch`,
// `symmetryPlane`, ...) written as given. The faces of an axis are numbered so that the
// opposite face is this face translated along the axis and reversed, starting at the same
// corner: the ordering OpenFOAM expects of the two halves of a cyclic.
#pragma once

#include "primitives.H"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace packFoam
{

// Names of the six patches, in face order.
extern const char* const boxPatchNames[6];

// Write the mesh (atomically, file by file) with one patch type per face, in boxPatchNames
// order. FatalError, before anything is written, unless lo < hi in every component, every
// type is a non-empty word, and the two faces of an axis are both cyclic or neither.
void writeBoxMesh(const std::filesystem::path& caseDir, const vector& lo, const vector& hi,
                  const std::array<std::string, 6>& patchTypes);

// The same type for all six faces (the original form; `cyclic` makes a fully periodic box).
void writeBoxMesh(const std::filesystem::path& caseDir, const vector& lo, const vector& hi,
                  const std::string& patchType = "wall");

// OpenFOAM's tools (foamToVTK, ParaView's reader) construct the finite-volume mesh, which
// reads system/fvSchemes and system/fvSolution: write minimal ones (no schemes, no solvers;
// packFoam reads neither) where absent. Existing files are left as they are. Returns the
// names of the files written.
std::vector<std::string> writeFvStubs(const std::filesystem::path& caseDir);

} // namespace packFoam
