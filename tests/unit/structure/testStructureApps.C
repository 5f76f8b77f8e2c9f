// postRDF and postG6 run on a tiny case: an FCC lattice (a = 4.05 um, 8^3 cells) filling a
// walled box under gravity, written as time 0. Facts checked in what the executables write:
// the first g(r) peaks at a/sqrt2 and a (lattice geometry); q6 = 0.57452 for the region's
// particles, every bond crystal-like and G6 = 1 over the first shells (perfect FCC); the
// per-particle field q6 in the time directory; -help prints the usage table; a bad entry of
// system/postRDFDict is refused with its file, line and keyword; shells longer than the wall
// offset are refused; nothing written under -dry-run.
#include "lagrangianIO.H"
#include "structureTestHelpers.H"
#include "testCase.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

using namespace packFoam;
using namespace packFoam::structuretest;
namespace fs = std::filesystem;

namespace
{

const double um = 1e-6;
const double a = 4.05 * um;

class LatticeCase : public test::TemporaryCase
{
public:
    // The FCC lattice at time 0, or `cloud` in a walled box of side `side` at each of `times`.
    explicit LatticeCase(const std::string& tag, const ParticleCloud* cloud = nullptr, double side = 8 * a,
                         const std::vector<std::string>& times = {"0"})
        : TemporaryCase("structure-" + tag)
    {
        mkdir("constant");
        mkdir("system");
        const ParticleCloud c = cloud ? *cloud : lattice(Lattice::fcc, 8, a);
        LagrangianWriteOptions o;
        o.precision = 17;
        for (const auto& t : times)
        {
            o.timeName = t;
            writeLagrangianCloud(path() / t, c, o);
        }
        std::ostringstream g;
        g.precision(17);
        g << "FoamFile { version 2.0; format ascii; class dictionary; object geometry; }\n"
          << "type box;\nmin (0 0 0);\nmax (" << side << ' ' << side << ' ' << side << ");\n";
        writeFile("constant/geometry", g.str());
        writeFile("constant/g", "FoamFile { version 2.0; format ascii; class uniformDimensionedVectorField; object g; }\n"
                                "dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 -9.81);\n");
    }
    int run(const std::string& exe, const std::string& args, std::string& output) const
    {
        const test::RunResult r = TemporaryCase::run(exe, args);
        output = r.output;
        return r.status;
    }
};

// Rows of a table (lines not starting with '#').
std::vector<std::vector<double>> rows(const std::string& text)
{
    std::vector<std::vector<double>> out;
    std::istringstream is(text);
    for (std::string line; std::getline(is, line);)
    {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ls(line);
        std::vector<double> row;
        for (std::string w; ls >> w;) row.push_back(w == "nan" ? std::nan("") : std::stod(w));
        out.push_back(row);
    }
    return out;
}

} // namespace

// Fact: FCC neighbour shells at a/sqrt2 and a; the app's g peaks there (within half a shell).
TEST(PostRDF, fccCasePeaksAtLatticeDistances)
{
    LatticeCase c("rdf");
    c.writeFile("system/postRDFDict", "wallOffset 8 [um];\nnShells 70;\n");
    std::string out;
    ASSERT_EQ(c.run(POSTRDF_EXE, "", out), 0) << out;
    const std::string rdf = c.read("postProcessing/postRDF/0/rdf.dat");
    EXPECT_NE(rdf.find("r [m]"), std::string::npos) << rdf.substr(0, 2000);
    EXPECT_NE(rdf.find("g_large-large [-]"), std::string::npos) << rdf.substr(0, 2000);
    EXPECT_EQ(rows(rdf).size(), 70u);
    const auto peaks = rows(c.read("postProcessing/postRDF/0/peaks.dat"));
    ASSERT_GE(peaks.size(), 2u);
    EXPECT_NEAR(peaks[0][1], a / std::sqrt(2.0), 0.05 * um + 1e-12);
    EXPECT_NEAR(peaks[1][1], a, 0.05 * um + 1e-12);
    EXPECT_NEAR(peaks[0][3], peaks[0][1], 1e-15); // one species: the partial is the total
}

// Fact: the settings are checked: a word for nShells names the file, line 2 and the keyword;
// r_max > wallOffset is refused; -help prints the usage table; -dry-run writes nothing.
TEST(PostRDF, badSettingsRefusedAndHelp)
{
    LatticeCase c("rdfBad");
    std::string out;
    c.writeFile("system/postRDFDict", "wallOffset 8 [um];\nnShells many;\n");
    EXPECT_NE(c.run(POSTRDF_EXE, "", out), 0);
    EXPECT_NE(out.find("postRDFDict"), std::string::npos) << out;
    EXPECT_NE(out.find("line 2"), std::string::npos) << out;
    EXPECT_NE(out.find("nShells"), std::string::npos) << out;
    c.writeFile("system/postRDFDict", "wallOffset 8 [um];\n");
    EXPECT_NE(c.run(POSTRDF_EXE, "", out), 0); // 150 x 0.1 um = 15 um > 8 um
    EXPECT_NE(out.find("wallOffset"), std::string::npos) << out;
    EXPECT_EQ(c.run(POSTRDF_EXE, "-nShells 70 -dry-run", out), 0) << out;
    EXPECT_FALSE(fs::exists(c.path() / "postProcessing"));
    EXPECT_EQ(c.run(POSTRDF_EXE, "-help", out), 0);
    EXPECT_NE(out.find("Usage: postRDF"), std::string::npos) << out;
    EXPECT_NE(out.find("-nShells"), std::string::npos) << out;
}

