// restitutionCurve's collision rig (headOnCollision.H: the case's contact models through the
// solver's Stepper, dt from the advisor at the impact speed) against independent values:
// the GSL integration of the collision ODE (restitution.H) within 0.5% from 1e-3 to 1 m/s
// for sphere-sphere (like and unlike species) and sphere-wall, and the series (h1..h8)
// where it converges (b < 0.05, v <= 1e-2 m/s here).
#include "headOnCollision.H"
#include "interactionProperties.H"
#include "restitution.H"
#include "restitutionSeries.H"
#include "timeStepAdvisor.H"

#include <gtest/gtest.h>
#include <cmath>

using namespace packFoam;

TEST(HeadOnCollision, RestitutionMatchesOdeAndSeries)
{
    // The physical set (doc/physics.md, parameter sets): Table 1 material, beta = 0.12 for
    // the 4 um pair, the solver's full model (Mindlin friction, constant-torque rolling:
    // inert head-on).
    const Dictionary pp =
        Dictionary::parse("species { large { rho 795.774715 [kg/m^3]; Y 1e8 [Pa]; nu 0.3; } small { $large; } }");
    const Dictionary ip = Dictionary::parse(
        "normal { type hertzViscoelastic; hertzViscoelasticCoeffs { restitution { beta 0.12; pair (large large); } } }\n"
        "tangential { type mindlinDeresiewicz; mindlinDeresiewiczCoeffs { mu 0.3; } }\n"
        "rolling { type constantTorque; constantTorqueCoeffs { muR 0.002; } }\n");
    const std::vector<scalar> R{4e-6, 2e-6};
    const InteractionProperties props(pp, ip, {"large", "small"}, R, R);
    HeadOnSpecies species{{"large", "small"}, {795.774715, 795.774715}};
    using Model = ContactModel<HertzViscoelastic, MindlinDeresiewicz, ConstantTorqueRolling>;
    const Model model{std::get<HertzViscoelastic>(props.normal()), std::get<MindlinDeresiewicz>(props.tangential()),
                      std::get<ConstantTorqueRolling>(props.rolling())};
    const Model::Table table = props.contactTable<Model>();

    struct Case { int i, j; };
    for (const Case pc : {Case{0, 0}, Case{0, 1}, Case{1, -1}})
    {
        const bool wall = pc.j < 0;
        const scalar Ri = R[std::size_t(pc.i)], Rj = wall ? 0 : R[std::size_t(pc.j)];
        const scalar mi = species.rho[0] * 4.0 / 3.0 * pi * Ri * Ri * Ri;
        const scalar mj = wall ? 0 : species.rho[0] * 4.0 / 3.0 * pi * Rj * Rj * Rj;
        const scalar Reff = wall ? Ri : Ri * Rj / (Ri + Rj), meff = wall ? mi : mi * mj / (mi + mj);
        const Model::Coefficients& c = wall ? table.withWall(pc.i) : table.between(pc.i, pc.j);
        const scalar beta = restitutionBeta(c.normal.gammaN, c.normal.E, Reff, meff);
        if (pc.i == 0 && pc.j == 0)
        {
            EXPECT_NEAR(beta, 0.12, 1e-9); // the calibration asked for
        }
        for (const scalar v : {1e-3, 1e-2, 0.1, 1.0})
        {
            const scalar dt = adviseTimeStep(props.species(), model, table, true, v).dtMax;
            const HeadOnResult r = headOnCollision(model, table, species, pc.i, Ri, pc.j, Rj, v, dt);
            ASSERT_TRUE(r.separated);
            const scalar b = beta * std::pow(v, 0.2);
            const scalar ode = restitution(b);
            EXPECT_NEAR(r.e / ode, 1.0, 0.005) << "pair " << pc.i << "-" << pc.j << " v " << v;
            EXPECT_GT(r.contactSteps, 20); // the advisor resolves the contact
            if (b < 0.05)
            {
                EXPECT_NEAR(r.e, restitutionSeries(b), 1e-3) << "b " << b;
            }
        }
    }
}
