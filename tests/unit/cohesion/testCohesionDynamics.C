// The cohesion pass inside the stepper: a bound pair (damping off, frictionless) conserves
// K + U_LJ + Hertz elastic energy, computed here by brute force; the wall attraction by the
// equal-sphere convention; identical bits for 1 and 2 threads; multiple time stepping
// (impulse and held) stays close to k = 1; the advisor's cohesion limit by hand.
#include "scene.H"

#include <random>

using namespace packFoam;
using namespace packFoam::test;

namespace
{

using Frictionless = ContactModel<HertzViscoelastic, NoTangential, NoRolling>;

CohesionSetup ljSetup(scalar eps, int nTypes = 1)
{
    CohesionSetup s;
    CohesionCoefficients c;
    c.epsilon = eps;
    s.table.nTypes = nTypes;
    s.table.pair.assign(std::size_t(nTypes * nTypes), c);
    s.table.wall.assign(std::size_t(nTypes), c);
    return s;
}

scalar kinetic(const ParticleCloud& c)
{
    scalar K = 0;
    for (std::size_t i = 0; i < c.size(); ++i) K += 0.5 * c.mass()[i] * c.U()[i].squaredNorm();
    return K;
}

// K + U_LJ + Hertz elastic by brute force over all pairs (no walls in range).
scalar totalEnergy(const ParticleCloud& c, const HertzViscoelastic::Coeffs& k, const LennardJonesGap& lj, scalar eps)
{
    scalar U = kinetic(c);
    for (std::size_t i = 0; i < c.size(); ++i)
        for (std::size_t j = i + 1; j < c.size(); ++j)
        {
            const scalar sumR = c.radius()[i] + c.radius()[j];
            const scalar r = (c.position()[i] - c.position()[j]).norm();
            U += lj.potential(r, sumR, eps);
            const scalar d = sumR - r;
            if (d > 0)
                U += 4.0 / 15.0 * k.E * std::sqrt(c.radius()[i] * c.radius()[j] / sumR) * std::pow(d, 2.5);
        }
    return U;
}

struct BoundPairRun
{
    scalar worstRelative = 0; // max |E - E0| / eps
    long contactSteps = 0;
    scalar minR = 1, maxR = 0;
    std::vector<vector> x;
    scalar dt = 0, wellPeriod = 0; // the step and 2 pi sqrt(m_eff / (72 eps / (Ri + Rj)^2))
};

BoundPairRun boundPair(int interval, LennardJonesGap::UpdateMode mode, int steps)
{
    const scalar R1 = 2e-6, R2 = 3e-6, eps = 1e-15, L = 100e-6;
    ParticleCloud c;
    addSphere(c, vector(L / 2 - 0.65 * (R1 + R2), L / 2, L / 2), R1, vector(0, 1e-3, 0));
    addSphere(c, vector(L / 2 + 0.65 * (R1 + R2), L / 2, L / 2), R2);
    setMass(c);
    const HertzViscoelastic::Coeffs k = hertz(0);
    CohesionSetup cs = ljSetup(eps);
    cs.model.updateInterval = interval;
    cs.model.updateMode = mode;
    const scalar mEff = c.mass()[0] * c.mass()[1] / (c.mass()[0] + c.mass()[1]);
    const scalar vIn = std::sqrt(2 * cs.model.wellDepth(R1 + R2, eps) / mEff);
    const scalar dt = HertzViscoelastic::contactTime(k.E, R1 * R2 / (R1 + R2), mEff, vIn) / 100;
    StepperSettings st;
    st.skin = 0.2 * R1;
    Stepper<Frictionless> s(Frictionless(), table<Frictionless>({k, {}, {}}), box(L), vector::Zero(), st, c, &cs);
    s.initialise(c, 0, dt, false);
    const scalar E0 = totalEnergy(c, k, cs.model, eps);
    BoundPairRun out;
    out.dt = dt;
    out.wellPeriod = 2 * pi * std::sqrt(mEff / LennardJonesGap::contactStiffness(R1 + R2, eps));
    for (int n = 0; n < steps; ++n)
    {
        const auto stats = s.step(c, dt);
        out.contactSteps += stats.contacts;
        const scalar r = (c.position()[0] - c.position()[1]).norm() / (R1 + R2);
        out.minR = std::min(out.minR, r);
        out.maxR = std::max(out.maxR, r);
        if (n % 10 == 0) out.worstRelative = std::max(out.worstRelative, std::abs(totalEnergy(c, k, cs.model, eps) - E0) / eps);
    }
    out.x = c.position();
    return out;
}

} // namespace

TEST(CohesionDynamics, BoundPairConservesEnergyWithDampingOff)
{
    const BoundPairRun run = boundPair(1, LennardJonesGap::UpdateMode::impulse, 60000);
    EXPECT_GT(run.contactSteps, 100); // it fell into the well and hit
    EXPECT_LT(run.minR, 1.0);
    EXPECT_NEAR(run.maxR, 1.3, 0.01); // and came back out to where it started (bound)
    EXPECT_LT(run.worstRelative, 2e-3);
}

