// An unstable run (the stability guards): a given deltaT 20x above the advisor's limit,
// let through by `timeStepCheck warn;`, must stop with a diagnosis (the particle, the
// quantity, a safe deltaT) and leave on disk only good time directories, the last good one
// kept.
#include <fstream>
#include "tutorialCase.H"

#include <gtest/gtest.h>

#include <regex>

using namespace packFoam;
using namespace packFoam::casetest;

// Fact: the run exits non-zero with 'unstable', a particle origId that exists, and a safe
// deltaT no larger than the advisor's limit; at least one time directory after 0 was
// written before the stop, the run stopped before endTime, and every time directory on
// disk holds finite positions, U and omega (read back with the lagrangian readers) whose
// brute-force overlaps are within the guard's limit (0.05 of the smaller radius).
TEST(UnstableRun, stopsWithDiagnosisAndKeepsOnlyGoodTimes)
{
    // The pile under 100 g, its spheres at up to 0.24 m/s, below the free-fall speed over the
    // box (0.25 m/s) the advisor assumes: the advisor's dt is right for it, 20 x is not.
    TutorialCase c("unstable");
    PileSpec spec;
    spec.speed = 0.14;
    const vector hi = writePile(c.path(), spec);
    c.writeFile("constant/geometry", geometryText(hi));
    c.set("constant/g", "value", "(0 0 -1000)");
    c.set("system/controlDict", "reportInterval", "100000; nThreads 1");

    // The advisor's limit for this case, from a dry run.
    const RunResult dry = c.run(PACKFOAM_EXE, "-dry-run");
    ASSERT_EQ(dry.status, 0) << dry.output;
    const double dtAdvisor = numberAfter(dry.output, "deltaT auto:");
    ASSERT_TRUE(dtAdvisor > 0) << dry.output;

    const double dt = 20 * dtAdvisor;
    const int maxSteps = 4000;
    c.set("system/controlDict", "adjustTimeStep", "no");
    c.set("system/controlDict", "deltaT", num(dt));
    c.set("system/controlDict", "timeStepCheck", "warn");
    c.set("system/controlDict", "writeControl", "timeStep");
    c.set("system/controlDict", "writeInterval", "4");
    c.set("system/controlDict", "endTime", num(maxSteps * dt));
    const RunResult r = c.run(PACKFOAM_EXE);

    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("unstable"), std::string::npos) << r.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex("origId ([0-9]+)"))) << r.output;
    const long id = std::stol(m[1]);
    const ParticleCloud start = readLagrangianCloud(c.path("0"));
    EXPECT_GE(id, 0);
    EXPECT_LT(id, long(start.size()));
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex("safe deltaT[^0-9]*([0-9.]+(e[-+]?[0-9]+)?) s"))) << r.output;
    const double safe = std::stod(m[1]);
    EXPECT_GT(safe, 0);
    EXPECT_LE(safe, dtAdvisor * (1 + 1e-6)) << r.output;

    const auto times = c.times();
    ASSERT_GE(times.size(), 2u) << "no time written before the stop\n" << r.output;
    EXPECT_LT(times.back().first, maxSteps * dt * (1 - 1e-9)) << "the run reached endTime\n" << r.output;
    for (const auto& [t, name] : times)
    {
        const ParticleCloud cloud = readLagrangianCloud(c.path(name));
        ASSERT_EQ(cloud.size(), start.size()) << name;
        std::string why;
        EXPECT_TRUE(allFinite(cloud, why)) << "time " << name << ": " << why;
        const Overlaps o = bruteForceOverlaps(cloud, vector::Zero(), hi);
        EXPECT_LE(o.maxPairRatio, 0.05) << "time " << name;
        EXPECT_LE(o.maxWallRatio, 0.05) << "time " << name;
    }
    // Nothing half-written left next to the time directories.
    for (const auto& e : fs::directory_iterator(c.path()))
    {
        const std::string n = e.path().filename().string();
        EXPECT_TRUE(n == "constant" || n == "system" || n == "VTK" || n == "case.foam" || n == "postProcessing"
                    || std::any_of(times.begin(), times.end(), [&](const auto& t) { return t.second == n; }))
            << "unexpected entry " << n;
    }
    // The function objects sampled only states that passed the stability check.
    if (fs::exists(c.path() / "postProcessing"))
        for (const auto& f : fs::recursive_directory_iterator(c.path() / "postProcessing"))
        {
            if (!f.is_regular_file()) continue;
            std::ifstream is(f.path());
            std::string line;
            while (std::getline(is, line))
                if (line.empty() || line[0] != '#')
                {
                    EXPECT_EQ(line.find("nan"), std::string::npos) << f.path() << ": " << line;
                    EXPECT_EQ(line.find("inf"), std::string::npos) << f.path() << ": " << line;
                }
        }
}

// After a blow-up the largest finite speed is astronomically large; the diagnosis must
// still give a positive safe deltaT (runDem.H's safeDt falls back to the case's impact
// speed, and the advisor's damping limit is written as 2/omega / (sqrt(1 + zeta^2) + zeta)
// so it cannot cancel to 0).
TEST(UnstableRun, SafeDeltaTIsPositiveAfterABlowUp)
{
    TutorialCase c("unstableZero");
    PileSpec spec;
    spec.speed = 0.14;
    const vector hi = writePile(c.path(), spec);
    c.writeFile("constant/geometry", geometryText(hi));
    c.set("system/controlDict", "reportInterval", "100000; nThreads 1");
    c.set("system/controlDict", "adjustTimeStep", "no");
    c.set("system/controlDict", "deltaT", "5.41814e-07");
    c.set("system/controlDict", "timeStepCheck", "warn");
    c.set("system/controlDict", "writeControl", "timeStep");
    c.set("system/controlDict", "writeInterval", "20");
    c.set("system/controlDict", "endTime", "2.167256e-3");
    const RunResult r = c.run(PACKFOAM_EXE);
    EXPECT_NE(r.status, 0) << r.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex("safe deltaT[^0-9]*([0-9.]+(e[-+]?[0-9]+)?) s"))) << r.output;
    EXPECT_GT(std::stod(m[1]), 0) << r.output;
}
