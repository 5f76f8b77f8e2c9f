// The cohesion pass (cohesionForces.H, cohesionLanes.H) against a brute-force reference
// written here: every pair i < j of the cloud, the minimum image by hand, the force from
// LennardJonesGap::force(r) (the law as a function of r, not the pass's F/r from r^2), the
// walls by the equal-sphere image. Two species with their own strengths (a bond number, an
// energy, one species pair without cohesion), periodic sides and walls, pairs in contact,
// in the gap and beyond the cutoff, particles with any number of pairs (idle lanes).
// Then: identical bits for any thread count, and for lists that hold different sets of
// out-of-range pairs (what a restart's fresh list is), and the vector kernel against the
// portable one.
#include "scene.H"

#include <random>

using namespace packFoam;
using namespace packFoam::test;

namespace
{

const vector gravity(0, 0, -9.81);

struct Scene
{
    ParticleCloud cloud;
    Box box;
    CohesionTable table;
};

// n spheres of two species in an L^3 box (periodic in x and y or walls everywhere); pairs
// may overlap a little (contacts get no cohesion).
Scene makeScene(bool periodicSides, int n, unsigned seed)
{
    const scalar L = 30e-6;
    const FaceType side = periodicSides ? FaceType::periodic : FaceType::wall;
    Scene s{ParticleCloud(), Box(vector::Zero(), vector(L, L, L), {side, side, side, side, FaceType::wall, FaceType::wall}),
            CohesionTable()};
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<scalar> u(0, 1);
    while (int(s.cloud.size()) < n)
    {
        const int type = u(rng) < 0.5 ? 0 : 1;
        const scalar R = (type == 0 ? 2e-6 : 1e-6) * (0.9 + 0.2 * u(rng));
        const vector x(u(rng) * L, u(rng) * L, R + 0.1e-6 + u(rng) * (L - 2 * R - 0.2e-6));
        bool free = true;
        for (std::size_t q = 0; q < s.cloud.size() && free; ++q)
        {
            vector d = x - s.cloud.position()[q];
            if (periodicSides) d = s.box.minimumImage(d);
            free = d.norm() > 0.97 * (R + s.cloud.radius()[q]);
        }
        if (free) s.cloud.addParticle(x, R, type, label(s.cloud.size()));
    }
    s.cloud.setMassFromDensity({2500, 3200});
    s.table.nTypes = 2;
    CohesionCoefficients bond, energy, none, wall;
    bond.byBondNumber = true;
    bond.bondNumber = 1.5;
    energy.epsilon = 3e-17;
    wall.epsilon = 1e-17;
    CohesionCoefficients smallBond = bond;
    smallBond.bondNumber = 0.7;
    s.table.pair = {bond, energy, energy, smallBond};
    s.table.wall = {wall, none};
    (void)none;
    return s;
}

struct Reference
{
    std::vector<vector> force;
    std::vector<scalar> magnitude;
    long activePairs = 0;
    long activeWalls = 0;
    scalar maxForce = 0;
};

Reference bruteForce(const LennardJonesGap& lj, const Scene& s)
{
    const ParticleCloud& c = s.cloud;
    const std::size_t n = c.size();
    const scalar g = gravity.norm();
    Reference ref;
    ref.force.assign(n, vector::Zero());
    ref.magnitude.assign(n, 0);
    const vector L = s.box.max() - s.box.min();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j)
        {
            vector d = c.position()[i] - c.position()[j];
            for (int a = 0; a < 3; ++a) // the minimum image, by hand
                if (s.box.periodic(a)) d[a] -= L[a] * std::round(d[a] / L[a]);
            const scalar r = d.norm();
            const scalar sumR = c.radius()[i] + c.radius()[j];
            const CohesionCoefficients& cc = s.table.between(c.typeId()[i], c.typeId()[j]);
            if (!cc.active()) continue;
            const scalar eps = LennardJonesGap::epsilonOf(cc, sumR, std::min(c.mass()[i], c.mass()[j]), g);
            const scalar F = lj.force(r, sumR, eps);
            if (F == 0) continue;
            ref.force[i] += F / r * d;
            ref.force[j] -= F / r * d;
            ref.magnitude[i] += std::abs(F);
            ref.magnitude[j] += std::abs(F);
            ++ref.activePairs;
            ref.maxForce = std::max(ref.maxForce, std::abs(F));
        }
    if (lj.walls)
        for (std::size_t p = 0; p < n; ++p)
        {
            const CohesionCoefficients& cc = s.table.withWall(c.typeId()[p]);
            if (!cc.active()) continue;
            const scalar R = c.radius()[p];
            const scalar eps = LennardJonesGap::epsilonOf(cc, 2 * R, c.mass()[p], g);
            for (int a = 0; a < 3; ++a)
            {
                if (s.box.periodic(a)) continue;
                const scalar below = lj.force(c.position()[p][a] - s.box.min()[a] + R, 2 * R, eps);
                const scalar above = lj.force(s.box.max()[a] - c.position()[p][a] + R, 2 * R, eps);
                ref.force[p][a] += below - above;
                ref.magnitude[p] += std::abs(below) + std::abs(above);
                ref.activeWalls += (below != 0) + (above != 0);
            }
        }
    return ref;
}

