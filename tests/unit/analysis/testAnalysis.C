// The analysis classes on small hand-built configurations, with the answers worked out by
// hand here: a sphere cut in half by a region face and one cut to an eighth at a corner;
// the bulk region of a box and a pile; a simple cubic lattice (z = 6 inside, 4.8 over a
// 5x5x5 block, species checkerboard: all contacts unlike); zeta of a pair in the gap and
// a lone sphere; K, K_rot and U_g of one sphere.
#include "cohesionForces.H"
#include "bulkRegion.H"
#include "observables.H"

#include <gtest/gtest.h>
#include <cmath>

using namespace packFoam;

namespace
{
const scalar rho = 2500 / pi;
void add(ParticleCloud& c, const vector& x, scalar R, int type = 0, const vector& U = vector::Zero(),
         const vector& w = vector::Zero())
{
    c.addParticle(x, R, type, label(c.size()), U, w);
}
Box wallBox(const vector& lo, const vector& hi) { return Box(lo, hi); }
} // namespace

TEST(Analysis, PackingDensityCountsCutSpheresExactly)
{
    const scalar um = 1e-6, R = 2 * um;
    ParticleCloud c;
    add(c, vector(5, 5, 5) * um, R);       // inside: V
    add(c, vector(5, 5, 10) * um, R);      // centre on the top face: V/2
    add(c, vector(0, 0, 0) * um, R);       // centre on a corner: V/8
    add(c, vector(15, 15, 15) * um, R);    // outside: 0
    c.setMassFromDensity({rho});
    const Box box = wallBox(vector(-10, -10, -10) * um, vector(20, 20, 20) * um);
    AxisAlignedBox region;
    region.min = vector::Zero();
    region.max = vector(10, 10, 10) * um;
    PackingDensity p;
    p.compute(c, box, region);
    const scalar V = 4.0 / 3.0 * pi * R * R * R;
    EXPECT_NEAR(p.solidVolume(), V * (1 + 0.5 + 0.125), 1e-12 * V);
    EXPECT_NEAR(p.regionVolume(), 1000 * um * um * um, 1e-25);
    EXPECT_NEAR(p.phi(), V * 1.625 / (1e3 * um * um * um), 1e-12);
}

TEST(Analysis, BulkRegionInsetFromWallsAndToppedByThePile)
{
    const scalar um = 1e-6;
    ParticleCloud c;
    add(c, vector(20, 20, 28) * um, 2 * um); // top at 30 um
    add(c, vector(10, 10, 4) * um, 4 * um);  // top at 8 um
    c.setMassFromDensity({rho});
    const Box box = wallBox(vector::Zero(), vector(40, 40, 60) * um);
    BulkRegion b;
    b.compute(c, box, vector(0, 0, -9.81));
    EXPECT_NEAR(b.surfaceHeight(), 30 * um, 1e-15);
    EXPECT_NEAR(b.region().min[0], 5 * um, 1e-15);
    EXPECT_NEAR(b.region().max[1], 35 * um, 1e-15);
    EXPECT_NEAR(b.region().min[2], 5 * um, 1e-15);
    EXPECT_NEAR(b.region().max[2], 25 * um, 1e-15); // 30 - topOffset (= wallOffset 5)
    // A pile filling the box: the top is the top wall's inset.
    add(c, vector(20, 20, 59) * um, 1 * um);
    b.compute(c, box, vector(0, 0, -9.81));
    EXPECT_NEAR(b.region().max[2], 55 * um, 1e-15);
    // Periodic sides are not inset.
    const Box pbox(vector::Zero(), vector(40, 40, 60) * um,
                   {FaceType::periodic, FaceType::periodic, FaceType::wall, FaceType::wall, FaceType::wall, FaceType::wall});
    b.compute(c, pbox, vector(0, 0, -9.81));
    EXPECT_EQ(b.region().min[0], 0);
    EXPECT_NEAR(b.region().min[1], 5 * um, 1e-15);
}

