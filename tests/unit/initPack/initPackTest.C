// initPack end to end: the recipe (readInitPackDict + makePacking) and the executable on
// small cases in a temporary directory. Facts checked independently of the insertion:
// brute-force overlaps of the written positions, the solid fraction recomputed from the
// written diameters, identical files for one seed, the exit code and the files left for
// -dry-run, an existing time 0, bad input and an unreachable target.
#include "dictionary.H"
#include "error.H"
#include "fileOps.H"
#include "initPackCase.H"
#include "lagrangianIO.H"
#include "testCase.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace packFoam;
namespace fs = std::filesystem;

namespace
{

const char* geometryText = "min (0 0 0) [um];\nmax (60 60 80) [um];\n";

std::string packDict(const std::string& extra = "", const std::string& p = "0.5", int n = 500)
{
    return "nParticles " + std::to_string(n) + ";\nseed 2026;\norder largestFirst;\nmaxAttempts 20000;\n"
           + extra + "distribution\n{\n    type binary;\n    binaryCoeffs\n    {\n        a 4 [um];\n"
           "        b 2 [um];\n        p " + p + ";\n        fractions number;\n    }\n}\n";
}

// A case with system/initPackDict and constant/geometry; run() runs initPack on it.
class InitPackCase : public test::TemporaryCase
{
public:
    explicit InitPackCase(const std::string& initPackDict, const std::string& geometry = geometryText)
        : TemporaryCase("initPack")
    {
        writeFile("system/initPackDict", initPackDict);
        writeFile("constant/geometry", geometry);
    }
    // Run initPack; returns the exit status, output in `out`.
    int run(const std::string& options, std::string& out) const
    {
        const test::RunResult r = TemporaryCase::run(INITPACK_EXE, options);
        out = r.output;
        return r.status;
    }
};

} // namespace

// Fact: the written packing has no overlap (brute force over the positions and diameters
// read back from 0/), and every sphere lies inside the walls.
TEST(initPack, WrittenPackingHasNoOverlap)
{
    InitPackCase c(packDict());
    std::string out;
    ASSERT_EQ(c.run("", out), 0) << out;
    const ParticleCloud cloud = readLagrangianCloud(c.path() / "0", "particles");
    ASSERT_EQ(cloud.size(), 500u);
    const auto& p = cloud.position();
    const auto& r = cloud.radius();
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        for (int a = 0; a < 3; ++a)
        {
            EXPECT_GE(p[i][a] - r[i], 0.0);
            EXPECT_LE(p[i][a] + r[i], a == 2 ? 80e-6 : 60e-6);
        }
        for (std::size_t j = i + 1; j < p.size(); ++j) ASSERT_GE((p[i] - p[j]).norm(), r[i] + r[j]) << i << " " << j;
    }
    EXPECT_TRUE(fs::exists(c.path() / "VTK" / "particles.pvd"));
    EXPECT_TRUE(fs::exists(c.path() / "constant" / "polyMesh" / "points"));
    EXPECT_NE(out.find("minimum surface gap"), std::string::npos);
}

// Fact: the printed solid fraction equals sum(pi d^3 / 6) / region volume, computed here
// from the diameters written to 0/lagrangian/particles/d.
TEST(initPack, PrintedSolidFractionIsVolumeOverRegion)
{
    InitPackCase c(packDict("region { wallOffset 5 [um]; }\n", "0.5", 200));
    std::string out;
    ASSERT_EQ(c.run("", out), 0) << out;
    const std::vector<scalar> d = readScalarField(c.path() / "0" / "lagrangian" / "particles" / "d");
    scalar v = 0;
    for (scalar x : d) v += pi * x * x * x / 6;
    const scalar phi = v / (50e-6 * 50e-6 * 70e-6);
    const std::string key = "Solid fraction of the region (exact sphere-box volumes):";
    const auto at = out.find(key);
    ASSERT_NE(at, std::string::npos) << out;
    const double printed = std::stod(out.substr(at + key.size()));
    EXPECT_NEAR(printed, phi, 1e-7 * phi); // printed with 8 significant digits
}

