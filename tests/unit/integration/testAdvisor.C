// The time-step advisor against hand-computed limits (doc/physics.md, "The time-step
// advisor" and "Parameter sets and the paper's units"): the Rayleigh time of a 2 um
// sphere of the paper's material is ~3.1e-8 s; the paper's literal set (gammaN = 5e-5 s)
// is limited by damping far below its dt = 1e-6 s.
#include "scene.H"

using namespace packFoam;
using namespace packFoam::test;

namespace
{
// The advisor's limits here are the normal model's (and the Rayleigh time): no friction or
// rolling model is needed.
using Model = ContactModel<HertzViscoelastic, NoTangential, NoRolling>;
} // namespace

TEST(Advisor, RayleighTimeOfPaperSphere)
{
    const Material m = paperMaterial();
    const scalar G = m.Y / (2 * (1 + m.xi));
    const scalar tR = pi * 2e-6 * std::sqrt(m.rho / G) / (0.1631 * 0.3 + 0.8766);
    EXPECT_NEAR(tR, 3.09e-8, 0.02e-8);
    const auto a = adviseTimeStep({{"small", 2e-6, m}}, Model(), table<Model>({hertz(0), {}, {}}), true, 0.06);
    EXPECT_NEAR(a.rayleigh, 0.2 * tR, 1e-15);
    EXPECT_LE(a.dtMax, a.rayleigh);
}

TEST(Advisor, LiteralParameterSetIsFarBelowPaperDt)
{
    // gammaN = 5e-5 s: the damping limit is ~1e-9 s or less; dt = 1e-6 s is refused.
    const Material m = paperMaterial();
    const auto a = adviseTimeStep({{"large", 4e-6, m}, {"small", 2e-6, m}}, Model(),
                                  table<Model>({hertz(5e-5), {}, {}}, 2), true,
                                  std::sqrt(2 * 9.81 * 200e-6));
    EXPECT_LT(a.dtMax, 1e-8);
    EXPECT_LT(a.damping, 2e-9);
    EXPECT_NE(a.limitedBy.find("damping"), std::string::npos) << a.report();
}

TEST(Advisor, HertzLimitMatchesContactTime)
{
    const Material m = paperMaterial();
    const HertzViscoelastic::Coeffs c = hertz(0);
    const scalar v = 0.06;
    const auto a = adviseTimeStep({{"s", 2e-6, m}}, Model(), table<Model>({c, {}, {}}), false, v);
    const scalar mass = sphereMass(2e-6);
    EXPECT_NEAR(a.contact, HertzViscoelastic::contactTime(c.E, 1e-6, mass / 2, v) / 50, 1e-18);
}
