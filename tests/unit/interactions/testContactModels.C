// Single-contact facts of the force models, each derived by hand from the paper's
// equations: Eq 3 values; the clamp; Eq 5 at the sliding limit; history turned into the
// tangent plane keeps its length; the surface velocity of a rigidly rotating pair is zero
// (no spurious tangential force); torques of Ft about each centre; rolling torque magnitude.
#include "contactModel.H"
#include "pairMaterial.H"

#include <gtest/gtest.h>
#include <cmath>

using namespace packFoam;

namespace
{
// Each sub-model's own parameters (subModel.H).
struct Params
{
    HertzViscoelastic::Coeffs hertz;
    MindlinDeresiewicz::Coeffs mindlin;
    ConstantTorqueRolling::Coeffs rolling;
};
Params coefficients()
{
    Params c;
    c.hertz.E = 1e8 / (1 - 0.09);
    c.hertz.gammaN = 5e-9;
    c.mindlin.mu = 0.3;
    c.mindlin.deltaMaxFactor = deltaMaxFactor(0.3, 0.3);
    c.rolling.muR = 0.002;
    return c;
}
ContactGeometry headOn(double deltaN, double vn)
{
    ContactGeometry g;
    g.n = vector(0, 0, 1);
    g.deltaN = deltaN;
    g.Ri = g.Rj = 4e-6;
    g.leverI = g.leverJ = 4e-6 - deltaN / 2;
    g.effectiveRadius = 2e-6;
    g.vij = vector(0, 0, vn);
    g.inertiaI = g.inertiaJ = 1e-22;
    return g;
}
} // namespace

TEST(ContactModels, PairModulusReducesToEq7)
{
    const Material m{795.77, 1e8, 0.3};
    EXPECT_NEAR(pairModulus(m, m), 1e8 / (1 - 0.09), 1e-3);
    EXPECT_NEAR(deltaMaxFactor(0.3, 0.3), 0.3 * 1.7 / 1.4, 1e-15);
}

TEST(ContactModels, HertzEq3)
{
    const Params c = coefficients();
    const HertzViscoelastic h;
    const double d = 1e-9, R = 2e-6, vn = -0.01;
    const double expected = 2.0 / 3.0 * c.hertz.E * std::sqrt(R) * std::pow(d, 1.5)
                          - c.hertz.gammaN * c.hertz.E * std::sqrt(R) * std::sqrt(d) * vn;
    EXPECT_NEAR(h.force(c.hertz, R, d, vn), expected, 1e-12 * std::abs(expected));
}

TEST(ContactModels, NoAttractionClamp)
{
    const Params c = coefficients();
    HertzViscoelastic h;
    // Separating fast at small overlap: the damping term exceeds the elastic one.
    EXPECT_EQ(h.force(c.hertz, 2e-6, 1e-12, 10.0), 0.0);
    h.noAttraction = false;
    EXPECT_LT(h.force(c.hertz, 2e-6, 1e-12, 10.0), 0.0);
}

TEST(ContactModels, MindlinSlidingLimitAndStickRegime)
{
    const Params c = coefficients();
    const MindlinDeresiewicz m;
    ContactGeometry g = headOn(1e-9, 0);
    g.vij = vector(1.0, 0, 0); // tangential slip along x
    const double Fn = 1e-6;
    vector deltaT = vector::Zero();
    bool sliding = false;
    // A tiny step: |deltaT| = 1e-12 << deltaMax = 1.214e-10 * ... stick regime.
    const vector F1 = m.force(c.mindlin, g, Fn, 1e-12, deltaT, sliding);
    EXPECT_FALSE(sliding);
    const double deltaMax = c.mindlin.deltaMaxFactor * g.deltaN;
    const double s = 1 - 1e-12 / deltaMax;
    EXPECT_NEAR(F1.x(), -c.mindlin.mu * Fn * (1 - std::pow(s, 1.5)), 1e-18);
    EXPECT_NEAR(F1.y(), 0, 1e-30);
    // A long step: sliding at mu Fn, history capped at deltaMax.
    const vector F2 = m.force(c.mindlin, g, Fn, 1e-6, deltaT, sliding);
    EXPECT_TRUE(sliding);
    EXPECT_NEAR(F2.norm(), c.mindlin.mu * Fn, 1e-18);
    EXPECT_NEAR(deltaT.norm(), deltaMax, 1e-20);
}

