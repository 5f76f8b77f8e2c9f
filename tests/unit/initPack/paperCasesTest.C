// The paper's initial states: N = 5000 spheres in the walled
// 160 x 160 x 200 um box, larger first. For p = 0.2, 0.5, 0.7, 0.8, 0.9, 1.0 with a = 4,
// b = 2 um, and p = 0.7 with a = 6 um: every sphere inserted, the counts exact (N p small),
// no overlap (the certificate, and an independent all-pairs check here), and the global
// solid fraction = sum of sphere volumes / box volume recomputed from the radii; for
// p = 0.2, 0.5, 0.7 it is the paper's initial 0.22, 0.15, 0.10 to the paper's two decimals.
// p = 0.7 with a = 8 um asks for 0.65 of the box as solid, beyond what random sequential
// addition reaches: refused, with how many were placed and what to change, nothing written.
#include "dictionary.H"
#include "error.H"
#include "fileOps.H"
#include "initPackCase.H"
#include "testCase.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

using namespace packFoam;
namespace fs = std::filesystem;

namespace
{

const vector boxMax(160e-6, 160e-6, 200e-6);

std::string paperDict(double p, double aMicron)
{
    std::ostringstream os;
    os << "nParticles 5000;\nseed 2026;\norder largestFirst;\nmaxAttempts 100000;\n"
       << "distribution\n{\n    type binary;\n    binaryCoeffs\n    {\n        a " << aMicron << " [um];\n"
       << "        b 2 [um];\n        p " << p << ";\n        fractions number;\n        sampling exact;\n"
       << "    }\n}\n";
    return os.str();
}

struct PaperCase
{
    double p;
    double a; // um
    double paperPhi; // the paper's initial phi (two decimals); < 0: not reported
};

void PrintTo(const PaperCase& c, std::ostream* os) { *os << "p = " << c.p << ", a = " << c.a << " um, b = 2 um"; }

class PaperInitialState : public ::testing::TestWithParam<PaperCase>
{
};

} // namespace

// Fact (per case): 5000 spheres, round(5000 p) of radius b and the rest of radius a; no
// sphere overlaps another or a wall (certificate and brute force); the reported global
// fraction equals sum(4/3 pi R^3) / V_box computed here; the paper's two decimals.
TEST_P(PaperInitialState, insertedWithoutOverlapAtThePapersFraction)
{
    const PaperCase pc = GetParam();
    const Box box(vector::Zero(), boxMax);
    const Dictionary d = Dictionary::parse(paperDict(pc.p, pc.a), "system/initPackDict");
    const InitPackSettings s = readInitPackDict(d, box);
    InitPackReport report;
    const ParticleCloud cloud = makePacking(s, box, report);

    ASSERT_EQ(cloud.size(), 5000u);
    const double a = pc.a * 1e-6, b = 2e-6;
    long nSmall = 0, nLarge = 0;
    double volume = 0;
    for (const double R : cloud.radius())
    {
        if (std::abs(R - b) < 1e-12 * b) ++nSmall;
        else if (std::abs(R - a) < 1e-12 * a) ++nLarge;
        volume += 4.0 / 3.0 * pi * R * R * R;
    }
    EXPECT_EQ(nSmall, std::lround(5000 * pc.p));
    EXPECT_EQ(nSmall + nLarge, 5000);

    // No overlap: the certificate, and every pair and wall here.
    EXPECT_TRUE(report.certificate.ok()) << "min pair gap " << report.certificate.minPairGap << ", min wall gap "
                                         << report.certificate.minWallGap;
    const auto& x = cloud.position();
    const auto& r = cloud.radius();
    long overlaps = 0, outside = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        for (int k = 0; k < 3; ++k)
            outside += (x[i][k] - r[i] < 0) + (x[i][k] + r[i] > boxMax[k]);
        for (std::size_t j = i + 1; j < x.size(); ++j)
        {
            const double s2 = (r[i] + r[j]) * (r[i] + r[j]);
            overlaps += (x[i] - x[j]).squaredNorm() < s2;
        }
    }
    EXPECT_EQ(overlaps, 0);
    EXPECT_EQ(outside, 0);

    const double phi = volume / (boxMax.x() * boxMax.y() * boxMax.z());
    EXPECT_NEAR(report.boxSolidFraction, phi, 1e-12 * phi);
    if (pc.paperPhi >= 0)
    {
        EXPECT_EQ(std::lround(100 * phi), std::lround(100 * pc.paperPhi)) << "phi = " << phi;
    }
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperInitialState,
                         ::testing::Values(PaperCase{0.2, 4, 0.22}, PaperCase{0.5, 4, 0.15}, PaperCase{0.7, 4, 0.10},
                                           PaperCase{0.8, 4, -1}, PaperCase{0.9, 4, -1}, PaperCase{1.0, 4, -1},
                                           PaperCase{0.7, 6, -1}),
                         [](const ::testing::TestParamInfo<PaperCase>& i) {
                             std::ostringstream os;
                             os << "p" << std::lround(10 * i.param.p) << "_a" << i.param.a;
                             return os.str();
                         });

// Fact: p = 0.7 with a = 8 um (0.65 of the box as solid volume) is refused by the recipe
// (FatalError) and by initPack: exit status 1, the message says how many spheres were placed
// and what to change, and nothing is written (no time 0, no VTK, no mesh).
TEST(PaperInitialState, lambdaQuarterAtSevenTenthsIsRefused)
{
    const Box box(vector::Zero(), boxMax);
    const Dictionary d = Dictionary::parse(paperDict(0.7, 8), "system/initPackDict");
    const InitPackSettings s = readInitPackDict(d, box);
    InitPackReport report;
    EXPECT_THROW(makePacking(s, box, report), FatalError);

    const test::TemporaryCase c("paperCases");
    const fs::path dir = c.path();
    c.writeFile("system/initPackDict", paperDict(0.7, 8));
    c.writeFile("constant/geometry", "min (0 0 0) [um];\nmax (160 160 200) [um];\n");
    const test::RunResult r = c.run(INITPACK_EXE);
    const std::string& out = r.output;
    EXPECT_EQ(r.status, 1) << out;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(out, m, std::regex("Placed ([0-9]+) of 5000"))) << out;
    EXPECT_GT(std::stol(m[1]), 0);
    EXPECT_LT(std::stol(m[1]), 5000);
    EXPECT_NE(out.find("0.65"), std::string::npos) << "the target fraction\n" << out;
    EXPECT_TRUE(out.find("reduce nParticles") != std::string::npos || out.find("enlarge the region") != std::string::npos)
        << out;
    EXPECT_FALSE(fs::exists(dir / "0"));
    EXPECT_FALSE(fs::exists(dir / "VTK"));
    EXPECT_FALSE(fs::exists(dir / "constant" / "polyMesh"));
}
