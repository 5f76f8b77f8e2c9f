// Exact sphere-box intersection volume against facts that do not use its formula:
// symmetry fractions of the sphere, the cap volume, additivity over a partition, a 2-D
// midpoint quadrature and Monte Carlo with a fixed seed.
#include "sphereBoxVolume.H"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace packFoam;

namespace
{
const scalar R = 2.0e-6;
const vector c0(1e-6, -3e-6, 5e-6);
const scalar big = 1.0; // far beyond the sphere
scalar V() { return 4.0 / 3.0 * pi * R * R * R; }
vector o(scalar x, scalar y, scalar z) { return c0 + vector(x, y, z); }
} // namespace

// Fact: a box containing the sphere holds all of it.
TEST(SphereBoxVolume, SphereInsideBoxIsWholeSphere)
{
    EXPECT_NEAR(sphereBoxVolume(c0, R, o(-R, -R, -R), o(R, R, R)) / V(), 1.0, 1e-14);
    EXPECT_NEAR(sphereBoxVolume(c0, R, o(-big, -big, -big), o(big, big, big)) / V(), 1.0, 1e-14);
    EXPECT_EQ(sphereBoxVolume(c0, R, o(R, -R, -R), o(2 * R, R, R)), 0.0);
}

// Fact: half, quarter and octant of a sphere by symmetry (through the corner formula).
TEST(SphereBoxVolume, SymmetryFractions)
{
    EXPECT_NEAR(sphereBoxVolume(c0, R, o(0, -big, -big), o(big, big, big)) / V(), 0.5, 1e-13);
    EXPECT_NEAR(sphereBoxVolume(c0, R, o(0, 0, -big), o(big, big, big)) / V(), 0.25, 1e-13);
    EXPECT_NEAR(sphereBoxVolume(c0, R, o(0, 0, 0), o(big, big, big)) / V(), 0.125, 1e-13);
    EXPECT_NEAR(sphereBoxVolume(c0, R, o(-big, -big, -big), o(0, 0, 0)) / V(), 0.125, 1e-13);
}

// Fact: a plane cut at distance c from the centre leaves the cap pi h^2 (3R - h) / 3,
// h = R - c; checked on all three axes, and through the triple-cut formula as
// 4 * vol{x > 0, y > 0, z > c}.
TEST(SphereBoxVolume, HalfSpaceCutIsCap)
{
    for (scalar f : {-0.9, -0.5, -0.1, 0.0, 0.3, 0.77, 0.99})
    {
        const scalar c = f * R, h = R - c;
        const scalar cap = pi * h * h * (3 * R - h) / 3;
        EXPECT_NEAR(sphereBoxVolume(c0, R, o(c, -big, -big), o(big, big, big)), cap, 1e-13 * V());
        EXPECT_NEAR(sphereBoxVolume(c0, R, o(-big, -big, -big), o(big, -c, big)), cap, 1e-13 * V());
        EXPECT_NEAR(sphereBoxVolume(c0, R, o(-big, -big, c), o(big, big, big)), cap, 1e-13 * V());
        if (c >= 0) { EXPECT_NEAR(4 * sphereCornerVolume(R, 0, 0, c), cap, 1e-12 * V()) << c; }
    }
}

// Fact: volume is additive: the 27 boxes of a random 3x3x3 partition sum to the sphere.
TEST(SphereBoxVolume, PartitionSumsToSphere)
{
    std::mt19937_64 g(7);
    std::uniform_real_distribution<double> u(-0.95, 0.95);
    for (int trial = 0; trial < 20; ++trial)
    {
        scalar cut[3][4];
        for (int a = 0; a < 3; ++a)
        {
            scalar x = u(g) * R, y = u(g) * R;
            if (x > y) std::swap(x, y);
            cut[a][0] = -big; cut[a][1] = x; cut[a][2] = y; cut[a][3] = big;
        }
        scalar sum = 0;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 3; ++k)
                    sum += sphereBoxVolume(c0, R, o(cut[0][i], cut[1][j], cut[2][k]),
                                           o(cut[0][i + 1], cut[1][j + 1], cut[2][k + 1]));
        EXPECT_NEAR(sum / V(), 1.0, 1e-12);
    }
}

// Fact: against a 2-D midpoint quadrature (analytic extent in z), 800 x 800 cells:
// agreement to 2e-5 of the sphere volume (the quadrature's own error is about 1e-6).
TEST(SphereBoxVolume, AgreesWithQuadrature)
{
    const scalar boxes[][6] = {{0.2, 0.3, 0.1, 1.5, 1.5, 1.5},  {-0.3, 0.2, 0.4, 0.8, 0.9, 2},
                               {-0.5, -0.6, -0.7, 0.1, 0.2, 0.3}, {-2, -2, 0.55, 2, 0.1, 0.9},
                               {0.5, 0.5, 0.5, 2, 2, 2}};
    const int n = 800;
    for (const auto& b : boxes)
    {
        scalar q = 0;
        const scalar h = 2.0 / n;
        for (int i = 0; i < n; ++i)
        {
            const scalar x = -1 + (i + 0.5) * h;
            if (x < b[0] || x > b[3]) continue;
            for (int j = 0; j < n; ++j)
            {
                const scalar y = -1 + (j + 0.5) * h;
                if (y < b[1] || y > b[4]) continue;
                const scalar z2 = 1 - x * x - y * y;
                if (z2 <= 0) continue;
                const scalar zt = std::sqrt(z2);
                const scalar lo = std::max(-zt, b[2]), hi = std::min(zt, b[5]);
                if (hi > lo) q += (hi - lo) * h * h;
            }
        }
        const scalar exact = sphereBoxVolume(vector::Zero(), 1.0, vector(b[0], b[1], b[2]),
                                             vector(b[3], b[4], b[5]));
        EXPECT_NEAR(exact, q, 2e-5 * 4.18879) << b[0] << " " << b[1] << " " << b[2];
    }
}

// Fact: Monte Carlo with a fixed seed (std::mt19937_64, seed 2026), 1e6 points per box in
// the cube around the sphere; the exact value lies within 5 binomial standard deviations.
TEST(SphereBoxVolume, AgreesWithMonteCarlo)
{
    std::mt19937_64 g(2026);
    std::uniform_real_distribution<double> u(-1, 1);
    const long N = 1000000;
    for (int t = 0; t < 6; ++t)
    {
        const vector lo(1.2 * u(g), 1.2 * u(g), 1.2 * u(g));
        const vector hi = lo + vector(0.3 + std::abs(u(g)), 0.3 + std::abs(u(g)), 0.3 + std::abs(u(g)));
        long in = 0;
        for (long k = 0; k < N; ++k)
        {
            const vector p(u(g), u(g), u(g));
            if (p.squaredNorm() < 1 && (p.array() > lo.array()).all() && (p.array() < hi.array()).all()) ++in;
        }
        const double f = double(in) / N;
        const double sigma = 8.0 * std::sqrt(f * (1 - f) / N);
        EXPECT_NEAR(sphereBoxVolume(vector::Zero(), 1.0, lo, hi), 8.0 * f, 5 * sigma + 1e-12);
    }
}
