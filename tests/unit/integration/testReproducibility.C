// Reproducibility: a run stopped at step N and restarted from its saved state (positions,
// velocities, spins, forces, contact history) continues bitwise identically to the
// uninterrupted run; one and two threads give bitwise identical results (the summation
// order is fixed, contactForces.H).
#include "scene.H"

#include <random>

using namespace packFoam;
using namespace packFoam::test;

namespace
{

using Model = ContactModel<HertzViscoelastic, MindlinDeresiewicz, ConstantTorqueRolling>;

ParticleCloud pile(unsigned seed)
{
    // A lattice column standing on the floor, touching (overlap 1e-11 m, about the
    // overlap under the column's weight), with small random velocities: many
    // contacts stay open for hundreds of steps, so the history matters to the restart.
    std::mt19937_64 rng(seed);
    std::normal_distribution<scalar> nd(0, 1e-4);
    ParticleCloud c;
    const scalar R = 2e-6, a = 2 * R - 1e-11;
    int id = 0;
    for (int k = 0; k < 8; ++k)
        for (int j = 0; j < 5; ++j)
            for (int i = 0; i < 5; ++i)
            {
                c.addParticle(vector(R + 0.5e-6 + i * a, R + 0.5e-6 + j * a, R - 1e-11 + k * a), R, 0, id++,
                              vector(nd(rng), nd(rng), nd(rng)), vector::Zero());
            }
    setMass(c);
    return c;
}

struct PileRun
{
    ParticleCloud cloud;
    std::unique_ptr<Stepper<Model>> s;
    scalar dt = 2e-9;
    PileRun(ParticleCloud c, int threads, label startStep, bool forcesKnown, const ContactHistory* h)
    : cloud(std::move(c))
    {
        StepperSettings st;
        st.skin = 0.4e-6;
        st.resortInterval = 400;
        st.nThreads = threads;
        st.parallelThreshold = 0; // exercise the threaded path even for a small scene
        s = std::make_unique<Stepper<Model>>(Model(), table<Model>({hertz(5e-9), mindlin(0.3), {0.002}}),
                                              box(40e-6, true, 60e-6), vector(0, 0, -9.81), st, cloud);
        if (h) s->importHistory(*h, cloud);
        s->initialise(cloud, startStep, dt, forcesKnown);
    }
    void steps(int n) { for (int k = 0; k < n; ++k) s->step(cloud, dt); }
};

void expectIdentical(const ParticleCloud& a, const ParticleCloud& b)
{
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        ASSERT_EQ(a.origId()[i], b.origId()[i]);
        for (int d = 0; d < 3; ++d)
        {
            ASSERT_EQ(a.position()[i][d], b.position()[i][d]) << "particle " << i;
            ASSERT_EQ(a.U()[i][d], b.U()[i][d]);
            ASSERT_EQ(a.omega()[i][d], b.omega()[i][d]);
        }
    }
}

} // namespace

TEST(Reproducibility, RestartIsBitwiseIdentical)
{
    PileRun full(pile(3), 1, 0, false, nullptr);
    full.steps(6000);
    // Save the state at step 6000 as a time directory would.
    const ParticleCloud saved = full.cloud;
    const ContactHistory history = full.s->exportHistory(full.cloud);
    ASSERT_GT(history.size(), 10u); // there are open contacts to carry
    full.steps(2500);

    PileRun restarted(saved, 1, 6000, true, &history);
    restarted.steps(2500);
    expectIdentical(full.cloud, restarted.cloud);
}

TEST(Reproducibility, ThreadCountDoesNotChangeResults)
{
#ifndef PACKFOAM_OPENMP
    GTEST_SKIP() << "built without OpenMP";
#endif
    PileRun one(pile(5), 1, 0, false, nullptr);
    PileRun two(pile(5), 2, 0, false, nullptr);
    one.steps(1500);
    two.steps(1500);
    expectIdentical(one.cloud, two.cloud);
}
