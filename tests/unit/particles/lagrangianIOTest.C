// Lagrangian fields in OpenFOAM's layout: round trips, format facts, error reporting, speed.
#include "lagrangianIO.H"
#include "dictionary.H"
#include "error.H"
#include "fileOps.H"
#include "testCase.H"
#include "testCloud.H"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>

using namespace packFoam;
using packFoam::test::TemporaryCase;
namespace fs = std::filesystem;

namespace
{

template<class T>
bool bitEqual(const std::vector<T>& a, const std::vector<T>& b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expectSameCloud(const ParticleCloud& a, const ParticleCloud& b, bool velocities)
{
    ASSERT_EQ(a.size(), b.size());
    EXPECT_TRUE(bitEqual(a.position(), b.position()));
    EXPECT_TRUE(bitEqual(a.radius(), b.radius()));
    if (velocities)
    {
        EXPECT_TRUE(bitEqual(a.U(), b.U()));
        EXPECT_TRUE(bitEqual(a.omega(), b.omega()));
    }
    EXPECT_EQ(a.typeId(), b.typeId());
    EXPECT_EQ(a.origId(), b.origId());
    EXPECT_EQ(a.speciesNames(), b.speciesNames());
}

std::vector<std::string> lines(const std::string& text)
{
    std::vector<std::string> out;
    std::istringstream is(text);
    for (std::string l; std::getline(is, l);) out.push_back(l);
    return out;
}

std::string header(const std::string& cls, const std::string& object, const std::string& fmt = "ascii")
{
    return "FoamFile\n{\n    version 2.0;\n    format " + fmt + ";\n    class " + cls
           + ";\n    object " + object + ";\n}\n";
}

} // namespace

// Fact: ascii with writePrecision 17 and binary both give back every field bit for bit
// (a restart is exact); 17 significant digits round-trip any double.
TEST(LagrangianIO, roundTripIsBitExactAsciiAndBinary)
{
    const ParticleCloud cloud = test::awkwardCloud(500);
    for (WriteFormat fmt : {WriteFormat::ascii, WriteFormat::binary})
    {
        const TemporaryCase tCase(std::string("rt_") + formatWord(fmt));
        const fs::path t = tCase.path() / "0.001";
        LagrangianWriteOptions o;
        o.format = fmt;
        o.precision = 17;
        writeLagrangianCloud(t, cloud, o);
        const ParticleCloud back = readLagrangianCloud(t, "particles");
        SCOPED_TRACE(formatWord(fmt));
        expectSameCloud(cloud, back, true);
    }
}

// Fact: positions and d are exact whatever writePrecision is (they are always written with
// max_digits10 = 17); U follows writePrecision (6 digits: relative error <= 5e-6).
TEST(LagrangianIO, positionsAndDiameterExactAtLowWritePrecision)
{
    const ParticleCloud cloud = test::awkwardCloud(200);
    const TemporaryCase tCase("lowprec");
    const fs::path t = tCase.path() / "0";
    LagrangianWriteOptions o;
    o.precision = 6;
    writeLagrangianCloud(t, cloud, o);
    const ParticleCloud back = readLagrangianCloud(t);
    EXPECT_TRUE(bitEqual(cloud.position(), back.position()));
    EXPECT_TRUE(bitEqual(cloud.radius(), back.radius()));
    for (std::size_t i = 0; i < cloud.size(); ++i)
        EXPECT_NEAR(back.U()[i].x(), cloud.U()[i].x(), 5e-6 * std::abs(cloud.U()[i].x()) + 1e-300);
}

// Fact (measured with ParaView 5.11 / OpenFOAM v1912; doc/output-formats.md): positions rows are
// `(x y z) celli` with celli -1, the list is `N ( ... )`, class Cloud<...>.
TEST(LagrangianIO, positionsRowsAreVectorThenCell)
{
    const ParticleCloud cloud = test::awkwardCloud(50);
    const TemporaryCase tCase("rows");
    const fs::path t = tCase.path() / "0";
    writeLagrangianCloud(t, cloud);
    const std::vector<std::string> l = lines(readFile(t / "lagrangian/particles/positions"));
    const std::regex row(R"(^\(([-+0-9.eE]+) ([-+0-9.eE]+) ([-+0-9.eE]+)\) -1$)");
    std::size_t rows = 0;
    bool inList = false;
    std::size_t declared = 0;
    for (std::size_t i = 0; i < l.size(); ++i)
    {
        if (!inList && l[i] == "(" && i > 0) { inList = true; declared = std::stoul(l[i - 1]); continue; }
        if (inList && l[i] == ")") break;
        if (inList) { EXPECT_TRUE(std::regex_match(l[i], row)) << l[i]; ++rows; }
    }
    EXPECT_EQ(rows, cloud.size());
    EXPECT_EQ(declared, cloud.size());
}

// Fact: header classes and locations are those OpenFOAM uses (doc/output-formats.md): Cloud<...> for
// positions, vectorField / scalarField / labelField for fields, location "<time>/lagrangian/
// <cloud>", and cloudProperties says `geometry positions;` (else v1912 loads 0 particles).
TEST(LagrangianIO, headerClassesAndCloudProperties)
{
    const ParticleCloud cloud = test::awkwardCloud(10);
    const TemporaryCase tCase("classes");
    const fs::path t = tCase.path() / "stage.tmp";
    LagrangianWriteOptions o;
    o.timeName = "0.5"; // written into a staging directory whose name is not the time
    writeLagrangianCloud(t, cloud, o);
    const fs::path dir = t / "lagrangian/particles";
    const std::pair<const char*, const char*> expected[] = {
        {"positions", "Cloud<passiveParticle>"}, {"U", "vectorField"}, {"omega", "vectorField"},
        {"d", "scalarField"}, {"typeId", "labelField"}, {"origId", "labelField"}};
    for (const auto& [object, cls] : expected)
    {
        const FoamFileData f = readFoamFile(dir / object);
        EXPECT_EQ(f.foamClass, cls) << object;
        EXPECT_EQ(f.object, object);
        EXPECT_EQ(f.location, "0.5/lagrangian/particles");
        // and the header is one the dictionary parser reads on its own
        const Dictionary h = Dictionary::parse(f.text.substr(0, f.bodyStart), f.file);
        EXPECT_EQ(h.subDict("FoamFile").get<std::string>("class"), cls);
    }
    const Dictionary props = Dictionary::readFile(cloudPropertiesFile(t, "particles"));
    EXPECT_EQ(props.get<std::string>("geometry"), "positions");
    EXPECT_EQ(props.get<std::vector<std::string>>("speciesNames"),
              (std::vector<std::string>{"large", "small"}));
    EXPECT_EQ(props.subDict("FoamFile").get<std::string>("location"), "0.5/uniform/lagrangian/particles");
}

// Fact (OpenFOAM conventions: IOobject::writeHeader, UList::writeList,
// particle::writePosition): binary files say `format binary; arch "LSB;label=32;scalar=64"`,
// a field is `N\n(` + N*sizeof raw bytes + `)`, a positions row is `(` 3 doubles + int32
// celli `)` (28 bytes) on its own line.
TEST(LagrangianIO, binaryLayoutFollowsOpenFOAM)
{
    const ParticleCloud cloud = test::awkwardCloud(20);
    const TemporaryCase tCase("binlayout");
    const fs::path t = tCase.path() / "0";
    LagrangianWriteOptions o;
    o.format = WriteFormat::binary;
    writeLagrangianCloud(t, cloud, o);
    const fs::path dir = t / "lagrangian/particles";

    const FoamFileData u = readFoamFile(dir / "U");
    EXPECT_EQ(u.format, WriteFormat::binary);
    EXPECT_NE(u.text.find("arch        \"LSB;label=32;scalar=64\";"), std::string::npos);
    const std::string body = "\n20\n(";
    const std::size_t at = u.text.find(body, u.bodyStart);
    ASSERT_NE(at, std::string::npos);
    const std::size_t raw = at + body.size();
    EXPECT_EQ(u.text[raw + 20 * 24], ')');
    EXPECT_EQ(std::memcmp(u.text.data() + raw, cloud.U().data(), 20 * 24), 0);

    const FoamFileData tId = readFoamFile(dir / "typeId");
    const std::size_t at2 = tId.text.find(body, tId.bodyStart);
    ASSERT_NE(at2, std::string::npos);
    EXPECT_EQ(tId.text[at2 + body.size() + 20 * 4], ')'); // int32 labels

    const FoamFileData p = readFoamFile(dir / "positions");
    const std::string pbody = "\n20\n(\n";
    const std::size_t at3 = p.text.find(pbody, p.bodyStart);
    ASSERT_NE(at3, std::string::npos);
    const char* rec = p.text.data() + at3 + pbody.size();
    for (int i = 0; i < 20; ++i, rec += 31)
    {
        ASSERT_EQ(rec[0], '(');
        EXPECT_EQ(std::memcmp(rec + 1, cloud.position()[i].data(), 24), 0);
        std::int32_t celli;
        std::memcpy(&celli, rec + 25, 4);
        EXPECT_EQ(celli, -1);
        ASSERT_EQ(rec[29], ')');
        ASSERT_EQ(rec[30], '\n');
    }
    EXPECT_EQ(rec[0], ')');
}

// Fact: OpenFOAM writes lists whose entries are all equal as `N{v}` and short lists inline
// as `N(a b c)`; both read back as N values.
TEST(LagrangianIO, readsUniformAndInlineLists)
{
    const TemporaryCase tCase("uniform");
    const fs::path t = tCase.path() / "0";
    const fs::path dir = t / "lagrangian/particles";
    fs::create_directories(dir);
    writeFileAtomic(dir / "positions", header("Cloud<basicKinematicCollidingParcel>", "positions")
                                           + "3\n(\n(0 0 0) 0\n(1e-5 0 0) 0 0 0 0 0.5 0 3\n(2e-5 0 0) -1\n)\n");
    writeFileAtomic(dir / "d", header("scalarField", "d") + "3{8e-06}\n// end\n");
    writeFileAtomic(dir / "U", header("vectorField", "U") + "3{(0 0 -0.25)}");
    writeFileAtomic(dir / "omega", header("vectorField", "omega") + "3((1 2 3) (4 5 6) (7 8 9))");
    writeFileAtomic(dir / "typeId", header("labelField", "typeId") + "3{0}");
    writeFileAtomic(dir / "origId", header("labelField", "origId") + "3(7 8 9)");
    const ParticleCloud c = readLagrangianCloud(t);
    ASSERT_EQ(c.size(), 3u);
    EXPECT_EQ(c.position()[1], vector(1e-5, 0, 0));
    for (int i = 0; i < 3; ++i)
    {
        EXPECT_EQ(c.radius()[i], 4e-6);
        EXPECT_EQ(c.U()[i], vector(0, 0, -0.25));
        EXPECT_EQ(c.origId()[i], 7 + i);
    }
    EXPECT_EQ(c.omega()[2], vector(7, 8, 9));
    // Binary files with a uniform list, and an empty binary list (size alone).
    writeFileAtomic(dir / "U", header("vectorField", "U", "binary") + "\n3{(1 1 1)}\n");
    EXPECT_EQ(readVectorField(dir / "U", 3)[2], vector(1, 1, 1));
    writeFileAtomic(dir / "e", header("scalarField", "e", "binary") + "\n0\n");
    EXPECT_TRUE(readScalarField(dir / "e").empty());
}

// Fact: a field whose size differs from the number of positions is a FatalIOError that
// names that field's file.
TEST(LagrangianIO, sizeMismatchNamesTheFile)
{
    const ParticleCloud cloud = test::awkwardCloud(5);
    const TemporaryCase tCase("mismatch");
    const fs::path t = tCase.path() / "0";
    writeLagrangianCloud(t, cloud);
    const fs::path u = t / "lagrangian/particles/U";
    writeFileAtomic(u, header("vectorField", "U") + "4\n(\n(0 0 0)\n(0 0 0)\n(0 0 0)\n(0 0 0)\n)\n");
    try
    {
        readLagrangianCloud(t);
        FAIL() << "no error for 4 U values and 5 positions";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.file(), u.string());
        EXPECT_NE(std::string(e.what()).find(u.string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("4 values"), std::string::npos) << e.what();
    }
}

// Fact: malformed lists are errors with file and line, never silently shortened data.
TEST(LagrangianIO, malformedListsAreErrorsWithLine)
{
    const TemporaryCase dirCase("malformed");
    const fs::path dir = dirCase.path();
    struct Case { const char* body; int line; };
    const Case cases[] = {
        // the header takes lines 1-7; the body starts on line 8
        {"3\n(\n1\n2\n)\n", 12},        // declared 3, found 2: at the ')' on line 12
        {"2\n(\n1\n2\n3\n)\n", 12},     // more than declared: at '3'
        {"2\n(\n1\nabc\n)\n", 11},      // not a number
        {"2\n(\n1\n2\n", 12},           // missing ')': at the end of the file
    };
    for (const Case& c : cases)
    {
        writeFileAtomic(dir / "d", header("scalarField", "d") + c.body);
        try
        {
            readScalarField(dir / "d");
            ADD_FAILURE() << "no error for body " << c.body;
        }
        catch (const FatalIOError& e)
        {
            EXPECT_EQ(e.file(), (dir / "d").string());
            EXPECT_EQ(e.line(), c.line) << c.body << " -> " << e.what();
        }
    }
    // wrong class
    writeFileAtomic(dir / "d", header("vectorField", "d") + "0()");
    EXPECT_THROW(readScalarField(dir / "d"), FatalIOError);
    // truncated binary data
    std::string bin = header("scalarField", "d", "binary") + "\n3\n(";
    bin.append(16, '\0');
    writeFileAtomic(dir / "d", bin);
    EXPECT_THROW(readScalarField(dir / "d"), FatalIOError);
    // no header
    writeFileAtomic(dir / "d", "3(1 2 3)");
    EXPECT_THROW(readScalarField(dir / "d"), FatalIOError);
}

// Fact: a cloud with only barycentric `coordinates` (OpenFOAM's default) is refused with a
// message, not read as 0 particles.
TEST(LagrangianIO, coordinatesOnlyCloudIsRefused)
{
    const TemporaryCase tCase("coords");
    const fs::path t = tCase.path() / "0";
    fs::create_directories(t / "lagrangian/particles");
    writeFileAtomic(t / "lagrangian/particles/coordinates", header("Cloud<passiveParticle>", "coordinates") + "0()");
    try { readLagrangianCloud(t); FAIL(); }
    catch (const FatalIOError& e) { EXPECT_NE(std::string(e.what()).find("coordinates"), std::string::npos); }
}

// Fact: a 100k-particle cloud written and read back is the same cloud, bit for bit.
TEST(LagrangianIO, largeCloudRoundTripsExactly)
{
    // 100k particles through the direct body readers (not the dictionary tokenizer), both
    // formats, bit-exact. Their speed is measured in tests/benchmarks/lagrangianIOBenchmark.
    const ParticleCloud cloud = test::awkwardCloud(100000);
    for (WriteFormat fmt : {WriteFormat::ascii, WriteFormat::binary})
    {
        const TemporaryCase tCase(std::string("large_") + formatWord(fmt));
        const fs::path t = tCase.path() / "0";
        LagrangianWriteOptions o;
        o.format = fmt;
        o.precision = 17;
        writeLagrangianCloud(t, cloud, o);
        const ParticleCloud back = readLagrangianCloud(t);
        expectSameCloud(cloud, back, true);
    }
}
