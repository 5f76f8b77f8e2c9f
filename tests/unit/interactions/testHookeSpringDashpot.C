// The linear spring-dashpot (hookeSpringDashpot.H) against the damped harmonic oscillator:
// head-on collisions run by the library's collision rig (headOnCollision.H: the solver's
// Stepper, velocity Verlet) give the contact time pi / omega_d and the restitution
// exp(-beta pi / omega_d) = e within 0.5 %, at any impact speed; with the no-attraction clamp,
// e of the closed-form instant the force reaches 0; energy is conserved without damping; the
// time-step advisor takes hooke's own limits. Selected and read from interactionProperties.
#include "headOnCollision.H"
#include "interactionProperties.H"
#include "timeStepAdvisor.H"
#include "withContactModel.H"

#include <gtest/gtest.h>
#include <cmath>
#include <iostream>

using namespace packFoam;

namespace
{

constexpr scalar R = 4e-6;
constexpr scalar rho = 795.774715; // 2500/pi kg/m^3 (the paper's Table 1)
constexpr scalar eTarget = 0.9;
constexpr scalar tcTarget = 2e-8; // [s]

scalar sphereMass() { return rho * 4.0 / 3.0 * pi * R * R * R; }

InteractionProperties properties(const std::string& hookeCoeffs)
{
    const Dictionary pp = Dictionary::parse("species { a { rho 795.774715 [kg/m^3]; Y 1e8 [Pa]; nu 0.3; } }");
    const Dictionary ip = Dictionary::parse("normal { type hooke; hookeCoeffs { " + hookeCoeffs + " } }\n"
                                            "tangential { type none; }\nrolling { type none; }\n");
    return InteractionProperties(pp, ip, {"a"}, {R}, {R});
}

using Model = ContactModel<HookeSpringDashpot, NoTangential, NoRolling>;

Model modelOf(const InteractionProperties& p) { return Model{std::get<HookeSpringDashpot>(p.normal()), {}, {}}; }

// The damped oscillator of effective mass m: omega_d and beta (independent of the model code).
struct Oscillator
{
    scalar omega0, beta, omegaD;
    Oscillator(scalar kn, scalar gamman, scalar m)
    : omega0(std::sqrt(kn / m)), beta(gamman / (2 * m)), omegaD(std::sqrt(kn / m - beta * beta))
    {}
    scalar contactTime() const { return pi / omegaD; }
    scalar restitution() const { return std::exp(-beta * pi / omegaD); }
};

HeadOnResult collide(const InteractionProperties& p, bool wall, scalar v, scalar dt)
{
    const HeadOnSpecies species{{"a"}, {rho}};
    return headOnCollision(modelOf(p), p.contactTable<Model>(), species, 0, R, wall ? -1 : 0, wall ? 0 : R, v, dt);
}

} // namespace

TEST(HookeSpringDashpot, ReadsKnGammanOrRestitutionAndContactTime)
{
    const InteractionProperties direct = properties("kn 50 [N/m]; gamman 2e-9 [kg/s];");
    const auto t = direct.contactTable<Model>();
    EXPECT_EQ(t.between(0, 0).normal.kn, 50);
    EXPECT_EQ(t.withWall(0).normal.gamman, 2e-9);
    EXPECT_TRUE(modelOf(direct).normal.noAttraction);

    // e and t_c on the reference pair (a a): m* = m/2, kn = m* (pi^2 + ln^2 e)/tc^2, gamman = -2 m* ln e/tc.
    const InteractionProperties calibrated = properties("e 0.9; contactTime 2e-8 [s]; noAttraction no;");
    const scalar mEff = sphereMass() / 2, lnE = std::log(eTarget);
    const auto c = calibrated.contactTable<Model>().between(0, 0).normal;
    EXPECT_NEAR(c.kn, mEff * (pi * pi + lnE * lnE) / (tcTarget * tcTarget), 1e-12 * c.kn);
    EXPECT_NEAR(c.gamman, -2 * mEff * lnE / tcTarget, 1e-12 * c.gamman);
    EXPECT_FALSE(modelOf(calibrated).normal.noAttraction);
    EXPECT_THROW(properties("kn 50 [N/m]; e 0.9; contactTime 1e-8 [s];"), std::exception);
    EXPECT_THROW(properties("kn -1 [N/m];"), std::exception);
    EXPECT_THROW(properties("gamman 1e-9 [kg/s];"), std::exception);
}