// Fact: one seed gives byte-identical files; another seed gives other positions.
TEST(initPack, SameSeedSameFiles)
{
    InitPackCase a(packDict()), b(packDict());
    std::string out;
    ASSERT_EQ(a.run("", out), 0) << out;
    ASSERT_EQ(b.run("", out), 0) << out;
    for (const char* f : {"positions", "d", "typeId", "origId", "U"})
    {
        EXPECT_EQ(readFile(a.path() / "0/lagrangian/particles" / f), readFile(b.path() / "0/lagrangian/particles" / f)) << f;
    }
    ASSERT_EQ(b.run("-overwrite -seed 2027", out), 0) << out;
    EXPECT_NE(readFile(a.path() / "0/lagrangian/particles/positions"), readFile(b.path() / "0/lagrangian/particles/positions"));
}

// Fact: an existing time 0 is kept (exit 1) unless -overwrite; -dry-run writes nothing.
TEST(initPack, RefusesOverwriteAndDryRunWritesNothing)
{
    InitPackCase c(packDict());
    std::string out;
    ASSERT_EQ(c.run("-dry-run", out), 0) << out;
    EXPECT_FALSE(fs::exists(c.path() / "0"));
    EXPECT_FALSE(fs::exists(c.path() / "VTK"));
    EXPECT_FALSE(fs::exists(c.path() / "constant" / "polyMesh"));
    ASSERT_EQ(c.run("", out), 0) << out;
    const std::string before = readFile(c.path() / "0/lagrangian/particles/positions");
    EXPECT_EQ(c.run("-seed 5", out), 1);
    EXPECT_NE(out.find("-overwrite"), std::string::npos) << out;
    EXPECT_EQ(readFile(c.path() / "0/lagrangian/particles/positions"), before);
    EXPECT_EQ(c.run("-seed 5 -overwrite", out), 0) << out;
    EXPECT_NE(readFile(c.path() / "0/lagrangian/particles/positions"), before);
}

