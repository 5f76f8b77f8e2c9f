// The contact pass (contactForces.H: overlap test, compaction, 8-lane batches, ordered
// summation) against a brute-force reference written here: every pair of particles, the
// minimum image by hand, each contact handed to the contact model alone, forces summed in
// plain pair order. A two-species scene with its own coefficients per species pair, random
// overlaps, velocities, spins and tangential history, periodic on x and y (shifted pairs),
// in a dense (most particles touch: 1/|omega| computed for all) and a dilute (a few
// contacts: computed at first use) configuration, with spheres on the floor and the ceiling,
// and contact counts that are not multiples of the lane width. Also: listed pairs and wall
// faces out of contact lose their history, and one and two threads give bitwise identical
// forces.
#include "scene.H"

#include <random>

using namespace packFoam;
using namespace packFoam::test;

namespace
{

using Model = ContactModel<HertzViscoelastic, MindlinDeresiewicz, ConstantTorqueRolling>;

struct Scene
{
    Box box{vector::Zero(), vector(30e-6, 30e-6, 60e-6),
            {FaceType::periodic, FaceType::periodic, FaceType::periodic, FaceType::periodic, FaceType::wall,
             FaceType::wall}};
    ParticleCloud cloud;
    Model::Table coeffs;
};

// n spheres of radius 2 or 1.2 um at random positions in a layer `height` thick (thin = dense,
// many overlaps), one in ten touching the floor and one in twenty the ceiling.
Scene makeScene(int n, scalar height, unsigned seed)
{
    Scene s;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<scalar> u(0, 1);
    std::normal_distribution<scalar> nd(0, 1);
    for (int p = 0; p < n; ++p)
    {
        const int type = p % 2;
        const scalar R = type == 0 ? 2e-6 : 1.2e-6;
        vector x(30e-6 * u(rng), 30e-6 * u(rng), 5e-6 + height * u(rng));
        if (p % 10 == 3) x.z() = 0.9 * R;          // touching the floor
        if (p % 20 == 7) x.z() = 60e-6 - 0.95 * R; // touching the ceiling
        s.cloud.addParticle(x, R, type, label(1000 + p), 0.01 * vector(nd(rng), nd(rng), nd(rng)),
                            1e3 * vector(nd(rng), nd(rng), nd(rng)));
    }
    s.cloud.setMassFromDensity({paperMaterial().rho, 2 * paperMaterial().rho});
    s.coeffs.nTypes = 2;
    s.coeffs.pair.resize(4);
    s.coeffs.pair[0] = {hertz(5e-9), mindlin(0.3), {0.002}};
    s.coeffs.pair[1] = s.coeffs.pair[2] = {hertz(3e-9), mindlin(0.5), {0.004}};
    s.coeffs.pair[3] = {hertz(1e-9), mindlin(0.2), {0.001}};
    s.coeffs.wall = {s.coeffs.pair[0], s.coeffs.pair[3]};
    return s;
}

// Random tangential history on every listed pair (the kernel turns it into the tangent plane).
void randomHistory(NeighbourList& list, unsigned seed)
{
    std::mt19937_64 rng(seed);
    std::normal_distribution<scalar> nd(0, 1e-10);
    for (auto& t : list.deltaT()) t = vector(nd(rng), nd(rng), nd(rng));
}

struct Reference
{
    std::vector<vector> F, T;
    long contacts = 0, wallContacts = 0;
    std::vector<vector> deltaT;     // per listed pair, after the step
    std::vector<vector> wallDeltaT; // per particle and face, after the step
};

Reference bruteForce(const Scene& s, const NeighbourList& list, const std::vector<vector>& wallHistory,
                     const vector& gravity, scalar dt)
{
    const ParticleCloud& c = s.cloud;
    const std::size_t n = c.size();
    Reference ref;
    ref.F.assign(n, vector::Zero());
    ref.T.assign(n, vector::Zero());
    ref.deltaT = list.deltaT();
    ref.wallDeltaT = wallHistory;
    const Model model;
    for (std::size_t i = 0; i < n; ++i) ref.F[i] = c.mass()[i] * gravity;
    const vector L = s.box.span();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j)
        {
            vector d = c.position()[i] - c.position()[j];
            for (int a = 0; a < 2; ++a) d[a] -= L[a] * std::round(d[a] / L[a]);
            const scalar Ri = c.radius()[i], Rj = c.radius()[j];
            const scalar dist = d.norm();
            if (dist >= Ri + Rj) continue;
            // The pair's history slot: the list holds it under i (partners sorted, j > i).
            int slot = -1;
            for (int k = list.offset()[i]; k < list.offset()[i + 1]; ++k)
                if (list.partner()[std::size_t(k)] == int(j)) slot = k;
            EXPECT_GE(slot, 0) << "pair " << i << "-" << j << " in contact but not listed";
            if (slot < 0) continue;
            ContactGeometry g;
            g.n = d / dist;
            g.deltaN = Ri + Rj - dist;
            g.Ri = Ri;
            g.Rj = Rj;
            g.leverI = (dist * dist + Ri * Ri - Rj * Rj) / (2 * dist);
            g.leverJ = dist - g.leverI;
            g.effectiveRadius = Ri * Rj / (Ri + Rj);
            g.vij = c.U()[i] - c.U()[j];
            g.omegaI = c.omega()[i];
            g.omegaJ = c.omega()[j];
            g.inertiaI = c.inertia()[i];
            g.inertiaJ = c.inertia()[j]; // inverseSpin not given: the rolling model computes it
            const ContactResult r =
                model.compute(s.coeffs.between(c.typeId()[i], c.typeId()[j]), g, dt, ref.deltaT[std::size_t(slot)]);
            ref.F[i] += r.forceOnI;
            ref.F[j] -= r.forceOnI;
            ref.T[i] += r.torqueOnI;
            ref.T[j] += r.torqueOnJ;
            ++ref.contacts;
        }
    // Walls (z faces 4 and 5): a sphere of infinite radius that does not move (contact.H).
    for (std::size_t p = 0; p < n; ++p)
        for (int f = 4; f < 6; ++f)
        {
            const scalar R = c.radius()[p];
            const scalar h = f == 4 ? c.position()[p].z() - s.box.min().z() : s.box.max().z() - c.position()[p].z();
            if (h >= R) continue;
            ContactGeometry g;
            g.n = vector(0, 0, f == 4 ? 1 : -1);
            g.deltaN = R - h;
            g.Ri = g.effectiveRadius = R;
            g.leverI = h;
            g.vij = c.U()[p];
            g.omegaI = c.omega()[p];
            g.inertiaI = c.inertia()[p];
            const ContactResult r = model.compute(s.coeffs.withWall(c.typeId()[p]), g, dt, ref.wallDeltaT[6 * p + std::size_t(f)]);
            ref.F[p] += r.forceOnI;
            ref.T[p] += r.torqueOnI;
            ++ref.wallContacts;
        }
    return ref;
}