TEST(HookeSpringDashpot, HeadOnContactTimeAndRestitutionOfTheDampedOscillator)
{
    const InteractionProperties p = properties("e 0.9; contactTime 2e-8 [s]; noAttraction no;");
    const auto table = p.contactTable<Model>();
    for (const bool wall : {false, true})
    {
        const scalar m = wall ? sphereMass() : sphereMass() / 2;
        const auto& c = wall ? table.withWall(0).normal : table.between(0, 0).normal;
        const Oscillator o(c.kn, c.gamman, m);
        const scalar dt = o.contactTime() / 2000;
        for (const scalar v : {1e-3, 0.1, 1.0}) // speed-independent
        {
            const HeadOnResult r = collide(p, wall, v, dt);
            ASSERT_TRUE(r.separated);
            EXPECT_NEAR(r.contactTime / o.contactTime(), 1.0, 0.005) << (wall ? "wall" : "pair") << " v " << v;
            EXPECT_NEAR(r.e / o.restitution(), 1.0, 0.005) << (wall ? "wall" : "pair") << " v " << v;
            EXPECT_NEAR(r.e / modelOf(p).normal.restitution(c, R, m, v), 1.0, 0.005);
            std::cout << (wall ? "wall" : "pair") << " v " << v << ": t_c/(pi/omega_d) - 1 = "
                      << r.contactTime / o.contactTime() - 1 << ", e/exp(-beta pi/omega_d) - 1 = " << r.e / o.restitution() - 1
                      << "\n";
            if (!wall)
            {
                // On the reference pair these are the e and t_c asked for.
                EXPECT_NEAR(r.contactTime / tcTarget, 1.0, 0.005);
                EXPECT_NEAR(r.e / eTarget, 1.0, 0.005);
            }
        }
    }
}

TEST(HookeSpringDashpot, ClampedRestitutionIsTheSpeedWhereTheForceVanishes)
{
    const InteractionProperties p = properties("e 0.5; contactTime 2e-8 [s];"); // noAttraction yes (default)
    const auto table = p.contactTable<Model>();
    const auto& c = table.between(0, 0).normal;
    const scalar m = sphereMass() / 2;
    const Oscillator o(c.kn, c.gamman, m);
    // Independently: F = kn d + gamman d' = 0 first at omega_d t* = pi - atan(gamman omega_d / (kn - gamman beta)),
    // d'(t) = v exp(-beta t) (cos omega_d t - beta/omega_d sin omega_d t); the pair then leaves at -d'(t*).
    const scalar theta = pi - std::atan(c.gamman * o.omegaD / (c.kn - c.gamman * o.beta));
    const scalar eClamped = -std::exp(-o.beta * theta / o.omegaD) * (std::cos(theta) - o.beta / o.omegaD * std::sin(theta));
    EXPECT_GT(eClamped, 0.5); // the clamp loses less than the full oscillation
    EXPECT_NEAR(modelOf(p).normal.restitution(c, R, m, 0.1), eClamped, 1e-12);
    const HeadOnResult r = collide(p, false, 0.1, o.contactTime() / 2000);
    ASSERT_TRUE(r.separated);
    EXPECT_NEAR(r.e / eClamped, 1.0, 0.005);
    std::cout << "clamped, e = 0.5 unclamped: e " << r.e << ", closed form " << eClamped << ", rel " << r.e / eClamped - 1 << "\n";
}

