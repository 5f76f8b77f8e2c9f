// The one-cell box polyMesh that lets ParaView's .foam reader open a case.
#include "boxMesh.H"
#include "dictionary.H"
#include "error.H"
#include "fileOps.H"
#include "foamListIO.H"
#include "testCase.H"

#include <gtest/gtest.h>
#include <Eigen/Geometry> // cross()
#include <array>
#include <regex>

using namespace packFoam;
using packFoam::test::TemporaryCase;
namespace fs = std::filesystem;

// Fact: the mesh is a closed box: 8 points at the corners, 6 quads each with its
// right-hand normal pointing away from the centre and covering one face of area
// (edge x edge), all faces owned by cell 0, no internal faces, 6 patches of 1 face.
TEST(BoxMesh, oneClosedOutwardOrientedCell)
{
    const TemporaryCase cCase("boxMesh");
    const fs::path c = cCase.path();
    const vector lo(0, 0, 0), hi(160e-6, 160e-6, 200e-6);
    writeBoxMesh(c, lo, hi);
    const fs::path m = c / "constant/polyMesh";
    for (const char* f : {"points", "faces", "owner", "neighbour", "boundary"})
        EXPECT_TRUE(fs::exists(m / f)) << f;

    const FoamFileData pf = readFoamFile(m / "points");
    EXPECT_EQ(pf.foamClass, "vectorField");
    const std::vector<vector> p = readVectorList(pf);
    ASSERT_EQ(p.size(), 8u);
    const vector centre = 0.5 * (lo + hi);

    const FoamFileData ff = readFoamFile(m / "faces");
    EXPECT_EQ(ff.foamClass, "faceList");
    const std::string body = ff.text.substr(ff.bodyStart);
    const std::regex quad(R"(4\((\d) (\d) (\d) (\d)\))");
    int nFaces = 0;
    vector areaSum = vector::Zero();
    for (auto it = std::sregex_iterator(body.begin(), body.end(), quad); it != std::sregex_iterator(); ++it)
    {
        const vector a = p[std::stoi((*it)[1])], b = p[std::stoi((*it)[2])];
        const vector cc = p[std::stoi((*it)[3])], d = p[std::stoi((*it)[4])];
        const vector area = 0.5 * (cc - a).cross(d - b); // quad area vector
        const vector faceCentre = 0.25 * (a + b + cc + d);
        EXPECT_GT(area.dot(faceCentre - centre), 0) << "face " << nFaces << " points inwards";
        areaSum += area;
        ++nFaces;
    }
    EXPECT_EQ(nFaces, 6);
    EXPECT_LT(areaSum.norm(), 1e-20); // closed cell

    EXPECT_EQ(readLabelList(readFoamFile(m / "owner")), std::vector<label>(6, 0));
    EXPECT_TRUE(readLabelList(readFoamFile(m / "neighbour")).empty());
    const std::string boundary = readFile(m / "boundary");
    for (const char* patch : boxPatchNames)
        EXPECT_NE(boundary.find(std::string("    ") + patch + "\n"), std::string::npos) << patch;
    EXPECT_EQ(readFoamFile(m / "boundary").foamClass, "polyBoundaryMesh");
}

namespace
{
// The body of patch `name` in a boundary file ("type wall; inGroups ...").
std::string patchBlock(const std::string& boundary, const std::string& name)
{
    std::smatch m;
    if (!std::regex_search(boundary, m, std::regex("\n    " + name + "\n    \\{([^}]*)\\}"))) return "";
    return m[1];
}
std::string entry(const std::string& block, const std::string& key)
{
    std::smatch m;
    if (!std::regex_search(block, m, std::regex("\\n\\s*" + key + "\\s+([^;]*);"))) return "";
    return m[1];
}
std::vector<std::array<int, 4>> readFaces(const fs::path& file)
{
    const FoamFileData ff = readFoamFile(file);
    const std::string body = ff.text.substr(ff.bodyStart);
    const std::regex quad(R"(4\((\d) (\d) (\d) (\d)\))");
    std::vector<std::array<int, 4>> f;
    for (auto it = std::sregex_iterator(body.begin(), body.end(), quad); it != std::sregex_iterator(); ++it)
        f.push_back({std::stoi((*it)[1]), std::stoi((*it)[2]), std::stoi((*it)[3]), std::stoi((*it)[4])});
    return f;
}
} // namespace

// Fact: a type per face: periodic x (cyclic, each naming the other as neighbourPatch, group
// cyclic), walls (group wall, no neighbour) and a plain patch, each patch one face starting
// at its own index.
TEST(BoxMesh, typePerFace)
{
    const TemporaryCase cCase("boxMeshTypes");
    const fs::path c = cCase.path();
    writeBoxMesh(c, vector(0, 0, 0), vector(1e-4, 1e-4, 2e-4), {"cyclic", "cyclic", "wall", "wall", "wall", "patch"});
    const std::string boundary = readFile(c / "constant/polyMesh/boundary");
    const char* expected[6] = {"cyclic", "cyclic", "wall", "wall", "wall", "patch"};
    for (int p = 0; p < 6; ++p)
    {
        const std::string b = patchBlock(boundary, boxPatchNames[p]);
        ASSERT_FALSE(b.empty()) << boxPatchNames[p] << "\n" << boundary;
        EXPECT_EQ(entry(b, "type"), expected[p]) << boxPatchNames[p];
        EXPECT_EQ(entry(b, "nFaces"), "1");
        EXPECT_EQ(entry(b, "startFace"), std::to_string(p));
        const std::string t = expected[p];
        EXPECT_EQ(entry(b, "inGroups"), t == "patch" ? "" : "1(" + t + ")") << boxPatchNames[p];
        EXPECT_EQ(entry(b, "neighbourPatch"), t == "cyclic" ? boxPatchNames[p ^ 1] : "") << boxPatchNames[p];
    }
}