// Fact: bad input stops with the file, the line and the keyword, and writes nothing.
TEST(initPack, BadInputNamesFileAndLine)
{
    // line 11 of initPackDict is "        b -2 [um];"
    std::string text = packDict();
    text.replace(text.find("b 2 [um]"), 8, "b -2 [um]");
    InitPackCase c(text);
    std::string out;
    EXPECT_EQ(c.run("", out), 1);
    EXPECT_NE(out.find("initPackDict"), std::string::npos) << out;
    EXPECT_NE(out.find("line 11"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(c.path() / "0"));

    InitPackCase m("seed 1;\n" + packDict().substr(packDict().find("order")));
    EXPECT_EQ(m.run("", out), 1);
    EXPECT_NE(out.find("nParticles"), std::string::npos) << out;
}

// Fact: an unreachable target says how many were placed and what to change; nothing is
// written (p = 0: 540 spheres of 4 um, solid fraction 0.50 of the box, above RSA's reach).
TEST(initPack, UnreachableTargetWritesNothing)
{
    InitPackCase c(packDict("", "0.0", 540));
    std::string out;
    EXPECT_EQ(c.run("", out), 1);
    EXPECT_NE(out.find("Placed "), std::string::npos) << out;
    EXPECT_NE(out.find("solid fraction reached"), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(c.path() / "0"));
}

// Fact: settings are read with units and defaults; a Maxwellian initial velocity has the
// requested per-component standard deviation (N = 2000: within 10%).
TEST(initPack, SettingsAndMaxwellianVelocity)
{
    const Dictionary d = Dictionary::parse(
        packDict("minGap 0.1 [um];\ninitialVelocity { type maxwellian; speed 0.02 [m/s]; }\n", "0.5", 2000),
        "system/initPackDict");
    const Box box(vector::Zero(), vector(100e-6, 100e-6, 100e-6));
    const InitPackSettings s = readInitPackDict(d, box);
    EXPECT_NEAR(s.insertion.minGap, 1e-7, 1e-20);
    EXPECT_EQ(s.insertion.maxAttempts, 20000);
    InitPackReport rep;
    const ParticleCloud cloud = makePacking(s, box, rep);
    double sum2 = 0;
    for (const auto& u : cloud.U()) sum2 += u.squaredNorm();
    EXPECT_NEAR(std::sqrt(sum2 / (3.0 * cloud.size())), 0.02, 0.002);
    EXPECT_GE(rep.certificate.minPairGap, 1e-7 * (1 - 1e-9));
    EXPECT_EQ(rep.countPerSpecies[0], 1000);
    EXPECT_EQ(rep.countPerSpecies[1], 1000);
}

// Fact: with the mesh, initPack writes what OpenFOAM's tools need where the case has none
// (system/fvSchemes, fvSolution, controlDict): dictionaries packFoam reads without warning,
// the controlDict in plain SI numbers with adjustTimeStep yes (no 'auto', no unit words).
// Files the case has are left byte for byte; -dry-run and writeMesh no write none.
TEST(initPack, WritesOpenFOAMSystemFilesWhereAbsent)
{
    InitPackCase c(packDict("", "0.5", 50));
    std::string out;
    ASSERT_EQ(c.run("-dry-run", out), 0) << out;
    for (const char* f : {"fvSchemes", "fvSolution", "controlDict"})
        EXPECT_FALSE(fs::exists(c.path() / "system" / f)) << f;
    ASSERT_EQ(c.run("", out), 0) << out;
    for (const char* f : {"fvSchemes", "fvSolution", "controlDict"})
    {
        ASSERT_TRUE(fs::exists(c.path() / "system" / f)) << f;
        EXPECT_NE(out.find(std::string("Wrote system/") + f), std::string::npos) << out;
    }
    const Dictionary schemes = Dictionary::readFile(c.path() / "system" / "fvSchemes");
    for (const char* sub : {"ddtSchemes", "gradSchemes", "divSchemes", "laplacianSchemes", "interpolationSchemes",
                            "snGradSchemes"})
        EXPECT_TRUE(schemes.isDict(sub)) << sub;
    EXPECT_TRUE(Dictionary::readFile(c.path() / "system" / "fvSolution").isDict("solvers"));
    const std::string controlText = readFile(c.path() / "system" / "controlDict");
    EXPECT_EQ(controlText.find("auto"), std::string::npos) << controlText;
    EXPECT_EQ(controlText.find('['), std::string::npos) << controlText;
    const Dictionary control = Dictionary::readFile(c.path() / "system" / "controlDict");
    EXPECT_TRUE(control.get<bool>("adjustTimeStep"));
    EXPECT_GT(control.get<scalar>("deltaT"), 0);
    EXPECT_EQ(control.get<scalar>("endTime"), 0);
    EXPECT_EQ(control.get<std::string>("writeFormat"), "ascii");

    // Existing files stay as they are (a case's own controlDict, fvSchemes).
    InitPackCase d(packDict("", "0.5", 50));
    const std::string own = "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n"
                            "endTime 0.01;\nadjustTimeStep yes;\ndeltaT 1e-9;\nwriteInterval 10;\n"
                            "writeFormat binary;\n";
    const std::string ownSchemes = "FoamFile { version 2.0; format ascii; class dictionary; object fvSchemes; }\n"
                                   "ddtSchemes { default Euler; }\n";
    d.writeFile("system/controlDict", own);
    d.writeFile("system/fvSchemes", ownSchemes);
    ASSERT_EQ(d.run("", out), 0) << out;
    EXPECT_EQ(readFile(d.path() / "system" / "controlDict"), own);
    EXPECT_EQ(readFile(d.path() / "system" / "fvSchemes"), ownSchemes);
    EXPECT_TRUE(fs::exists(d.path() / "system" / "fvSolution"));
    EXPECT_EQ(out.find("Wrote system/controlDict"), std::string::npos) << out;

    // writeMesh no: no mesh, and none of the files that go with it.
    InitPackCase e(packDict("writeMesh no;\n", "0.5", 50));
    ASSERT_EQ(e.run("", out), 0) << out;
    for (const char* f : {"fvSchemes", "fvSolution", "controlDict"})
        EXPECT_FALSE(fs::exists(e.path() / "system" / f)) << f;
}
