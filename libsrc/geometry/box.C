#include "box.H"

#include "dictionary.H"
#include "error.H"

#include <cmath>
#include <sstream>

namespace packFoam
{

scalar AxisAlignedBox::volume() const
{
    if (empty()) return 0;
    const vector s = span();
    return s.x() * s.y() * s.z();
}

bool AxisAlignedBox::contains(const vector& p) const
{
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
}

bool AxisAlignedBox::containsSphere(const vector& c, scalar r, scalar gap) const
{
    const scalar e = r + gap;
    return (c.array() - e >= min.array()).all() && (c.array() + e <= max.array()).all();
}

std::string AxisAlignedBox::str() const
{
    std::ostringstream os;
    os.precision(9);
    os << "(" << min.x() << " " << min.y() << " " << min.z() << ") (" << max.x() << " "
       << max.y() << " " << max.z() << ") [m]";
    return os.str();
}

const std::array<std::string, 6> Box::faceNames{"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};

Box::Box(const vector& min, const vector& max, const std::array<FaceType, 6>& faces,
         std::string name)
    : name_(std::move(name)), bounds_{min, max}, faces_(faces)
{
    if (bounds_.empty())
    {
        throw FatalError("Box: max " + bounds_.str() + " must exceed min on every axis");
    }
    for (int a = 0; a < 3; ++a)
    {
        if ((faces_[2 * a] == FaceType::periodic) != (faces_[2 * a + 1] == FaceType::periodic))
        {
            throw FatalError("Box: faces " + faceNames[2 * a] + " and " + faceNames[2 * a + 1]
                             + " must both be periodic or both walls");
        }
    }
}

Box Box::fromDict(const Dictionary& dict)
{
    dict.getWordOrDefault("type", {"box"}, "box");
    const std::string name = dict.getOrDefault<std::string>("name", "box");
    const vector lo = dict.getDimensioned<vector>("min", dimLength);
    const vector hi = dict.getDimensioned<vector>("max", dimLength);
    for (int a = 0; a < 3; ++a)
    {
        if (!(hi[a] > lo[a]))
        {
            dict.fail("max", "max must exceed min on every axis (axis " + std::to_string(a)
                                 + ": min " + std::to_string(lo[a]) + " m, max "
                                 + std::to_string(hi[a]) + " m)");
        }
    }
    std::array<FaceType, 6> faces;
    faces.fill(FaceType::wall);
    if (const Dictionary* fd = dict.findDict("faces"))
    {
        for (int f = 0; f < 6; ++f)
        {
            const std::string t = fd->getWordOrDefault(faceNames[f], {"wall", "periodic"}, "wall");
            faces[f] = t == "periodic" ? FaceType::periodic : FaceType::wall;
        }
        for (int a = 0; a < 3; ++a)
        {
            if (faces[2 * a] != faces[2 * a + 1])
            {
                const std::string key = fd->found(faceNames[2 * a]) ? faceNames[2 * a]
                                                                    : faceNames[2 * a + 1];
                fd->fail(key, "faces " + faceNames[2 * a] + " and " + faceNames[2 * a + 1]
                                  + " must both be periodic or both walls");
            }
        }
    }
    else if (dict.found("faces"))
    {
        dict.fail("faces", "expected a sub-dictionary { xMin wall; ... zMax periodic; }");
    }
    return Box(lo, hi, faces, name);
}

Box Box::read(const std::filesystem::path& caseDir)
{
    const Dictionary dict = Dictionary::readFile(caseDir / "constant" / "geometry");
    return fromDict(dict);
}

AxisAlignedBox Box::inset(const std::array<scalar, 6>& offsets) const
{
    AxisAlignedBox r = bounds_;
    for (int a = 0; a < 3; ++a)
    {
        r.min[a] += offsets[2 * a];
        r.max[a] -= offsets[2 * a + 1];
    }
    if (r.empty())
    {
        throw FatalError("Box " + name_ + " " + bounds_.str()
                         + ": the inset region is empty; reduce the offsets");
    }
    return r;
}

AxisAlignedBox Box::insetWalls(scalar offset) const
{
    std::array<scalar, 6> o;
    for (int f = 0; f < 6; ++f) o[f] = isWall(f) ? offset : 0.0;
    return inset(o);
}

vector Box::minimumImage(vector d) const
{
    for (int a = 0; a < 3; ++a)
    {
        if (periodic(a))
        {
            const scalar L = bounds_.max[a] - bounds_.min[a];
            d[a] -= L * std::round(d[a] / L);
        }
    }
    return d;
}

vector Box::wrap(vector p) const
{
    for (int a = 0; a < 3; ++a)
    {
        if (periodic(a))
        {
            const scalar L = bounds_.max[a] - bounds_.min[a];
            p[a] -= L * std::floor((p[a] - bounds_.min[a]) / L);
            if (p[a] >= bounds_.max[a]) p[a] = bounds_.min[a];
        }
    }
    return p;
}

std::string Box::describe() const
{
    std::ostringstream os;
    os << name_ << " " << bounds_.str() << ", faces";
    for (int f = 0; f < 6; ++f) os << " " << faceNames[f] << "=" << (isWall(f) ? "wall" : "periodic");
    return os.str();
}

vector floorPoint(const Box& box, const vector& g)
{
    vector p;
    for (int a = 0; a < 3; ++a) p[a] = g[a] > 0 ? box.max()[a] : box.min()[a];
    return p;
}

} // namespace packFoam
