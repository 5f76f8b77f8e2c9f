// Random sequential addition: checked by facts computed here, not by the insertion code:
// brute-force pair distances (with explicit periodic images), walls, determinism by seed,
// the solid fraction from exact sphere-box volumes, and the unreachable-target messages.
#include "box.H"
#include "error.H"
#include "overlapCertificate.H"
#include "random.H"
#include "randomSequentialAddition.H"
#include "sphereBoxVolume.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace packFoam;

namespace
{

const scalar um = 1e-6;

std::vector<scalar> binaryRadii(std::size_t n, scalar a, scalar b, double p)
{
    std::vector<scalar> r(n, a);
    for (std::size_t i = 0; i < std::size_t(p * n + 0.5); ++i) r[i] = b;
    return r;
}

// Smallest surface gap over all pairs and all 27 periodic images (independent of minimumImage).
scalar bruteMinGap(const std::vector<vector>& p, const std::vector<scalar>& r, const Box& box)
{
    scalar g = 1e300;
    const vector L = box.span();
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j)
            for (int sx = -1; sx <= 1; ++sx)
                for (int sy = -1; sy <= 1; ++sy)
                    for (int sz = -1; sz <= 1; ++sz)
                    {
                        const int s[3] = {sx, sy, sz};
                        bool skip = false;
                        vector shift = vector::Zero();
                        for (int a = 0; a < 3; ++a)
                        {
                            if (s[a] != 0 && !box.periodic(a)) skip = true;
                            shift[a] = s[a] * L[a];
                        }
                        if (skip) continue;
                        g = std::min(g, (p[i] - p[j] + shift).norm() - r[i] - r[j]);
                    }
    return g;
}

} // namespace

// Fact: no two spheres overlap and all lie inside the walls (brute force, N = 400, binary
// a = 4 um, b = 1 um: size ratio 1/4 exercises the multi-level grid).
TEST(RandomSequentialAddition, NoOverlapInsideWalls)
{
    const Box box(vector::Zero(), vector(60, 60, 60) * um);
    InsertionSettings s;
    s.minGap = 0.05 * um;
    const RandomSequentialAddition rsa(box, box.bounds(), s);
    const std::vector<scalar> r = binaryRadii(400, 4 * um, 1 * um, 0.6);
    Random rng(11, Random::positions);
    const InsertionResult res = rsa.insert(r, rng);
    EXPECT_GE(bruteMinGap(res.position, r, box), s.minGap * (1 - 1e-9));
    for (std::size_t i = 0; i < r.size(); ++i)
        EXPECT_TRUE(box.bounds().containsSphere(res.position[i], r[i], s.minGap * (1 - 1e-9))) << i;
    const OverlapCertificate c = certifyAllPairs(res.position, r, box);
    EXPECT_NEAR(c.minPairGap, bruteMinGap(res.position, r, box), 1e-15);
    EXPECT_EQ(c.overlaps, 0);
}

// Fact: across periodic sides overlaps wrap: no pair overlaps through any periodic image,
// and spheres do cross the periodic faces (centres near both ends).
TEST(RandomSequentialAddition, PeriodicSidesWrap)
{
    std::array<FaceType, 6> f{FaceType::periodic, FaceType::periodic, FaceType::periodic,
                              FaceType::periodic, FaceType::wall, FaceType::wall};
    const Box box(vector::Zero(), vector(30, 30, 40) * um, f);
    InsertionSettings s;
    const RandomSequentialAddition rsa(box, box.bounds(), s);
    const std::vector<scalar> r = binaryRadii(300, 2 * um, 1 * um, 0.5);
    Random rng(5, Random::positions);
    const InsertionResult res = rsa.insert(r, rng);
    EXPECT_GE(bruteMinGap(res.position, r, box), 0.0);
    int crossing = 0;
    for (std::size_t i = 0; i < r.size(); ++i)
    {
        if (res.position[i].x() < r[i] || res.position[i].x() > 30 * um - r[i]) ++crossing;
        EXPECT_GE(res.position[i].z() - r[i], 0.0);
        EXPECT_LE(res.position[i].z() + r[i], 40 * um);
    }
    EXPECT_GT(crossing, 0);
    EXPECT_GE(certifyCells(res.position, r, box).minPairGap, 0.0);
}

