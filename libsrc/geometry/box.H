// The simulation box: an axis-aligned cuboid [min, max] (metres) whose six faces are each
// a `wall` or `periodic`; read from `constant/geometry` and shared by initPack and the
// solver. Also the regions cut from it (the bulk region of doc/functionObjects.md: the box
// inset by `wallOffset` from its walls) and the minimum-image convention on periodic axes.
//
// constant/geometry:
//     type    box;                  // optional, the only shape so far
//     name    box;                  // optional; walls are named <name>.<face>
//     min     (0 0 0) [um];
//     max     (160 160 200) [um];
//     faces                         // optional; every face defaults to wall
//     {
//         xMin wall;   xMax wall;   // or periodic (both faces of an axis alike)
//         yMin wall;   yMax wall;
//         zMin wall;   zMax wall;
//     }
// Units: SI (m, m^3) throughout; the dictionary may carry unit words.
#pragma once

#include "primitives.H"

#include <array>
#include <filesystem>
#include <string>

namespace packFoam
{

class Dictionary;

enum class FaceType { wall, periodic };

// A plain axis-aligned box [min, max] (a region to fill, or to measure phi in).
struct AxisAlignedBox
{
    vector min = vector::Zero();
    vector max = vector::Zero();

    vector span() const { return max - min; }
    scalar volume() const;
    bool empty() const { return (max.array() <= min.array()).any(); }
    bool contains(const vector& p) const;
    // Sphere entirely inside (with clearance `gap` to every face).
    bool containsSphere(const vector& c, scalar r, scalar gap = 0) const;
    std::string str() const; // "(x y z) (x y z) [m]"
};

class Box
{
public:
    // Face order: xMin xMax yMin yMax zMin zMax (face 2*axis + side).
    static const std::array<std::string, 6> faceNames;

    Box(const vector& min, const vector& max,
        const std::array<FaceType, 6>& faces = {FaceType::wall, FaceType::wall, FaceType::wall,
                                                 FaceType::wall, FaceType::wall, FaceType::wall},
        std::string name = "box");

    // From the content of constant/geometry (errors: FatalIOError at the entry).
    static Box fromDict(const Dictionary& dict);
    // Read <caseDir>/constant/geometry.
    static Box read(const std::filesystem::path& caseDir);

    const std::string& name() const { return name_; }
    const vector& min() const { return bounds_.min; }
    const vector& max() const { return bounds_.max; }
    vector span() const { return bounds_.span(); }
    scalar volume() const { return bounds_.volume(); }
    const AxisAlignedBox& bounds() const { return bounds_; }

    FaceType face(int f) const { return faces_[f]; }
    bool isWall(int f) const { return faces_[f] == FaceType::wall; }
    bool periodic(int axis) const { return faces_[2 * axis] == FaceType::periodic; }
    bool anyPeriodic() const { return periodic(0) || periodic(1) || periodic(2); }
    // "<name>.<face>", e.g. box.zMin, for the solver's wall names.
    std::string faceName(int f) const { return name_ + "." + faceNames[f]; }

    // The box inset by offsets[f] from face f; FatalError if nothing is left.
    AxisAlignedBox inset(const std::array<scalar, 6>& offsets) const;
    // The box inset by `offset` from each wall face; periodic sides are not inset
    // (the bulk region, doc/functionObjects.md).
    AxisAlignedBox insetWalls(scalar offset) const;

    // d with each periodic component wrapped into [-L/2, L/2] (minimum image).
    vector minimumImage(vector d) const;
    // p wrapped into [min, max) on periodic axes.
    vector wrap(vector p) const;

    // One line: extents and face types.
    std::string describe() const;

private:
    std::string name_;
    AxisAlignedBox bounds_;
    std::array<FaceType, 6> faces_;
};

// The corner of the box farthest along g (heights for U_g are measured from it).
vector floorPoint(const Box& box, const vector& gravity);

} // namespace packFoam