// Fact: perfect FCC with 12 nearest neighbours: q6 = 0.57452 per region particle, every bond
// crystal-like, G6 = 1 in the first shells; the q6 field holds 0.57452 for interior particles.
TEST(PostG6, fccCaseIsPerfectlyOrdered)
{
    LatticeCase c("g6");
    c.writeFile("system/postG6Dict", "neighbours nNearest;\nn 12;\nwallOffset 8 [um];\nnShells 50;\n");
    std::string out;
    ASSERT_EQ(c.run(POSTG6_EXE, "", out), 0) << out;
    const auto summary = rows(c.read("postProcessing/postG6/0/summary.dat"));
    ASSERT_EQ(summary.size(), 1u);
    EXPECT_NEAR(summary[0][2], 0.574524, 5e-6);  // q6
    EXPECT_DOUBLE_EQ(summary[0][5], 1.0);        // crystal fraction
    const auto g6 = rows(c.read("postProcessing/postG6/0/g6.dat"));
    ASSERT_EQ(g6.size(), 50u);
    int filled = 0;
    for (const auto& r : g6)
        if (r[0] < 4.5 * um && r[3] > 0)
        {
            ++filled;
            EXPECT_NEAR(r[1], 1, 1e-9) << "r = " << r[0];
        }
    EXPECT_GE(filled, 2);
    const std::string q6 = c.read("0/lagrangian/particles/q6");
    EXPECT_NE(q6.find("0.574524"), std::string::npos) << q6.substr(0, 800);
    EXPECT_NE(c.read("0/lagrangian/particles/psi6").find("\n1\n"), std::string::npos);
    c.writeFile("system/postG6Dict", "neighbours voronoi;\n");
    EXPECT_NE(c.run(POSTG6_EXE, "", out), 0);
    EXPECT_NE(out.find("not available yet"), std::string::npos) << out;
}

// Fact: with -cases the realizations are averaged: for two samples the mean is (g_A + g_B)/2
// and the standard error of the mean |g_A - g_B| / 2, shell by shell (g_A, g_B: each case
// alone); two selected times of one state average to that state with zero error.
TEST(PostRDF, realizationsAndTimesAreAveraged)
{
    const ParticleCloud gasA = idealGas(3000, vector::Zero(), vector::Constant(60 * um), 11, 1 * um, 0.5, 0.5 * um);
    const ParticleCloud gasB = idealGas(3000, vector::Zero(), vector::Constant(60 * um), 12, 1 * um, 0.5, 0.5 * um);
    LatticeCase A("realA", &gasA, 60 * um, {"0", "1"});
    LatticeCase B("realB", &gasB, 60 * um, {"0", "1"});
    std::string out;
    ASSERT_EQ(A.run(POSTRDF_EXE, "-time 0", out), 0) << out;
    ASSERT_EQ(B.run(POSTRDF_EXE, "-time 0", out), 0) << out;
    const auto gA = rows(A.read("postProcessing/postRDF/0/rdf.dat"));
    const auto gB = rows(B.read("postProcessing/postRDF/0/rdf.dat"));
    ASSERT_EQ(A.run(POSTRDF_EXE, "-time 0 -cases '" + B.path().string() + "'", out), 0) << out;
    const auto gAB = rows(A.read("postProcessing/postRDF/0/rdf.dat"));
    ASSERT_EQ(gAB.size(), 150u);
    ASSERT_EQ(gAB[0].size(), 9u); // r, g, err, three pairs with errors
    int compared = 0;
    for (std::size_t k = 0; k < gAB.size(); ++k)
        for (std::size_t col : {1, 3, 5, 7})
        {
            EXPECT_NEAR(gAB[k][col], 0.5 * (gA[k][col] + gB[k][col]), 1e-8 * (1 + gAB[k][col]));
            EXPECT_NEAR(gAB[k][col + 1], 0.5 * std::abs(gA[k][col] - gB[k][col]), 1e-8 * (1 + gAB[k][col]));
            ++compared;
        }
    EXPECT_EQ(compared, 600);
    // Two times of the same state: their average is that state, with zero spread.
    ASSERT_EQ(A.run(POSTRDF_EXE, "", out), 0) << out;
    const auto g01 = rows(A.read("postProcessing/postRDF/0-1/rdf.dat"));
    ASSERT_EQ(g01.size(), 150u);
    for (std::size_t k = 0; k < g01.size(); ++k)
    {
        EXPECT_NEAR(g01[k][1], gA[k][1], 1e-8 * (1 + gA[k][1]));
        EXPECT_NEAR(g01[k][2], 0, 1e-8);
    }
    // A realization with a different number of selected times is refused.
    ASSERT_EQ(A.run(POSTRDF_EXE, "-cases '" + B.path().string() + "' -time 0:1", out), 0) << out;
    fs::remove_all(B.path() / "1");
    EXPECT_NE(A.run(POSTRDF_EXE, "-cases '" + B.path().string() + "' -time 0:1", out), 0);
    EXPECT_NE(out.find("selected times"), std::string::npos) << out;
}