TEST(ContactModels, HistoryTurnedIntoTangentPlaneKeepsLength)
{
    const Params c = coefficients();
    const MindlinDeresiewicz m;
    ContactGeometry g = headOn(1e-9, 0);
    g.n = vector(0, std::sin(0.1), std::cos(0.1)); // the pair has turned by 0.1 rad
    vector deltaT(5e-11, 0, 0);
    deltaT = vector(0, 5e-11, 0); // lies in the old plane z = 0; not in the new one
    bool sliding;
    m.force(c.mindlin, g, 1e-6, 0.0, deltaT, sliding); // dt = 0: rotation only
    EXPECT_NEAR(deltaT.norm(), 5e-11, 1e-24);
    EXPECT_NEAR(deltaT.dot(g.n), 0, 1e-24);
}

TEST(ContactModels, RigidRotationHasNoSurfaceSlip)
{
    // Two touching spheres rotating together as a rigid body about z with rate W:
    // vi = W x ri, vj = W x rj, omega_i = omega_j = W. The surfaces do not slide.
    const vector W(0, 0, 3.0);
    const double Ri = 4e-6, Rj = 2e-6;
    const vector ri(Ri, 0, 0), rj(-Rj, 0, 0);
    ContactGeometry g;
    g.n = (ri - rj).normalized();
    g.Ri = g.leverI = Ri;
    g.Rj = g.leverJ = Rj;
    g.vij = W.cross(ri) - W.cross(rj);
    g.omegaI = g.omegaJ = W;
    EXPECT_NEAR(g.tangentialVelocity().norm(), 0, 1e-18);
    // Spinning alike in place, the two surfaces move oppositely at the contact: 2 R W
    // (meshing gears, spinning oppositely, do not slip).
    g.omegaJ = W;
    g.vij = vector::Zero();
    g.Ri = g.Rj = g.leverI = g.leverJ = 4e-6;
    EXPECT_NEAR(g.tangentialVelocity().norm(), 2 * 4e-6 * 3.0, 1e-15);
    g.omegaJ = -W;
    EXPECT_NEAR(g.tangentialVelocity().norm(), 0, 1e-18);
}

TEST(ContactModels, TorquesOfTangentialForce)
{
    // Contact force Ft on i at i's contact point (-Ri n) gives torque (-Ri n) x Ft;
    // -Ft on j at (+Rj n) gives (Rj n) x (-Ft): both equal -R n x Ft.
    ContactModel<HertzViscoelastic, MindlinDeresiewicz, NoRolling> model;
    const Params c = coefficients();
    ContactGeometry g = headOn(1e-9, 0);
    g.Rj = 2e-6;
    g.leverJ = 2e-6;
    g.vij = vector(0.01, 0, 0);
    vector deltaT = vector::Zero();
    const ContactResult r = model.compute({c.hertz, c.mindlin, {}}, g, 1e-9, deltaT);
    const vector Ft = r.forceOnI - r.normalForce * g.n;
    EXPECT_GT(Ft.norm(), 0);
    EXPECT_TRUE(r.torqueOnI.isApprox((-g.leverI * g.n).cross(Ft)));
    EXPECT_TRUE(r.torqueOnJ.isApprox((g.leverJ * g.n).cross(-Ft)));
}

TEST(ContactModels, RollingTorqueMagnitudes)
{
    const Params c = coefficients();
    ContactGeometry g = headOn(1e-9, 0);
    g.omegaI = vector(100, 0, 0);
    g.inertiaI = 1e-22;
    const double Fn = 1e-6, dt = 1e-9;
    ContactResult r;
    ConstantTorqueRolling().torque(c.rolling, g, Fn, dt, r);
    EXPECT_NEAR(r.torqueOnI.x(), -c.rolling.muR * g.Ri * Fn, 1e-24);
    ContactResult v;
    ViscousRolling::Coeffs cv;
    cv.gammaR = 1e-3; // [s]
    ViscousRolling().torque(cv, g, Fn, dt, v);
    EXPECT_NEAR(v.torqueOnI.x(), -1e-3 * g.Ri * Fn * 100, 1e-22);
    // Below omegaC the constant torque turns viscous and cannot reverse the spin in a step.
    ContactResult slow;
    g.omegaI = vector(1e-6, 0, 0);
    ConstantTorqueRolling().torque(c.rolling, g, Fn, dt, slow);
    EXPECT_LT(std::abs(slow.torqueOnI.x()) * dt / g.inertiaI, g.omegaI.x());
}