TEST(Analysis, CoordinationOfSimpleCubicLattice)
{
    const scalar um = 1e-6, R = 1 * um, a = 2 * R * (1 - 1e-3);
    ParticleCloud c;
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j)
            for (int k = 0; k < 5; ++k) add(c, vector(10 * um + i * a, 10 * um + j * a, 10 * um + k * a), R, (i + j + k) % 2);
    c.speciesNames() = {"even", "odd"};
    c.setMassFromDensity({rho, rho});
    const Box box = wallBox(vector::Zero(), vector(40, 40, 40) * um);
    // Inner 3x3x3 block: every one has 6 contacts, all with the other species.
    AxisAlignedBox inner;
    inner.min = vector::Constant(10 * um + 0.5 * a);
    inner.max = vector::Constant(10 * um + 3.5 * a);
    Coordination z;
    z.compute(c, box, inner);
    EXPECT_EQ(z.particlesInRegion(), 27);
    EXPECT_DOUBLE_EQ(z.z(), 6);
    EXPECT_DOUBLE_EQ(z.z(0, 1), 6);
    EXPECT_DOUBLE_EQ(z.z(1, 0), 6);
    EXPECT_DOUBLE_EQ(z.z(0, 0), 0);
    EXPECT_EQ(z.particlesInRegion(0) + z.particlesInRegion(1), 27);
    // The whole block: 3 x 5 x 5 x 4 = 300 contacts, 600 ends over 125 particles.
    z.compute(c, box, box.bounds());
    EXPECT_DOUBLE_EQ(z.z(), 4.8);
    ContactAnalysis ca;
    ca.compute(c, box);
    EXPECT_EQ(ca.contacts(), 300);
    EXPECT_EQ(ca.wallContacts(), 0);
    EXPECT_NEAR(ca.maxOverlapRatio(), (2 * R - a) / R, 1e-9);
}

TEST(Analysis, CohesionRatioOfAPairAndALoneSphere)
{
    const scalar um = 1e-6, R = 2 * um, eps = 1e-16, g = 9.81;
    ParticleCloud c;
    add(c, vector(20, 20, 20) * um, R);
    add(c, vector(20 + 1.2 * 4, 20, 20) * um, R); // r = 1.2 (Ri + Rj)
    add(c, vector(60, 60, 60) * um, R);          // far: no force
    c.setMassFromDensity({rho});
    const Box box = wallBox(vector::Zero(), vector(100, 100, 100) * um);
    LennardJonesGap lj;
    CohesionTable t;
    t.nTypes = 1;
    t.pair.assign(1, CohesionCoefficients{eps, 0, false});
    t.wall = t.pair;
    // The field from the solver's cohesion pass (the observer takes it, as at run time).
    CohesionField field;
    evaluateCohesionField(lj, t, c, box, vector(0, 0, -g), field);
    CohesionRatio z;
    z.compute(c, vector(0, 0, -g), field);
    // By hand: F = 24 eps/sigma [2 (sigma/r)^13 - (sigma/r)^7] at r = 1.2 (2R).
    const scalar sigma = 4 * um / std::pow(2.0, 1.0 / 6.0), r = 4.8 * um;
    const scalar F = std::abs(24 * eps / sigma * (2 * std::pow(sigma / r, 13) - std::pow(sigma / r, 7)));
    const scalar m = rho * 4.0 / 3.0 * pi * R * R * R;
    EXPECT_NEAR(z.zeta(), (2 * F / 3) / (m * g), 1e-10 * z.zeta());
    EXPECT_NEAR(z.zetaPairSum(), z.zeta(), 1e-12);
    EXPECT_EQ(z.bondedParticles(), 2);
}

TEST(Analysis, EnergyOfOneSphere)
{
    const scalar R = 2e-6, g = 9.81;
    ParticleCloud c;
    add(c, vector(1e-5, 1e-5, 3e-5), R, 0, vector(0.01, 0, 0.02), vector(0, 100, 0));
    c.setMassFromDensity({rho});
    EnergyAnalysis e;
    e.compute(c, vector(0, 0, -g), vector(0, 0, 1e-5));
    const scalar m = rho * 4.0 / 3.0 * pi * R * R * R;
    EXPECT_NEAR(e.translational(), 0.5 * m * 5e-4, 1e-12 * m * 5e-4);
    EXPECT_NEAR(e.rotational(), 0.5 * 0.4 * m * R * R * 1e4, 1e-12 * m * R * R * 1e4);
    EXPECT_NEAR(e.gravitational(), m * g * 2e-5, 1e-12 * m * g * 2e-5);
    EXPECT_NEAR(e.ratio(), (e.translational() + e.rotational()) / e.gravitational(), 1e-12);
}