scalar largest(const std::vector<vector>& f)
{
    scalar m = 0;
    for (const vector& v : f) m = std::max(m, v.norm());
    return m;
}

void expectMatches(const LennardJonesGap& lj, const Scene& s, scalar skin, int threads)
{
    NeighbourList list(skin, lj.cutoff, false);
    list.build(s.cloud, s.box);
    CohesionField field;
    const CohesionStatistics st = computeCohesionForces(lj, s.table, s.cloud, list, s.box, gravity, threads, field);
    const Reference ref = bruteForce(lj, s);
    ASSERT_GT(2 * ref.activePairs, long(s.cloud.size())); // the scene exercises the gap
    const scalar Fmax = largest(ref.force);
    scalar Mmax = 0;
    for (scalar m : ref.magnitude) Mmax = std::max(Mmax, m);
    ASSERT_EQ(field.force.size(), s.cloud.size());
    ASSERT_EQ(field.magnitude.size(), s.cloud.size());
    for (std::size_t p = 0; p < s.cloud.size(); ++p)
    {
        EXPECT_LE((field.force[p] - ref.force[p]).norm(), 1e-12 * Fmax) << "particle " << p;
        EXPECT_LE(std::abs(field.magnitude[p] - ref.magnitude[p]), 1e-12 * Mmax) << "particle " << p;
    }
    EXPECT_EQ(st.activePairs, ref.activePairs);
    EXPECT_EQ(st.activeWalls, ref.activeWalls);
    EXPECT_NEAR(st.maxForce, ref.maxForce, 1e-12 * ref.maxForce);
}

LennardJonesGap law(scalar cutoff, bool walls, bool shifted)
{
    LennardJonesGap lj;
    lj.cutoff = cutoff;
    lj.walls = walls;
    lj.cutoffTreatment = shifted ? LennardJonesGap::CutoffTreatment::shiftedForce : LennardJonesGap::CutoffTreatment::plain;
    return lj;
}

} // namespace

TEST(CohesionPass, MatchesAllPairsWithPeriodicSidesAndWalls)
{
    const Scene s = makeScene(true, 160, 11);
    for (scalar cutoff : {3.0, 2.0, 1.5})
        for (bool shifted : {false, true})
        {
            SCOPED_TRACE("cutoff " + std::to_string(cutoff) + (shifted ? " shiftedForce" : " plain"));
            for (int threads : {1, 2}) expectMatches(law(cutoff, true, shifted), s, 0.3e-6, threads);
        }
}

TEST(CohesionPass, MatchesAllPairsInAWalledBox)
{
    const Scene s = makeScene(false, 160, 12);
    for (scalar cutoff : {3.0, 2.0})
        for (bool shifted : {false, true})
            for (bool walls : {false, true})
            {
                SCOPED_TRACE("cutoff " + std::to_string(cutoff) + (shifted ? " shiftedForce" : " plain") +
                             (walls ? " walls" : ""));
                for (int threads : {1, 2}) expectMatches(law(cutoff, walls, shifted), s, 0.3e-6, threads);
            }
}

