// phi from exact sphere-box volumes, with periodic images.
#include "box.H"
#include "solidFraction.H"

#include <gtest/gtest.h>

#include <random>

using namespace packFoam;

// Fact: in a fully periodic box every sphere's volume is inside, whatever faces it crosses:
// phi(box) = sum 4/3 pi R^3 / V(box); the two halves of the box add up to it.
TEST(SolidFraction, PeriodicImagesKeepAllVolume)
{
    std::array<FaceType, 6> per;
    per.fill(FaceType::periodic);
    const Box box(vector::Zero(), vector(10, 12, 14), per);
    std::mt19937_64 g(3);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<vector> p;
    std::vector<scalar> r;
    scalar v = 0;
    for (int i = 0; i < 200; ++i)
    {
        p.push_back(vector(10 * u(g), 12 * u(g), 14 * u(g)));
        r.push_back(0.2 + 1.5 * u(g));
        v += 4.0 / 3.0 * pi * r.back() * r.back() * r.back();
    }
    EXPECT_NEAR(solidFraction(box, box.bounds(), p, r), v / box.volume(), 1e-12);
    const AxisAlignedBox lower{vector(0, 0, 0), vector(10, 12, 7)}, upper{vector(0, 0, 7), vector(10, 12, 14)};
    EXPECT_NEAR(solidVolumeInRegion(box, lower, p, r) + solidVolumeInRegion(box, upper, p, r), v, 1e-11 * v);
}

// Fact: with walls, a sphere half outside a wall face counts half (no images).
TEST(SolidFraction, WallsCutWithoutImages)
{
    const Box box(vector::Zero(), vector(10, 10, 10));
    const scalar V = solidVolumeInRegion(box, box.bounds(), {vector(0, 5, 5)}, {1.0});
    EXPECT_NEAR(V, 2.0 / 3.0 * pi, 1e-13);
}