TEST(HookeSpringDashpot, ConservesEnergyWithoutDamping)
{
    const InteractionProperties p = properties("kn 50 [N/m]; gamman 0 [kg/s];");
    const auto table = p.contactTable<Model>();
    const scalar kn = 50, m = sphereMass() / 2, v = 0.1;
    const scalar tc = pi * std::sqrt(m / kn);
    const scalar dt = tc / 100; // the advisor's resolution is 50 steps per contact
    // Through the rig: e = 1.
    const HeadOnResult r = collide(p, false, v, dt);
    ASSERT_TRUE(r.separated);
    EXPECT_NEAR(r.e, 1.0, 1e-5);
    EXPECT_NEAR(r.contactTime / tc, 1.0, 0.02); // counted in whole steps of tc/100
    // Kinetic plus spring energy step by step through the contact.
    const Box box(vector::Zero(), vector(100 * R, 100 * R, 100 * R));
    ParticleCloud cloud;
    cloud.speciesNames() = {"a"};
    const vector mid(50 * R, 50 * R, 50 * R);
    cloud.addParticle(mid - vector(R + 5 * v * dt / 2, 0, 0), R, 0, 0, vector(v / 2, 0, 0));
    cloud.addParticle(mid + vector(R + 5 * v * dt / 2, 0, 0), R, 0, 1, vector(-v / 2, 0, 0));
    cloud.setMassFromDensity({rho});
    StepperSettings st;
    st.skin = 0.1 * R;
    st.resortInterval = 0;
    Stepper<Model> stepper(modelOf(p), table, box, vector::Zero(), st, cloud);
    stepper.initialise(cloud, 0, dt, false);
    const scalar E0 = 0.5 * m * v * v;
    scalar worst = 0;
    for (int k = 0; k < 200; ++k)
    {
        stepper.step(cloud, dt);
        const scalar d = std::max(scalar(0), 2 * R - (cloud.position()[1] - cloud.position()[0]).norm());
        const scalar kinetic = 0.5 * cloud.mass()[0] * cloud.U()[0].squaredNorm() + 0.5 * cloud.mass()[1] * cloud.U()[1].squaredNorm();
        worst = std::max(worst, std::abs((kinetic + 0.5 * kn * d * d) / E0 - 1));
    }
    // Velocity Verlet conserves 1/2 m v^2 + 1/2 k d^2 (1 - (omega dt)^2 / 4) of a harmonic
    // oscillator exactly, so the energy wanders by at most (omega dt)^2 / 4 = (pi/100)^2 / 4
    // = 2.5e-4 inside the contact and does not grow; after it, e = 1.
    const scalar bound = std::pow(std::sqrt(kn / m) * dt, 2) / 4;
    EXPECT_LT(worst, 1.01 * bound);
    EXPECT_GT(worst, 0.5 * bound); // the contact was resolved and measured
    std::cout << "hooke, no damping: |e - 1| = " << std::abs(r.e - 1) << ", max |E/E0 - 1| in contact = " << worst
              << " (bound " << bound << ")\n";
}

TEST(HookeSpringDashpot, TimeStepAdvisorTakesItsContactTimeAndDampingLimit)
{
    const InteractionProperties p = properties("e 0.9; contactTime 2e-8 [s];");
    const auto table = p.contactTable<Model>();
    const auto& c = table.between(0, 0).normal;
    const auto& w = table.withWall(0).normal;
    const scalar m = sphereMass();
    TimeStepAdvisorSettings st;
    st.cRayleigh = 1e9; // Rayleigh out of the way
    const TimeStepAdvice slow = adviseTimeStep(p, true, 1e-3, st);
    const TimeStepAdvice fast = adviseTimeStep(p, true, 1.0, st);
    // Speed-independent: the smallest contact time is the sphere-sphere pair's tc (m/2 < m).
    const Oscillator pair(c.kn, c.gamman, m / 2), wall(w.kn, w.gamman, m);
    const scalar expected = std::min(pair.contactTime(), wall.contactTime()) / st.stepsPerContact;
    EXPECT_NEAR(slow.contact, expected, 1e-12 * expected);
    EXPECT_EQ(slow.contact, fast.contact);
    EXPECT_NEAR(pair.contactTime(), tcTarget, 1e-12 * tcTarget);
    // Damping: 2/omega0 (sqrt(1 + zeta^2) - zeta), zeta = beta / omega0, smallest over the pairs.
    auto dampingLimit = [](const Oscillator& o) {
        const scalar zeta = o.beta / o.omega0;
        return 2 / o.omega0 * (std::sqrt(1 + zeta * zeta) - zeta);
    };
    const scalar damping = std::min(dampingLimit(pair), dampingLimit(wall));
    EXPECT_NEAR(slow.damping, damping, 1e-9 * damping);
    EXPECT_EQ(slow.dtMax, slow.contact);
    EXPECT_NE(slow.limitedBy.find("hooke contact time"), std::string::npos) << slow.limitedBy;
    EXPECT_NE(slow.report().find("hooke contact"), std::string::npos);
}
