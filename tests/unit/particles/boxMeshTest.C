// The one-cell box polyMesh that lets ParaView's .foam reader open a case.
#include "boxMesh.H"
#include "dictionary.H"
#include "fileOps.H"
#include "foamListIO.H"
#include "testCloud.H"

#include <gtest/gtest.h>
#include <Eigen/Geometry> // cross()
#include <regex>

using namespace packFoam;
namespace fs = std::filesystem;

// Fact: the mesh is a closed box: 8 points at the corners, 6 quads each with its
// right-hand normal pointing away from the centre and covering one face of area
// (edge x edge), all faces owned by cell 0, no internal faces, 6 patches of 1 face.
TEST(BoxMesh, oneClosedOutwardOrientedCell)
{
    const fs::path c = test::freshDir("boxMesh");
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
    fs::remove_all(c);
}