TEST(CohesionPass, AFewSpheresFillOnlySomeLanes)
{
    // 2 to 9 spheres: every particle has fewer pairs than a batch, or a batch and a part.
    for (int n = 2; n <= 9; ++n)
    {
        const Scene s = makeScene(false, n, 100 + unsigned(n));
        NeighbourList list(30e-6, 3, false); // a skin as large as the box: every pair listed
        list.build(s.cloud, s.box);
        ASSERT_EQ(list.nPairs(), std::size_t(n * (n - 1) / 2));
        CohesionField field;
        const LennardJonesGap lj = law(3, true, false);
        computeCohesionForces(lj, s.table, s.cloud, list, s.box, gravity, 1, field);
        const Reference ref = bruteForce(lj, s);
        const scalar Fmax = std::max(largest(ref.force), 1e-30);
        for (std::size_t p = 0; p < s.cloud.size(); ++p)
            EXPECT_LE((field.force[p] - ref.force[p]).norm(), 1e-12 * Fmax) << n << " spheres, particle " << p;
    }
}

TEST(CohesionPass, ThreadCountsGiveIdenticalBits)
{
#ifndef PACKFOAM_OPENMP
    GTEST_SKIP() << "built without OpenMP";
#endif
    for (bool periodic : {true, false})
    {
        const Scene s = makeScene(periodic, 300, 21);
        const LennardJonesGap lj = law(3, true, false);
        NeighbourList list(0.3e-6, lj.cutoff, false);
        list.build(s.cloud, s.box);
        CohesionField one;
        CohesionWorkspace ws;
        const CohesionStatistics a = computeCohesionForces(lj, s.table, s.cloud, list, s.box, gravity, 1, one, ws, true);
        EXPECT_EQ(ws.boundaryPairs, 0);
        for (int threads : {2, 3, 4})
        {
            CohesionField many;
            const CohesionStatistics b =
                computeCohesionForces(lj, s.table, s.cloud, list, s.box, gravity, threads, many, ws, true);
            EXPECT_EQ(many.force, one.force) << threads << " threads, periodic " << periodic;
            EXPECT_EQ(many.magnitude, one.magnitude) << threads << " threads";
            EXPECT_EQ(b.activePairs, a.activePairs);
            EXPECT_EQ(b.activeWalls, a.activeWalls);
            EXPECT_EQ(b.maxForce, a.maxForce);
            EXPECT_GT(ws.boundaryPairs, 0) << "the ranges share pairs: the cross-range path ran";
        }
        // Without the magnitudes: the same net force, bit for bit.
        CohesionField bare;
        computeCohesionForces(lj, s.table, s.cloud, list, s.box, gravity, 2, bare, ws, false);
        EXPECT_EQ(bare.force, one.force);
        EXPECT_TRUE(bare.magnitude.empty());
    }
}

TEST(CohesionPass, OutOfRangePairsInTheListChangeNoBit)
{
    // A restart builds a fresh list: it holds another set of pairs beyond the cutoff. They
    // must not change the sums.
    for (bool periodic : {true, false})
    {
        const Scene s = makeScene(periodic, 300, 31);
        const LennardJonesGap lj = law(3, true, false);
        NeighbourList tight(0.01e-6, lj.cutoff, false), loose(2e-6, lj.cutoff, false);
        tight.build(s.cloud, s.box);
        loose.build(s.cloud, s.box);
        ASSERT_GT(loose.nPairs(), tight.nPairs() + s.cloud.size());
        for (int threads : {1, 2})
        {
            CohesionField a, b;
            computeCohesionForces(lj, s.table, s.cloud, tight, s.box, gravity, threads, a);
            computeCohesionForces(lj, s.table, s.cloud, loose, s.box, gravity, threads, b);
            EXPECT_EQ(a.force, b.force) << "periodic " << periodic << ", " << threads << " threads";
            EXPECT_EQ(a.magnitude, b.magnitude);
        }
    }
}

