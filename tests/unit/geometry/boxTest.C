// The box from constant/geometry: units, face types, inset regions, minimum image, and
// errors that name file, line and keyword.
#include "box.H"
#include "dictionary.H"
#include "error.H"

#include <gtest/gtest.h>

using namespace packFoam;

// Fact: unit words convert to metres; faces default to walls.
TEST(Box, ReadsExtentsInMicrometres)
{
    const Dictionary d = Dictionary::parse("min (0 0 0) [um];\nmax (160 160 200) [um];\n", "geometry");
    const Box b = Box::fromDict(d);
    EXPECT_NEAR(b.max().z(), 200e-6, 1e-18);
    EXPECT_NEAR(b.volume(), 160e-6 * 160e-6 * 200e-6, 1e-24);
    for (int f = 0; f < 6; ++f) EXPECT_TRUE(b.isWall(f));
    EXPECT_EQ(b.faceName(4), "box.zMin");
}

// Fact: periodic sides are not inset; walls are.
TEST(Box, InsetWallsLeavesPeriodicSides)
{
    const Dictionary d = Dictionary::parse(
        "min (0 0 0);\nmax (1 2 3);\nfaces { xMin periodic; xMax periodic; }\n", "geometry");
    const Box b = Box::fromDict(d);
    EXPECT_TRUE(b.periodic(0));
    EXPECT_FALSE(b.periodic(1));
    const AxisAlignedBox r = b.insetWalls(0.1);
    EXPECT_DOUBLE_EQ(r.min.x(), 0.0);
    EXPECT_DOUBLE_EQ(r.max.x(), 1.0);
    EXPECT_DOUBLE_EQ(r.min.y(), 0.1);
    EXPECT_DOUBLE_EQ(r.max.z(), 2.9);
    // Minimum image: 0.9 apart on a period of 1 is 0.1 apart.
    EXPECT_NEAR(b.minimumImage(vector(0.9, 0.5, 0)).x(), -0.1, 1e-15);
    EXPECT_NEAR(b.minimumImage(vector(0.9, 1.5, 0)).y(), 1.5, 1e-15);
    EXPECT_THROW(b.insetWalls(1.5), FatalError);
}

// Fact: a periodic face without its partner is a FatalIOError at its line.
TEST(Box, HalfPeriodicAxisIsAnError)
{
    const Dictionary d = Dictionary::parse(
        "min (0 0 0);\nmax (1 1 1);\nfaces\n{\n    yMin periodic;\n}\n", "constant/geometry");
    try
    {
        Box::fromDict(d);
        FAIL() << "no error";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.line(), 5);
        EXPECT_NE(std::string(e.what()).find("constant/geometry"), std::string::npos);
    }
}

// Fact: max below min is reported at the `max` entry.
TEST(Box, InvertedExtentIsAnError)
{
    const Dictionary d = Dictionary::parse("min (0 0 0);\n\nmax (1 -1 1);\n", "constant/geometry");
    try
    {
        Box::fromDict(d);
        FAIL() << "no error";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.keyword().substr(e.keyword().size() - 3), "max");
    }
}