// Fact: the same seed gives bit-identical positions; another seed gives other positions.
TEST(RandomSequentialAddition, SeedDeterminesPositions)
{
    const Box box(vector::Zero(), vector(40, 40, 40) * um);
    const RandomSequentialAddition rsa(box, box.bounds(), InsertionSettings{});
    const std::vector<scalar> r = binaryRadii(200, 3 * um, 1.5 * um, 0.5);
    Random a(42, Random::positions), b(42, Random::positions), c(43, Random::positions);
    const auto pa = rsa.insert(r, a).position, pb = rsa.insert(r, b).position, pc = rsa.insert(r, c).position;
    for (std::size_t i = 0; i < r.size(); ++i)
    {
        EXPECT_EQ(pa[i].x(), pb[i].x());
        EXPECT_EQ(pa[i].y(), pb[i].y());
        EXPECT_EQ(pa[i].z(), pb[i].z());
    }
    std::size_t differ = 0;
    for (std::size_t i = 0; i < r.size(); ++i) differ += (pa[i] - pc[i]).norm() > 1e-9;
    EXPECT_GT(differ, r.size() / 2);
}

// Fact: largestFirst tries every larger sphere before any smaller one; random does not.
TEST(RandomSequentialAddition, InsertionOrder)
{
    const Box box(vector::Zero(), vector(40, 40, 40) * um);
    std::vector<scalar> r = binaryRadii(100, 3 * um, 1 * um, 0.5);
    std::reverse(r.begin(), r.end());
    Random rng(1, Random::order);
    InsertionSettings s;
    const auto o = RandomSequentialAddition(box, box.bounds(), s).insertionOrder(r, rng);
    for (std::size_t k = 1; k < o.size(); ++k) EXPECT_GE(r[o[k - 1]], r[o[k]]);
    s.order = InsertionSettings::Order::random;
    const auto q = RandomSequentialAddition(box, box.bounds(), s).insertionOrder(r, rng);
    bool sorted = true;
    for (std::size_t k = 1; k < q.size(); ++k) sorted = sorted && r[q[k - 1]] >= r[q[k]];
    EXPECT_FALSE(sorted);
}

// Fact: the reported solid fraction equals the sum of exact sphere-box volumes inside the
// region over the region volume (every sphere lies inside, so no volume is cut off); here
// in an inset region of the paper's box (p = 0.5, a = 4, b = 2 um, 1000 spheres).
TEST(RandomSequentialAddition, SolidFractionIsVolumeOverRegion)
{
    const Box box(vector::Zero(), vector(160, 160, 200) * um);
    const AxisAlignedBox region = box.insetWalls(5 * um);
    const RandomSequentialAddition rsa(box, region, InsertionSettings{});
    const std::vector<scalar> r = binaryRadii(1000, 4 * um, 2 * um, 0.5);
    Random rng(3, Random::positions);
    const InsertionResult res = rsa.insert(r, rng);
    scalar inside = 0;
    for (std::size_t i = 0; i < r.size(); ++i) inside += sphereBoxVolume(res.position[i], r[i], region.min, region.max);
    const scalar regionVolume = 150e-6 * 150e-6 * 190e-6;
    EXPECT_NEAR(res.solidFraction(), inside / regionVolume, 1e-12);
    EXPECT_NEAR(res.solidFraction(), 500 * (4.0 / 3.0 * pi) * (64 + 8) * 1e-18 / regionVolume, 1e-12);
}

// Fact: the paper's initial fraction for p = 0.5 (0.15, global: 5000 spheres, a = 4 um,
// b = 2 um in 160 x 160 x 200 um) is what RSA reaches, without overlap.
TEST(RandomSequentialAddition, PaperCaseP05)
{
    const Box box(vector::Zero(), vector(160, 160, 200) * um);
    const RandomSequentialAddition rsa(box, box.bounds(), InsertionSettings{});
    const std::vector<scalar> r = binaryRadii(5000, 4 * um, 2 * um, 0.5);
    Random rng(2026, Random::positions);
    const InsertionResult res = rsa.insert(r, rng);
    EXPECT_NEAR(res.solidFraction(), 0.15, 0.005);
    const OverlapCertificate c = certifyCells(res.position, r, box);
    EXPECT_GE(c.minPairGap, 0.0);
    EXPECT_GE(c.minWallGap, 0.0);
}

