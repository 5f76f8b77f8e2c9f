// A hard case: a size ratio 1/4 pile (a = 8 um, b = 2 um) runs without NaN. The pile:
// a lattice of 2 um spheres nearly touching, two 4 x 4 x 4 blocks of it replaced by 8 um
// spheres (one on the floor, one resting on small spheres), 386 spheres in a walled
// 32 x 32 x 64 um box, random velocities of mm/s, under 100 g so that it compacts within
// the run: small spheres (1/64 of the large mass) carry a large one, the stiffest and most
// unequal contacts of the case. (initPack's dilute start would need milliseconds of falling
// and bouncing before a pile forms.)
#include "tutorialCase.H"

#include <gtest/gtest.h>

using namespace packFoam;
using namespace packFoam::casetest;

// Fact: the run ends at endTime with exit 0; every written time has finite positions, U and
// omega, and brute-force overlaps (from positions and d) below 5% of the smaller radius
// (walls: of R); at the end the spheres form a pile (many contacts, large-small among them)
// whose mean speed is below the initial one.
TEST(SizeRatioQuarterPile, settlesWithoutNaNAndWithSmallOverlaps)
{
    TutorialCase c("ratio4");
    PileSpec spec;
    spec.nx = spec.ny = spec.nz = 8;
    spec.largeBlock = 4;
    const vector hi = writePile(c.path(), spec);
    c.writeFile("constant/geometry", geometryText(hi));
    c.set("constant/g", "value", "(0 0 -1000)");
    const double endTime = 2e-4; // ~12500 steps
    c.set("system/controlDict", "endTime", num(endTime));
    c.set("system/controlDict", "writeInterval", "5e-5");
    c.set("system/controlDict", "reportInterval", "100000; nThreads 1");
    const RunResult r = c.run(PACKFOAM_EXE);
    ASSERT_EQ(r.status, 0) << r.output;

    const ParticleCloud start = readLagrangianCloud(c.path("0"));
    ASSERT_EQ(start.size(), 386u);
    long large = 0;
    for (double R : start.radius()) large += (R > 7.9e-6 && R < 8.1e-6);
    EXPECT_EQ(large, 2);
    double meanSpeed0 = 0;
    for (const auto& U : start.U()) meanSpeed0 += U.norm() / double(start.size());

    const auto times = c.times();
    ASSERT_EQ(times.size(), 5u) << r.output;
    EXPECT_DOUBLE_EQ(times.back().first, endTime);
    Overlaps last;
    for (const auto& [t, name] : times)
    {
        const ParticleCloud cloud = readLagrangianCloud(c.path(name));
        ASSERT_EQ(cloud.size(), start.size());
        std::string why;
        ASSERT_TRUE(allFinite(cloud, why)) << "time " << name << ": " << why;
        last = bruteForceOverlaps(cloud, vector::Zero(), hi);
        EXPECT_LT(last.maxPairRatio, 0.05) << "time " << name;
        EXPECT_LT(last.maxWallRatio, 0.05) << "time " << name;
    }
    EXPECT_GT(last.contacts, 300) << "no pile formed";
    EXPECT_GT(last.contactsLargeSmall, 10) << "the 1/4 pairs did not meet";
    EXPECT_GT(last.wallContacts, 50);

    const ParticleCloud end = readLagrangianCloud(c.path(times.back().second));
    double meanSpeed = 0;
    for (const auto& U : end.U()) meanSpeed += U.norm() / double(end.size());
    EXPECT_LT(meanSpeed, meanSpeed0);
}
