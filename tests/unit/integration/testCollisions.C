// Binary collisions (the library's rig, headOnCollision.H, as restitutionCurve runs them)
// against independent facts: the analytic elastic Hertz contact time and peak overlap; e(v)
// against the GSL integration of the collision ODE (restitution.H) for sphere-sphere and
// sphere-wall from 1e-3 to 1 m/s; a 1 m/s head-on impact stays finite (a hard case); and
// second-order convergence in dt (its own energy trace of one elastic collision).
#include "headOnCollision.H"
#include "scene.H"

using namespace packFoam;
using namespace packFoam::test;

namespace
{

using Frictionless = ContactModel<HertzViscoelastic, NoTangential, NoRolling>;

// Two spheres of radius R meet head-on at relative speed v, or (wall = true) one sphere meets
// the xMin wall at v, in the library's collision rig (headOnCollision.H: the solver's
// Stepper, no gravity), at stepsPerContact steps per elastic Hertz contact time.
HeadOnResult collide(scalar R, scalar v, scalar gammaN, bool wall, scalar stepsPerContact)
{
    const HertzViscoelastic::Coeffs c = hertz(gammaN);
    const scalar m = sphereMass(R);
    const scalar meff = wall ? m : m / 2, Reff = wall ? R : R / 2;
    const scalar dt = HertzViscoelastic::contactTime(c.E, Reff, meff, v) / stepsPerContact;
    const HeadOnSpecies species{{"s"}, {paperMaterial().rho}};
    return headOnCollision(Frictionless(), table<Frictionless>({c, {}, {}}), species, 0, R, wall ? -1 : 0,
                           wall ? 0 : R, v, dt);
}

} // namespace

TEST(Collisions, ElasticHertzContactTimeAndPeakOverlap)
{
    const scalar R = 4e-6, v = 0.06;
    const HeadOnResult c = collide(R, v, 0.0, false, 2000);
    const HertzViscoelastic::Coeffs k = hertz(0);
    const scalar m = sphereMass(R);
    const scalar tcAnalytic = HertzViscoelastic::contactTime(k.E, R / 2, m / 2, v);
    const scalar dAnalytic = HertzViscoelastic::peakOverlap(k.E, R / 2, m / 2, v);
    // Independent check of the formula itself: 15/16 m v^2 / (E* sqrt(R)) with E* = E/2.
    EXPECT_NEAR(dAnalytic, std::pow(15.0 * (m / 2) * v * v / (16 * (k.E / 2) * std::sqrt(R / 2)), 0.4), 1e-20);
    // The rig counts the step that parts too: 1/2000 above the time in overlap.
    EXPECT_NEAR(c.contactTime / tcAnalytic, 1.0, 2e-3);
    EXPECT_NEAR(c.peakOverlap / dAnalytic, 1.0, 1e-4);
    EXPECT_TRUE(c.separated);
    EXPECT_NEAR(c.e, 1.0, 1e-6); // energy conserved
}

TEST(Collisions, RestitutionMatchesIndependentIntegration)
{
    // The physical parameter set: gammaN such that e = 0.9 at 0.06 m/s for two 4 um spheres.
    const scalar R = 4e-6;
    const HertzViscoelastic::Coeffs k = hertz(0);
    const scalar m = sphereMass(R);
    const scalar gammaN = gammaNForRestitution(0.9, 0.06, k.E, R / 2, m / 2);
    for (const bool wall : {false, true})
    {
        const scalar meff = wall ? m : m / 2, Reff = wall ? R : R / 2;
        for (const scalar v : {1e-3, 1e-2, 0.1, 1.0})
        {
            const scalar expected = restitutionAtSpeed(gammaN, k.E, Reff, meff, v);
            const HeadOnResult c = collide(R, v, gammaN, wall, 200);
            EXPECT_NEAR(c.e, expected, 0.005 * expected)
                << (wall ? "wall" : "pair") << " v = " << v;
        }
    }
}

TEST(Collisions, SecondOrderConvergenceInDt)
{
    // Velocity Verlet is second order: the largest energy error (kinetic + Hertz elastic
    // 4/15 E sqrt(R) deltaN^(5/2)) during an elastic collision falls 4x per halving of dt.
    const scalar R = 4e-6, v = 0.06;
    const HertzViscoelastic::Coeffs k = hertz(0);
    const scalar m = sphereMass(R);
    const scalar tc = HertzViscoelastic::contactTime(k.E, R / 2, m / 2, v);
    std::vector<scalar> errors;
    for (const scalar steps : {20.0, 40.0, 80.0, 160.0})
    {
        ParticleCloud cloud;
        addSphere(cloud, vector(5e-4 - R, 5e-4, 5e-4), R, vector(v / 2, 0, 0));
        addSphere(cloud, vector(5e-4 + R, 5e-4, 5e-4), R, vector(-v / 2, 0, 0));
        setMass(cloud);
        Frictionless model;
        StepperSettings st;
        st.skin = 0.1 * R;
        Stepper<Frictionless> s(model, table<Frictionless>({k, {}, {}}), box(1e-3), vector::Zero(), st, cloud);
        const scalar dt = tc / steps;
        s.initialise(cloud, 0, dt, false);
        const scalar E0 = 0.5 * m * v * v / 2;
        scalar worst = 0;
        for (int n = 0; n < int(1.2 * steps); ++n)
        {
            s.step(cloud, dt);
            const scalar d = 2 * R - (cloud.position()[1] - cloud.position()[0]).norm();
            const scalar U = d > 0 ? 4.0 / 15.0 * k.E * std::sqrt(R / 2) * std::pow(d, 2.5) : 0;
            const scalar K = 0.5 * m * (cloud.U()[0].squaredNorm() + cloud.U()[1].squaredNorm());
            worst = std::max(worst, std::abs(K + U - E0) / E0);
        }
        errors.push_back(worst);
    }
    for (std::size_t i = 1; i < errors.size(); ++i)
    {
        const scalar order = std::log2(errors[i - 1] / errors[i]);
        EXPECT_GT(order, 1.8) << "halving dt, step " << i << ": errors " << errors[i - 1] << " -> " << errors[i];
        EXPECT_LT(order, 2.3);
    }
}

TEST(Collisions, HardCaseHeadOnAtOneMetrePerSecondStaysFinite)
{
    const scalar R = 2e-6;
    const HeadOnResult c = collide(R, 1.0, 5e-9, false, 50);
    EXPECT_TRUE(c.separated);
    EXPECT_TRUE(std::isfinite(c.e));
    EXPECT_GT(c.e, 0);
    EXPECT_LT(c.e, 1.0);
    EXPECT_LT(c.peakOverlap / R, 0.1);
}