// Fact: a target that RSA cannot reach stops with the count placed, the fraction reached
// and what to change (monodisperse, target 0.5 > RSA saturation ~0.38).
TEST(RandomSequentialAddition, UnreachableTargetMessage)
{
    const Box box(vector::Zero(), vector(20, 20, 20) * um);
    InsertionSettings s;
    s.maxAttempts = 2000;
    const RandomSequentialAddition rsa(box, box.bounds(), s);
    const scalar R = 1 * um;
    const std::size_t n = std::size_t(0.5 * 8000 / (4.0 / 3.0 * pi));
    const std::vector<scalar> r(n, R);
    Random rng(9, Random::positions);
    try
    {
        rsa.insert(r, rng);
        FAIL() << "no error";
    }
    catch (const FatalError& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("Placed "), std::string::npos) << m;
        EXPECT_NE(m.find("solid fraction reached"), std::string::npos) << m;
        EXPECT_NE(m.find("Raise maxAttempts"), std::string::npos) << m;
        EXPECT_NE(m.find("saturates"), std::string::npos) << m;
    }
}

// Fact: a sphere wider than the region, and a target beyond close packing, are refused
// before any trial, with "Placed 0".
TEST(RandomSequentialAddition, ImpossibleTargetsRefused)
{
    const Box box(vector::Zero(), vector(10, 10, 10) * um);
    const RandomSequentialAddition rsa(box, box.insetWalls(2 * um), InsertionSettings{});
    Random rng(1, Random::positions);
    try { rsa.insert({3.5 * um}, rng); FAIL(); }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("does not fit"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("Placed 0"), std::string::npos);
    }
    const std::vector<scalar> many(300, 1 * um); // 300 * 4.19 / 216 = 5.8 > 0.74
    try { rsa.insert(many, rng); FAIL(); }
    catch (const FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("close packing"), std::string::npos) << e.what();
    }
}

// Fact: the cell certificate finds the same minimum gap as all pairs when it is within reach,
// and counts a planted overlap.
TEST(OverlapCertificate, CellsAgreeWithAllPairs)
{
    const Box box(vector::Zero(), vector(20, 20, 20) * um);
    std::vector<vector> p{vector(5, 5, 5) * um, vector(7.9, 5, 5) * um, vector(15, 15, 15) * um};
    std::vector<scalar> r{1.5 * um, 1.5 * um, 1 * um};
    const OverlapCertificate a = certifyAllPairs(p, r, box), c = certifyCells(p, r, box);
    EXPECT_NEAR(a.minPairGap, -0.1 * um, 1e-15);
    EXPECT_NEAR(c.minPairGap, a.minPairGap, 1e-18);
    EXPECT_EQ(a.overlaps, 1);
    EXPECT_EQ(c.overlaps, 1);
    EXPECT_NEAR(a.minWallGap, 3.5 * um, 1e-15);
}

// Fact: with continuous radii over a factor 8 (four grid levels) in a fully periodic box,
// and in a periodic box only two cells wide (every cell is a neighbour), no pair overlaps
// through any image (brute force over the 27 images).
TEST(RandomSequentialAddition, ManyLevelsAndTinyPeriodicBox)
{
    std::array<FaceType, 6> per;
    per.fill(FaceType::periodic);
    {
        const Box box(vector::Zero(), vector(60, 60, 60) * um, per);
        std::vector<scalar> r(500);
        Random draw(3, Random::radii);
        for (auto& x : r) x = draw.uniform(0.5, 4.0) * um;
        const RandomSequentialAddition rsa(box, box.bounds(), InsertionSettings{});
        Random rng(8, Random::positions);
        const InsertionResult res = rsa.insert(r, rng);
        EXPECT_GE(res.gridLevels, 3);
        EXPECT_GE(bruteMinGap(res.position, r, box), 0.0);
    }
    {
        const Box box(vector::Zero(), vector(10, 10, 10) * um, per);
        const std::vector<scalar> r(6, 2 * um);
        const RandomSequentialAddition rsa(box, box.bounds(), InsertionSettings{});
        Random rng(4, Random::positions);
        const InsertionResult res = rsa.insert(r, rng);
        EXPECT_GE(bruteMinGap(res.position, r, box), 0.0);
        EXPECT_GE(certifyCells(res.position, r, box).minPairGap, 0.0);
    }
}