TEST(CohesionPass, StrengthsFollowTheListBuild)
{
    // The workspace keeps the strengths of a build; a rebuild after the particles were
    // re-ordered must not reuse them.
    Scene s = makeScene(false, 200, 41);
    const LennardJonesGap lj = law(3, false, false);
    NeighbourList list(0.3e-6, lj.cutoff, false);
    list.build(s.cloud, s.box);
    CohesionWorkspace ws;
    CohesionField first;
    computeCohesionForces(lj, s.table, s.cloud, list, s.box, gravity, 1, first, ws, false);
    std::vector<std::size_t> order(s.cloud.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = order.size() - 1 - k;
    s.cloud.permute(order);
    list.build(s.cloud, s.box);
    CohesionField again;
    computeCohesionForces(lj, s.table, s.cloud, list, s.box, gravity, 1, again, ws, false);
    const Reference ref = bruteForce(lj, s);
    const scalar Fmax = largest(ref.force);
    for (std::size_t p = 0; p < s.cloud.size(); ++p)
        EXPECT_LE((again.force[p] - ref.force[p]).norm(), 1e-12 * Fmax) << "particle " << p;
}

TEST(CohesionPass, VectorKernelGivesThePortableBits)
{
#ifndef PACKFOAM_COHESION_AVX512
    GTEST_SKIP() << "built without AVX-512VL: the portable kernel is the only one";
#else
    const Scene s = makeScene(false, 300, 51);
    for (bool shifted : {false, true})
    {
        const LennardJonesGap lj = law(3, false, shifted);
        NeighbourList list(0.5e-6, lj.cutoff, false);
        list.build(s.cloud, s.box);
        CohesionWorkspace ws;
        CohesionField unused;
        computeCohesionForces(lj, s.table, s.cloud, list, s.box, gravity, 1, unused, ws, false); // fills ws
        const CohesionLaw cl(lj);
        const std::size_t n = s.cloud.size();
        const CohesionInputs in{s.cloud.position().data(), s.cloud.radius().data(), ws.packed.data(),
                                ws.partner.data(), nullptr, ws.strength.data()};
        std::vector<scalar> A(4 * n, 0), B(4 * n, 0);
        CohesionCompacted ownA(std::size_t(ws.maxPairs)), ownB(std::size_t(ws.maxPairs));
        CohesionLanes lanesA, lanesB;
        for (int l = 0; l < cohesionLaneCount; ++l)
            lanesA.maxForce2[l] = lanesA.activeCount[l] = lanesB.maxForce2[l] = lanesB.activeCount[l] = 0;
        long tested = 0;
        auto compare = [&](auto shiftedTag) {
            constexpr bool S = decltype(shiftedTag)::value;
            for (std::size_t i = 0; i < n; ++i)
            {
                const int k0 = list.offset()[i], k1 = list.offset()[i + 1];
                const int a = cohesionPairsOfPortable<false, S, true>(cl, in, i, k0, k1, n, A.data(), lanesA, ownA);
                const int b = cohesionPairsOfAvx512<S, true>(cl, in, i, k0, k1, n, B.data(), lanesB, ownB);
                ASSERT_EQ(a, b) << "particle " << i;
                for (std::size_t q = 0; q < std::size_t(a); ++q)
                {
                    EXPECT_EQ(ownA.fx[q], ownB.fx[q]);
                    EXPECT_EQ(ownA.fy[q], ownB.fy[q]);
                    EXPECT_EQ(ownA.fz[q], ownB.fz[q]);
                    EXPECT_EQ(ownA.magnitude[q], ownB.magnitude[q]);
                }
                tested += a;
            }
        };
        if (shifted) compare(std::true_type());
        else compare(std::false_type());
        EXPECT_EQ(A, B) << (shifted ? "shiftedForce" : "plain");
        EXPECT_GT(tested, long(10 * n));
    }
#endif
}