TEST(CohesionDynamics, MultipleTimeSteppingStaysCloseToEveryStep)
{
    const BoundPairRun ref = boundPair(1, LennardJonesGap::UpdateMode::impulse, 20000);
    const BoundPairRun held1 = boundPair(1, LennardJonesGap::UpdateMode::held, 20000);
    EXPECT_EQ(ref.x, held1.x); // k = 1: the two modes are the same thing
    for (auto mode : {LennardJonesGap::UpdateMode::impulse, LennardJonesGap::UpdateMode::held})
    {
        const BoundPairRun k5 = boundPair(5, mode, 20000);
        EXPECT_LT(k5.worstRelative, 0.05);
        EXPECT_NEAR(k5.maxR, ref.maxR, 0.01);
    }
}

TEST(CohesionDynamics, WallAttractionUsesEqualSphereImage)
{
    const scalar R = 2e-6, L = 100e-6, eps = 1e-15, h = 1.4 * R;
    ParticleCloud c;
    addSphere(c, vector(L / 2, L / 2, h), R);
    setMass(c);
    CohesionSetup cs = ljSetup(eps);
    StepperSettings st;
    for (bool walls : {false, true})
    {
        cs.model.walls = walls;
        Stepper<Frictionless> s(Frictionless(), table<Frictionless>({hertz(0), {}, {}}), box(L), vector::Zero(), st, c, &cs);
        ParticleCloud cc = c;
        s.initialise(cc, 0, 1e-9, false);
        const scalar expected = walls ? cs.model.force(h + R, 2 * R, eps) : 0;
        EXPECT_NEAR(cc.force()[0][2], expected, 1e-12 * std::abs(cs.model.force(h + R, 2 * R, eps)));
        EXPECT_EQ(cc.force()[0][0], 0);
        if (walls)
        {
            EXPECT_LT(cc.force()[0][2], 0); // towards the floor
        }
    }
}

TEST(CohesionDynamics, ThreadCountGivesIdenticalBits)
{
#ifndef PACKFOAM_OPENMP
    GTEST_SKIP() << "built without OpenMP";
#endif
    auto run = [](int threads) {
        std::mt19937_64 rng(3);
        std::uniform_real_distribution<scalar> u(0, 1);
        const scalar R = 2e-6, L = 40e-6;
        ParticleCloud c;
        while (c.size() < 150)
        {
            const vector x(R + u(rng) * (L - 2 * R), R + u(rng) * (L - 2 * R), R + u(rng) * (L - 2 * R));
            bool free = true;
            for (const vector& y : c.position()) free = free && (x - y).norm() > 2.1 * R;
            if (free) addSphere(c, x, R * (0.8 + 0.4 * u(rng)), vector(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5) * 0.02);
        }
        setMass(c);
        CohesionSetup cs = ljSetup(1e-16);
        cs.model.walls = true;
        StepperSettings st;
        st.nThreads = threads;
        st.parallelThreshold = 0; // exercise the threaded path even for a small scene
        st.resortInterval = 200;
        Stepper<Frictionless> s(Frictionless(), table<Frictionless>({hertz(5e-9), {}, {}}), box(L), vector(0, 0, -9.81), st, c, &cs);
        s.initialise(c, 0, 2e-9, false);
        long active = 0;
        for (int n = 0; n < 1000; ++n)
        {
            s.step(c, 2e-9);
            active += s.lastCohesionStatistics().activePairs;
        }
        EXPECT_GT(active, 1000);
        return std::make_pair(c.position(), c.force());
    };
    const auto a = run(1), b = run(2);
    EXPECT_EQ(a.first, b.first);
    EXPECT_EQ(a.second, b.second);
}

TEST(CohesionDynamics, AdvisorAccountsForTheWell)
{
    const Material m = paperMaterial();
    const scalar R = 2e-6, v = 0.01;
    const std::vector<SpeciesProperties> species{{"small", R, m}};
    const Frictionless::Table t = table<Frictionless>({hertz(0), {}, {}});
    const TimeStepAdvice off = adviseTimeStep(species, Frictionless(), t, true, v);
    EXPECT_FALSE(std::isfinite(off.cohesion));
    TimeStepAdvisorSettings s;
    s.cohesion = true;
    s.cohesionTable = ljSetup(1e-13).table; // a very deep well: it sets the speed and dt
    const TimeStepAdvice on = adviseTimeStep(species, Frictionless(), t, true, v, s);
    const scalar mass = sphereMass(R), mEff = mass / 2, sumR = 2 * R;
    const scalar k = 72 * 1e-13 / (sumR * sumR);
    EXPECT_NEAR(on.cohesion, 2 * pi * std::sqrt(mEff / k) / 50, 1e-9 * on.cohesion); // walls off: the pair
    const scalar depth = s.cohesionModel.wellDepth(sumR, 1e-13);
    EXPECT_NEAR(on.cohesionSpeed, std::sqrt(2 * depth / mEff), 1e-9 * on.cohesionSpeed);
    const scalar vPair = std::sqrt(v * v + 2 * depth / mEff);
    EXPECT_NEAR(on.contact, std::min(HertzViscoelastic::contactTime(t.between(0, 0).normal.E, R / 2, mEff, vPair),
                                     HertzViscoelastic::contactTime(t.withWall(0).normal.E, R, mass, v)) / 50,
                1e-9 * on.contact);
    EXPECT_LT(on.dtMax, off.dtMax);
}

