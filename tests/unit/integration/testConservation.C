// Conservation laws: an elastic frictionless gas in a walled box conserves kinetic plus
// Hertz elastic energy (U = 4/15 E sqrt(R) deltaN^(5/2) per contact, computed here by brute
// force over all pairs and walls); a damped, frictional gas in a fully periodic box without
// gravity conserves linear momentum to round-off.
#include "scene.H"

#include <random>

using namespace packFoam;
using namespace packFoam::test;

namespace
{

ParticleCloud gas(int n, scalar L, scalar R, scalar speed, unsigned seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<scalar> u(0, 1);
    std::normal_distribution<scalar> nd(0, speed);
    ParticleCloud c;
    while (int(c.size()) < n)
    {
        const vector x(R + u(rng) * (L - 2 * R), R + u(rng) * (L - 2 * R), R + u(rng) * (L - 2 * R));
        bool free = true;
        for (const vector& y : c.position()) free = free && (x - y).norm() > 2.2 * R;
        if (free) addSphere(c, x, R, vector(nd(rng), nd(rng), nd(rng)));
    }
    setMass(c);
    return c;
}

scalar elasticEnergy(const ParticleCloud& c, const HertzViscoelastic::Coeffs& k, const Box& b)
{
    scalar U = 0;
    for (std::size_t i = 0; i < c.size(); ++i)
    {
        const scalar Ri = c.radius()[i];
        for (std::size_t j = i + 1; j < c.size(); ++j)
        {
            const scalar Rj = c.radius()[j];
            const scalar d = Ri + Rj - (c.position()[i] - c.position()[j]).norm();
            if (d > 0) U += 4.0 / 15.0 * k.E * std::sqrt(Ri * Rj / (Ri + Rj)) * std::pow(d, 2.5);
        }
        for (int a = 0; a < 3; ++a)
            for (const scalar h : {c.position()[i][a] - b.min()[a], b.max()[a] - c.position()[i][a]})
                if (h < Ri) U += 4.0 / 15.0 * k.E * std::sqrt(Ri) * std::pow(Ri - h, 2.5);
    }
    return U;
}

scalar kinetic(const ParticleCloud& c)
{
    scalar K = 0;
    for (std::size_t i = 0; i < c.size(); ++i) K += 0.5 * c.mass()[i] * c.U()[i].squaredNorm();
    return K;
}

} // namespace

TEST(Conservation, ElasticFrictionlessGasConservesEnergy)
{
    using Model = ContactModel<HertzViscoelastic, NoTangential, NoRolling>;
    const scalar R = 2e-6, L = 40e-6, v = 0.05;
    ParticleCloud c = gas(150, L, R, v, 7);
    const HertzViscoelastic::Coeffs k = hertz(0);
    const Box b = box(L);
    const scalar dt = HertzViscoelastic::contactTime(k.E, R / 2, sphereMass(R) / 2, 3 * v) / 100;
    StepperSettings st;
    st.skin = 0.2 * R;
    st.resortInterval = 500;
    Stepper<Model> s(Model(), table<Model>({k, {}, {}}), b, vector::Zero(), st, c);
    s.initialise(c, 0, dt, false);
    const scalar E0 = kinetic(c) + elasticEnergy(c, k, b);
    scalar worst = 0;
    long contacts = 0;
    for (int step = 0; step < 20000; ++step)
    {
        const auto stats = s.step(c, dt);
        contacts += stats.contacts + stats.wallContacts;
        if (step % 500 == 0) worst = std::max(worst, std::abs(kinetic(c) + elasticEnergy(c, k, b) - E0) / E0);
    }
    EXPECT_GT(contacts, 1000); // the gas did collide
    EXPECT_LT(worst, 1e-3);
    EXPECT_LT(std::abs(kinetic(c) + elasticEnergy(c, k, b) - E0) / E0, 1e-3);
}

TEST(Conservation, PeriodicBoxConservesMomentum)
{
    using Model = ContactModel<HertzViscoelastic, MindlinDeresiewicz, NoRolling>;
    const scalar R = 2e-6, L = 30e-6, v = 0.05;
    ParticleCloud c = gas(120, L, R, v, 11);
    const HertzViscoelastic::Coeffs k = hertz(1e-8);
    const Box b = box(L, false);
    const scalar dt = HertzViscoelastic::contactTime(k.E, R / 2, sphereMass(R) / 2, 3 * v) / 60;
    StepperSettings st;
    st.skin = 0.2 * R;
    st.resortInterval = 300;
    Stepper<Model> s(Model(), table<Model>({k, mindlin(0.3), {}}), b, vector::Zero(), st, c);
    s.initialise(c, 0, dt, false);
    auto momentum = [&] {
        vector P = vector::Zero();
        for (std::size_t i = 0; i < c.size(); ++i) P += c.mass()[i] * c.U()[i];
        return P;
    };
    const vector P0 = momentum();
    const scalar K0 = kinetic(c);
    scalar scale = 0;
    for (std::size_t i = 0; i < c.size(); ++i) scale += c.mass()[i] * c.U()[i].norm();
    long contacts = 0;
    for (int step = 0; step < 10000; ++step) contacts += s.step(c, dt).contacts;
    EXPECT_GT(contacts, 500);
    EXPECT_LT((momentum() - P0).norm() / scale, 1e-12);
    EXPECT_LT(kinetic(c), 0.9 * K0); // and it did dissipate
    // Particles crossed the periodic sides and were wrapped back in.
    for (const vector& x : c.position())
        for (int a = 0; a < 3; ++a) EXPECT_LT(std::abs(x[a] - L / 2), L / 2 + 0.2 * R);
}