scalar largest(const std::vector<vector>& v)
{
    scalar m = 0;
    for (const auto& x : v) m = std::max(m, x.norm());
    return m;
}

void checkAgainstBruteForce(int n, scalar height, unsigned seed, bool expectDense)
{
    Scene s = makeScene(n, height, seed);
    NeighbourList list(0.3e-6);
    list.build(s.cloud, s.box);
    randomHistory(list, seed + 1);
    ASSERT_TRUE(list.hasShift()) << "the scene should have pairs across the periodic sides";
    const vector gravity(0, 0, -9.81);
    const scalar dt = 2e-9;
    WallContacts walls(s.box);
    walls.resize(s.cloud.size());
    std::vector<vector> wallHistory(6 * s.cloud.size(), vector::Zero());
    std::mt19937_64 rng(seed + 2);
    std::normal_distribution<scalar> nd(0, 1e-10);
    for (std::size_t p = 0; p < s.cloud.size(); p += 3)
        for (int f = 4; f < 6; ++f) walls.deltaT(p, f) = wallHistory[6 * p + std::size_t(f)] = vector(nd(rng), nd(rng), 0);
    const Reference ref = bruteForce(s, list, wallHistory, gravity, dt);
    const std::vector<vector> historyBefore = list.deltaT();
    const WallContacts wallsBefore = walls;
    PairResults scratch;
    const ContactStatistics st = computeContactForces(Model(), s.coeffs, s.cloud, list, walls, s.box, gravity, dt, 1, scratch);
    EXPECT_EQ(st.contacts, ref.contacts);
    EXPECT_EQ(st.wallContacts, ref.wallContacts);
    EXPECT_GT(ref.wallContacts % 8, 0) << "choose a scene whose wall contact count leaves idle lanes";
    EXPECT_GT(ref.contacts % 8, 0) << "choose a scene whose contact count leaves idle lanes";
    EXPECT_EQ(2 * ref.contacts >= long(n), expectDense) << ref.contacts << " contacts of " << n << " particles";

    const scalar Fmax = largest(ref.F), Tmax = largest(ref.T);
    ASSERT_GT(Tmax, 0);
    for (std::size_t p = 0; p < s.cloud.size(); ++p)
    {
        EXPECT_LT((s.cloud.force()[p] - ref.F[p]).norm(), 1e-12 * Fmax) << "force on particle " << p;
        EXPECT_LT((s.cloud.torque()[p] - ref.T[p]).norm(), 1e-12 * Tmax) << "torque on particle " << p;
    }
    // History: advanced for contacts (as the reference did), zero for listed pairs out of contact.
    long dropped = 0;
    for (std::size_t k = 0; k < list.nPairs(); ++k)
    {
        const bool touched = ref.deltaT[k] != historyBefore[k];
        if (!touched)
        {
            EXPECT_EQ(list.deltaT()[k], vector::Zero()) << "pair slot " << k << " out of contact kept its history";
            ++dropped;
        }
        else
            EXPECT_LT((list.deltaT()[k] - ref.deltaT[k]).norm(), 1e-12 * ref.deltaT[k].norm() + 1e-30) << "slot " << k;
    }
    EXPECT_GT(dropped, 0) << "the scene should list pairs that do not touch";
    long wallDropped = 0;
    for (std::size_t p = 0; p < s.cloud.size(); ++p)
        for (int f = 4; f < 6; ++f)
        {
            const vector& expected = ref.wallDeltaT[6 * p + std::size_t(f)];
            const vector& got = static_cast<const WallContacts&>(walls).deltaT(p, f);
            const scalar h = f == 4 ? s.cloud.position()[p].z() : 60e-6 - s.cloud.position()[p].z();
            if (h >= s.cloud.radius()[p])
            {
                EXPECT_EQ(got, vector::Zero()) << "particle " << p << " face " << f << " kept its history off the wall";
                wallDropped += static_cast<const WallContacts&>(wallsBefore).deltaT(p, f) != vector::Zero();
            }
            else
                EXPECT_LT((got - expected).norm(), 1e-12 * expected.norm() + 1e-30) << "particle " << p << " face " << f;
        }
    EXPECT_GT(wallDropped, 0) << "the scene should have wall history to drop";

    // Two threads: the same bits.
    Scene s2 = makeScene(n, height, seed);
    NeighbourList list2(0.3e-6);
    list2.build(s2.cloud, s2.box);
    randomHistory(list2, seed + 1);
    WallContacts walls2 = wallsBefore;
    PairResults scratch2;
    const ContactStatistics st2 =
        computeContactForces(Model(), s2.coeffs, s2.cloud, list2, walls2, s2.box, gravity, dt, 2, scratch2);
    EXPECT_EQ(st2.contacts, st.contacts);
    EXPECT_EQ(st2.sliding, st.sliding);
    EXPECT_EQ(st2.maxOverlapRatio, st.maxOverlapRatio);
    for (std::size_t p = 0; p < s.cloud.size(); ++p)
    {
        EXPECT_EQ(s2.cloud.force()[p], s.cloud.force()[p]) << "particle " << p;
        EXPECT_EQ(s2.cloud.torque()[p], s.cloud.torque()[p]) << "particle " << p;
    }
    EXPECT_EQ(list2.deltaT(), list.deltaT());
    EXPECT_EQ(st2.wallContacts, st.wallContacts);
}

} // namespace

TEST(ContactPass, DenseSceneMatchesBruteForce)
{
    checkAgainstBruteForce(301, 6e-6, 11, true);
}

TEST(ContactPass, DiluteSceneMatchesBruteForce)
{
    checkAgainstBruteForce(203, 45e-6, 7, false);
}