TEST(CohesionDynamics, RestartIsBitwiseIdenticalWithCohesion)
{
    using Model = ContactModel<HertzViscoelastic, MindlinDeresiewicz, NoRolling>;
    // A loose column: cohesion pulls neighbours together across the gaps.
    auto column = [] {
        ParticleCloud c;
        const scalar R = 2e-6, a = 2.3 * R;
        int id = 0;
        for (int k = 0; k < 6; ++k)
            for (int j = 0; j < 4; ++j)
                for (int i = 0; i < 4; ++i)
                    c.addParticle(vector(R + 1e-6 + i * a, R + 1e-6 + j * a, R + 0.2e-6 + k * a), R, 0, id++);
        setMass(c);
        return c;
    };
    for (auto mode : {LennardJonesGap::UpdateMode::impulse, LennardJonesGap::UpdateMode::held})
    {
        for (int k : {1, 3})
        {
            CohesionCoefficients cc;
            cc.byBondNumber = true;
            cc.bondNumber = 2;
            CohesionSetup cs;
            cs.table.nTypes = 1;
            cs.table.pair.assign(1, cc);
            cs.table.wall.assign(1, cc);
            cs.model.walls = true;
            cs.model.updateInterval = k;
            cs.model.updateMode = mode;
            StepperSettings st;
            st.skin = 0.4e-6;
            st.resortInterval = 300;
            const scalar dt = 2e-9;
            const Box b = box(40e-6, true, 60e-6);
            const vector g(0, 0, -9.81);
            ParticleCloud full = column();
            Stepper<Model> s(Model(), table<Model>({hertz(5e-9), mindlin(0.3), {}}), b, g, st, full, &cs);
            s.initialise(full, 0, dt, false);
            for (int n = 0; n < 1500; ++n) s.step(full, dt);
            // restart at step 1500 (1500 % 3 == 0) or, for held, that is the only exact kind
            const label restartStep = (mode == LennardJonesGap::UpdateMode::held) ? 1500 : 1501;
            if (restartStep == 1501) s.step(full, dt);
            ParticleCloud saved = full;
            const ContactHistory h = s.exportHistory(full);
            for (int n = 0; n < 1000; ++n) s.step(full, dt);
            Stepper<Model> r(Model(), table<Model>({hertz(5e-9), mindlin(0.3), {}}), b, g, st, saved, &cs);
            r.importHistory(h, saved);
            r.initialise(saved, restartStep, dt, true);
            for (int n = 0; n < 1000; ++n) r.step(saved, dt);
            EXPECT_EQ(saved.position(), full.position()) << "k " << k << " held " << (mode == LennardJonesGap::UpdateMode::held);
            EXPECT_EQ(saved.U(), full.U());
            EXPECT_GT(r.lastCohesionStatistics().activePairs, 10);
        }
    }
}

TEST(CohesionDynamics, UpdateIntervalKeepsTheBoundPairsEnergyInImpulseMode)
{
    // The elastic bound pair (damping off, frictionless) over 60000 steps at k = 1, 2, 5, 10,
    // 20, 50. impulse (r-RESPA) is symplectic: the energy error stays bounded and the pair
    // comes back to its turning point (r = 1.3 (Ri + Rj)) at every k; held is not: it gains
    // energy, so the turning point moves out with k. The numbers are in doc/cohesion.md.
    const BoundPairRun ref = boundPair(1, LennardJonesGap::UpdateMode::impulse, 60000);
    std::printf("dt %.3e s, well period %.3e s = %.0f steps; k = 1: worst %.2e\n", ref.dt, ref.wellPeriod,
                ref.wellPeriod / ref.dt, ref.worstRelative);
    scalar previousHeld = ref.maxR;
    for (int k : {2, 5, 10, 20, 50})
    {
        const BoundPairRun impulse = boundPair(k, LennardJonesGap::UpdateMode::impulse, 60000);
        const BoundPairRun held = boundPair(k, LennardJonesGap::UpdateMode::held, 60000);
        std::printf("k %2d: worst |E - E0| / eps impulse %.2e held %.2e; turning point / (Ri + Rj) impulse %.4f "
                    "held %.4f\n", k, impulse.worstRelative, held.worstRelative, impulse.maxR, held.maxR);
        EXPECT_LT(impulse.worstRelative, 1e-2) << "k " << k;
        EXPECT_NEAR(impulse.maxR, ref.maxR, 1e-3) << "k " << k;
        EXPECT_GT(impulse.contactSteps, 100);
        EXPECT_GT(held.maxR, previousHeld) << "k " << k; // held gains energy, more with k
        EXPECT_GT(held.worstRelative, impulse.worstRelative) << "k " << k;
        previousHeld = held.maxR;
    }
}