// Fact: the two faces of every axis are the halves OpenFOAM pairs in a cyclic: the second
// is the first translated by the box's extent along the axis, in reverse order from the same
// corner (so their normals are opposite and their first points correspond).
TEST(BoxMesh, opposingFacesMatchAsCyclicHalves)
{
    const TemporaryCase cCase("boxMeshCyclic");
    const fs::path c = cCase.path();
    const vector lo(1e-5, -2e-5, 0), hi(1.7e-4, 1.4e-4, 2e-4);
    writeBoxMesh(c, lo, hi, "cyclic");
    const std::vector<vector> p = readVectorList(readFoamFile(c / "constant/polyMesh/points"));
    const auto f = readFaces(c / "constant/polyMesh/faces");
    ASSERT_EQ(p.size(), 8u);
    ASSERT_EQ(f.size(), 6u);
    for (int axis = 0; axis < 3; ++axis)
    {
        vector shift = vector::Zero();
        shift[axis] = hi[axis] - lo[axis];
        const auto& f0 = f[std::size_t(2 * axis)];
        const auto& f1 = f[std::size_t(2 * axis + 1)];
        for (int k = 0; k < 4; ++k)
            EXPECT_LT((p[std::size_t(f1[std::size_t(k)])] - p[std::size_t(f0[std::size_t((4 - k) % 4)])] - shift).norm(),
                      1e-18)
                << "axis " << axis << ", point " << k;
    }
    const std::string boundary = readFile(c / "constant/polyMesh/boundary");
    for (int q = 0; q < 6; ++q)
        EXPECT_EQ(entry(patchBlock(boundary, boxPatchNames[q]), "neighbourPatch"), boxPatchNames[q ^ 1]);
}

// Fact: the single-type form still works as before: the default is six walls, byte-identical
// to the per-face form with six walls; "patch" gives six plain patches without a group.
TEST(BoxMesh, singleTypeFormUnchanged)
{
    const TemporaryCase aCase("boxMeshOldA"), bCase("boxMeshOldB");
    const fs::path a = aCase.path(), b = bCase.path();
    const vector lo(0, 0, 0), hi(160e-6, 160e-6, 200e-6);
    writeBoxMesh(a, lo, hi);
    writeBoxMesh(b, lo, hi, {"wall", "wall", "wall", "wall", "wall", "wall"});
    for (const char* f : {"points", "faces", "owner", "neighbour", "boundary"})
        EXPECT_EQ(readFile(a / "constant/polyMesh" / f), readFile(b / "constant/polyMesh" / f)) << f;
    std::string boundary = readFile(a / "constant/polyMesh/boundary");
    for (const char* patch : boxPatchNames)
    {
        EXPECT_EQ(entry(patchBlock(boundary, patch), "type"), "wall");
        EXPECT_EQ(entry(patchBlock(boundary, patch), "inGroups"), "1(wall)");
    }
    writeBoxMesh(a, lo, hi, "patch");
    boundary = readFile(a / "constant/polyMesh/boundary");
    for (const char* patch : boxPatchNames)
    {
        EXPECT_EQ(entry(patchBlock(boundary, patch), "type"), "patch");
        EXPECT_EQ(entry(patchBlock(boundary, patch), "inGroups"), "");
    }
}

// Fact: a cyclic face whose opposite face is not cyclic, or a type that is not a word, is
// refused (FatalError naming the faces) before anything is written.
TEST(BoxMesh, unpairedCyclicRefusedBeforeWriting)
{
    const TemporaryCase cCase("boxMeshBad");
    const fs::path c = cCase.path();
    const vector lo(0, 0, 0), hi(1e-4, 1e-4, 1e-4);
    try
    {
        writeBoxMesh(c, lo, hi, {"wall", "wall", "cyclic", "wall", "wall", "wall"});
        ADD_FAILURE() << "no error for an unpaired cyclic";
    }
    catch (const FatalError& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("yMin"), std::string::npos) << what;
        EXPECT_NE(what.find("yMax"), std::string::npos) << what;
    }
    EXPECT_THROW(writeBoxMesh(c, lo, hi, {"wall", "wall", "wall", "wall", "wall", "wall; x"}), FatalError);
    EXPECT_THROW(writeBoxMesh(c, lo, hi, {"wall", "", "wall", "wall", "wall", "wall"}), FatalError);
    EXPECT_FALSE(fs::exists(c / "constant"));
}
