// The paper's literal parameter set (doc/physics.md, "Parameter sets and the paper's units":
// Y = 1e8 Pa, gammaN = 5e-5 s, deltaT = 1e-6 s fixed) is a hard case: packFoam must refuse
// it with the time-step advisor's diagnosis, never run into NaNs. The damping, not the
// stiffness, sets the limit.
#include "tutorialCase.H"

#include <gtest/gtest.h>

#include <regex>

using namespace packFoam;
using namespace packFoam::casetest;

// Fact: exit status non-zero; the message names 'damping' and the advisor's limit, a dt
// value of the order of the explicit limit of the damped normal spring, 2 m_eff / (gammaN k)
// (small-small pair at the free-fall speed, k = E sqrt(R deltaMax), computed here), far below
// 1e-6 s; nothing is written (the case's files are exactly those before the run).
TEST(LiteralParameters, refusedWithTheAdvisorsDampingLimit)
{
    TutorialCase c("literal");
    PileSpec spec;
    const vector hi = writePile(c.path(), spec);
    c.writeFile("constant/geometry", geometryText(hi));
    c.set("constant/particleProperties", "Y", "1e8 [Pa]");
    c.replace("constant/interactionProperties", "restitution \\{[^}]*\\}", "gammaN 5e-5 [s];");
    c.set("system/controlDict", "adjustTimeStep", "no");
    c.set("system/controlDict", "deltaT", "1e-6");
    c.set("system/controlDict", "endTime", "1e-3");
    c.set("system/controlDict", "reportInterval", "100000; nThreads 1");

    const auto before = c.tree();
    const RunResult r = c.run(PACKFOAM_EXE);
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("damping"), std::string::npos) << r.output;

    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex("limit ([0-9.]+(e[-+]?[0-9]+)?) s"))) << r.output;
    const double dtLimit = std::stod(m[1]);

    // Independent estimate, SI: two 2 um spheres of rho = 2500/pi, E = Y / (1 - nu^2).
    const double rho = 2500 / pi, Y = 1e8, nu = 0.3, gammaN = 5e-5, rs = 2e-6;
    const double E = Y / (1 - nu * nu), R = rs / 2, m1 = rho * 4.0 / 3.0 * pi * rs * rs * rs, mEff = m1 / 2;
    const double v = std::sqrt(2 * 9.81 * hi.z()); // free fall over the box height
    // Elastic peak overlap: 1/2 mEff v^2 = 4/15 E sqrt(R) deltaMax^(5/2).
    const double deltaMax = std::pow(15 * mEff * v * v / (8 * E * std::sqrt(R)), 0.4);
    const double k = E * std::sqrt(R * deltaMax);
    const double dtDamping = 2 * mEff / (gammaN * k); // overdamped explicit limit
    EXPECT_LT(dtLimit, 1e-8) << r.output;
    EXPECT_GT(dtLimit, dtDamping / 3) << "estimate " << dtDamping << " s\n" << r.output;
    EXPECT_LT(dtLimit, dtDamping * 3) << "estimate " << dtDamping << " s\n" << r.output;

    EXPECT_EQ(c.tree(), before) << r.output;
    ASSERT_EQ(c.times().size(), 1u);
    EXPECT_EQ(c.times()[0].second, "0");
}
