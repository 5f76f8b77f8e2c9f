// PostCase and writeTable: the shared plumbing of the post-processing utilities.
#include "postCase.H"
#include "postTable.H"
#include "testCase.H"

#include "cloudCheck.H"
#include "postOptions.H"
#include "error.H"
#include "fileOps.H"
#include "lagrangianIO.H"
#include "vtkCloudWriter.H"
#include "vtkSnapshotFields.H"

#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <fstream>
#include <functional>
#include <limits>
#include <unistd.h>

using namespace packFoam;
using packFoam::test::TemporaryCase;
namespace fs = std::filesystem;

namespace
{

struct TinyCase
{
    TemporaryCase scratch{"postCase"};
    fs::path dir = scratch.path();
    ParticleCloud cloud;

    TinyCase()
    {
        fs::create_directories(dir / "constant");
        fs::create_directories(dir / "system");
        writeFileAtomic(dir / "constant" / "geometry", "min (0 0 0) [um]; max (20 20 20) [um];\n");
        writeFileAtomic(dir / "constant" / "particleProperties",
                        "species { large { rho 1000 [kg/m^3]; Y 1e6 [Pa]; nu 0.3; } small { rho 2000 [kg/m^3]; Y 1e6 [Pa]; nu 0.3; } }\n");
        writeFileAtomic(dir / "system" / "controlDict", "application packFoam;\n");
        cloud.speciesNames() = {"large", "small"};
        // Ids deliberately not in index order, so the VTK match by origId is exercised.
        cloud.addParticle(vector(5e-6, 5e-6, 5e-6), 2e-6, 0, 7);
        cloud.addParticle(vector(15e-6, 5e-6, 5e-6), 1e-6, 1, 3);
        cloud.addParticle(vector(5e-6, 15e-6, 5e-6), 2e-6, 0, 5);
        for (const char* t : {"0", "0.001"})
        {
            writeLagrangianCloud(dir / t, cloud);
            VtkCloudSeries(dir / "VTK").write(std::stod(t), cloud);
        }
    }

    argList args(std::vector<std::string> extra = {}) const
    {
        argList a("postTest");
        std::vector<std::string> argv = {"-case", dir.string()};
        argv.insert(argv.end(), extra.begin(), extra.end());
        a.parse(argv);
        return a;
    }
};

} // namespace

TEST(PostCase, TimesBoxSettingsAndMasses)
{
    TinyCase c;
    const argList args = c.args({"-latestTime"});
    PostCase post(args, "postTest");
    ASSERT_EQ(post.times().size(), 1u);
    EXPECT_EQ(post.times()[0].name, "0.001");
    EXPECT_NEAR(post.box().max().x(), 20e-6, 1e-18);
    EXPECT_FALSE(post.hasSettingsFile());
    const ParticleCloud cloud = post.readCloud(post.times()[0]);
    ASSERT_EQ(cloud.size(), 3u);
    // m = rho 4/3 pi R^3 from constant/particleProperties, per species
    EXPECT_NEAR(cloud.mass()[0], 1000 * 4.0 / 3.0 * M_PI * 8e-18, 1e-27);
    EXPECT_NEAR(cloud.mass()[1], 2000 * 4.0 / 3.0 * M_PI * 1e-18, 1e-27);
    EXPECT_EQ(post.outputDir(post.times()[0]), c.dir / "postProcessing" / "postTest" / "0.001");
    EXPECT_TRUE(fs::is_directory(post.outputDir(post.times()[0])));
}

TEST(PostCase, SettingsFileIsReadWithLineNumbers)
{
    TinyCase c;
    writeFileAtomic(c.dir / "system" / "postTestDict", "dr 0.1 [um];\n\nnShells oops;\n");
    PostCase post(c.args(), "postTest");
    ASSERT_TRUE(post.hasSettingsFile());
    EXPECT_EQ(post.times().size(), 2u);
    EXPECT_NEAR(post.settings().getDimensioned<scalar>("dr", dimLength), 1e-7, 1e-20);
    try
    {
        (void)post.settings().get<label>("nShells");
        FAIL() << "a word read as a number must be an error";
    }
    catch (const FatalIOError& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("postTestDict"), std::string::npos) << what;
        EXPECT_NE(what.find("3"), std::string::npos) << what;
        EXPECT_NE(what.find("nShells"), std::string::npos) << what;
    }
}

TEST(PostCase, ParticleScalarGoesToTheTimeDirectoryAndTheVtkSnapshotById)
{
    TinyCase c;
    PostCase post(c.args({"-latestTime"}), "postTest");
    const TimeDir& t = post.times()[0];
    const std::vector<scalar> psi6 = {0.7, 0.3, 0.5}; // per particle of the time directory (ids 7 3 5)
    post.writeParticleScalar(t, "psi6", psi6);

    const std::vector<scalar> back = readScalarField(c.dir / t.name / "lagrangian" / "particles" / "psi6", 3);
    for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(back[i], psi6[i]);

    const std::vector<VtkSeriesStep> steps = readPvd(c.dir / "VTK" / "particles.pvd");
    ASSERT_EQ(steps.size(), 2u);
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((c.dir / "VTK" / steps[1].file).c_str());
    reader->Update();
    vtkDataArray* a = reader->GetOutput()->GetPointData()->GetArray("psi6");
    vtkDataArray* ids = reader->GetOutput()->GetPointData()->GetArray("origId");
    ASSERT_NE(a, nullptr);
    ASSERT_NE(ids, nullptr);
    ASSERT_EQ(a->GetNumberOfTuples(), 3);
    for (vtkIdType p = 0; p < 3; ++p)
    {
        const long id = long(ids->GetTuple1(p));
        const double expected = id == 7 ? 0.7 : id == 3 ? 0.3 : 0.5;
        EXPECT_DOUBLE_EQ(a->GetTuple1(p), expected) << "origId " << id;
    }
    // The other arrays survive the rewrite.
    EXPECT_NE(reader->GetOutput()->GetPointData()->GetArray("radius"), nullptr);

    // Time 0's snapshot is untouched.
    vtkNew<vtkXMLPolyDataReader> reader0;
    reader0->SetFileName((c.dir / "VTK" / steps[0].file).c_str());
    reader0->Update();
    EXPECT_EQ(reader0->GetOutput()->GetPointData()->GetArray("psi6"), nullptr);
}

TEST(PostCase, SnapshotAtAnUnknownTimeIsLeftAlone)
{
    TinyCase c;
    VtkExtraFields extra;
    const std::vector<scalar> v = {1, 2, 3};
    extra.addScalar("x", v);
    EXPECT_FALSE(addSnapshotFields(c.dir / "VTK", 0.5, c.cloud.origId(), extra));
    const std::vector<label> wrongIds = {1, 2, 3};
    EXPECT_THROW(addSnapshotFields(c.dir / "VTK", 0.001, wrongIds, extra), FatalError);
}

TEST(PostCase, NoTimeSelectedIsAnError)
{
    TinyCase c;
    EXPECT_THROW(PostCase(c.args({"-time", "5:6"}), "postTest"), FatalError);
}

TEST(PostTable, HeaderCommentAndValues)
{
    const std::string t = formatTable({"r [m]", "g"}, {{1e-6, 1.5}, {2e-6, std::nan("")}}, "rdf\nsecond line");
    EXPECT_EQ(t, "# rdf\n# second line\n#  r [m]  g\n1e-06 1.5\n2e-06 nan\n");
    EXPECT_THROW(formatTable({"a", "b"}, {{1.0}}), FatalError);
}

namespace
{

// The message of the FatalError that f throws ("" if none).
template<class F> std::string thrown(F&& f)
{
    try
    {
        f();
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "";
}

ParticleCloud threeSpheres()
{
    ParticleCloud c;
    c.addParticle(vector(5e-6, 5e-6, 5e-6), 2e-6, 0, 7);
    c.addParticle(vector(15e-6, 5e-6, 5e-6), 1e-6, 0, 3);
    c.addParticle(vector(5e-6, 15e-6, 5e-6), 2e-6, 0, 5);
    return c;
}

} // namespace

TEST(CheckCloud, NamesTheFileTheFieldAndTheParticle)
{
    const Box box(vector::Zero(), vector(20, 20, 20) * 1e-6);
    EXPECT_EQ(thrown([&] { checkCloud(threeSpheres(), box, "0.001"); }), "");
    const scalar nan = std::numeric_limits<scalar>::quiet_NaN(), inf = std::numeric_limits<scalar>::infinity();
    struct Bad
    {
        const char* field;
        std::function<void(ParticleCloud&)> spoil;
        const char* says;
    };
    const std::vector<Bad> bad{
        {"positions", [&](ParticleCloud& c) { c.position()[1].y() = nan; }, "not finite"},
        {"positions", [&](ParticleCloud& c) { c.position()[1].z() = inf; }, "not finite"},
        {"positions", [&](ParticleCloud& c) { c.position()[1].z() = 21e-6; }, "outside the wall box.zMax"},
        {"positions", [&](ParticleCloud& c) { c.position()[1].x() = -1e-7; }, "outside the wall box.xMin"},
        {"U", [&](ParticleCloud& c) { c.U()[1].x() = nan; }, "not finite"},
        {"omega", [&](ParticleCloud& c) { c.omega()[1].z() = -inf; }, "not finite"},
        {"d", [&](ParticleCloud& c) { c.radius()[1] = 0; }, "not > 0"},
        {"d", [&](ParticleCloud& c) { c.radius()[1] = -1e-6; }, "not > 0"},
        {"d", [&](ParticleCloud& c) { c.radius()[1] = nan; }, "not finite"},
        {"typeId", [&](ParticleCloud& c) { c.typeId()[1] = -2; }, "typeId -2"},
        {"origId", [&](ParticleCloud& c) { c.origId()[1] = 7; }, "also that of particle index 0"},
    };
    for (const Bad& b : bad)
    {
        ParticleCloud c = threeSpheres();
        b.spoil(c);
        const std::string m = thrown([&] { checkCloud(c, box, "case/0.001"); });
        EXPECT_NE(m.find(std::string("case/0.001/lagrangian/particles/") + b.field), std::string::npos) << m;
        EXPECT_NE(m.find(std::string("field ") + b.field), std::string::npos) << m;
        EXPECT_NE(m.find("particle index 1 (origId " + std::to_string(c.origId()[1]) + ")"), std::string::npos) << m;
        EXPECT_NE(m.find(b.says), std::string::npos) << m;
    }
    // A centre on the wall, or beyond it by rounding only, is accepted.
    ParticleCloud c = threeSpheres();
    c.position()[1].z() = 20e-6 * (1 + 1e-13);
    EXPECT_EQ(thrown([&] { checkCloud(c, box, "0"); }), "");
}

TEST(CheckCloud, PeriodicSidesAllowStraysWithinHalfAPeriod)
{
    const std::array<FaceType, 6> faces{FaceType::periodic, FaceType::periodic, FaceType::wall,
                                        FaceType::wall,     FaceType::wall,     FaceType::wall};
    const Box box(vector::Zero(), vector(20, 20, 20) * 1e-6, faces);
    ParticleCloud c = threeSpheres();
    c.position()[1].x() = 21e-6; // strayed 1 um past xMax, not yet wrapped: a solver state
    EXPECT_EQ(thrown([&] { checkCloud(c, box, "0"); }), "");
    c.position()[1].x() = 35e-6;
    const std::string m = thrown([&] { checkCloud(c, box, "0"); });
    EXPECT_NE(m.find("half a period outside the periodic max side"), std::string::npos) << m;
    c.position()[1].x() = 10e-6;
    c.position()[1].y() = 20.5e-6; // y is a wall axis
    EXPECT_NE(thrown([&] { checkCloud(c, box, "0"); }).find("box.yMax"), std::string::npos);
}

TEST(PostCase, RefusesACloudWithACentreOutsideTheBoxBeforeWritingAnything)
{
    // (The reader itself refuses nan and inf; checkCloud is what sees a centre outside.)
    TinyCase c;
    ParticleCloud bad = c.cloud;
    bad.position()[2].x() = 25e-6; // box 20 um
    writeLagrangianCloud(c.dir / "0.001", bad);
    const std::string m = thrown([&] { PostCase post(c.args(), "postTest"); });
    EXPECT_NE(m.find("0.001/lagrangian/particles/positions"), std::string::npos) << m;
    EXPECT_NE(m.find("origId 5"), std::string::npos) << m;
    EXPECT_NE(m.find("outside the wall box.xMax"), std::string::npos) << m;
    EXPECT_FALSE(fs::exists(c.dir / "postProcessing"));
    // Time 0 alone is fine.
    EXPECT_EQ(thrown([&] { PostCase post(c.args({"-time", "0"}), "postTest"); }), "");
}

TEST(PostOptions, RangesAndMessagesNameTheOption)
{
    const auto parsed = [](std::vector<std::string> argv) {
        argList a("postTest");
        a.addOption("n", "N", "a count");
        a.addOption("x", "X", "a length");
        a.parse(argv);
        return a;
    };
    EXPECT_EQ(integerOption(parsed({"-n", "150"}), "n", 1, 1000000, "number of shells"), 150);
    EXPECT_EQ(integerOption(parsed({"-n", "1e5"}), "n", 1, 1000000, "number of shells"), 100000);
    const auto nMessage = [&](const std::string& v) {
        return thrown([&] { integerOption(parsed({"-n", v}), "n", 1, 1000000, "number of shells"); });
    };
    EXPECT_NE(nMessage("1e12").find("-n 1e12 is too large"), std::string::npos) << nMessage("1e12");
    EXPECT_NE(nMessage("99999999999999999999999").find("too large"), std::string::npos);
    EXPECT_NE(nMessage("1e999").find("too large"), std::string::npos);
    EXPECT_NE(nMessage("0").find("-n 0 is too small: the number of shells is at least 1"), std::string::npos);
    EXPECT_NE(nMessage("-7").find("too small"), std::string::npos);
    EXPECT_NE(nMessage("2.5").find("expected an integer"), std::string::npos);
    EXPECT_NE(nMessage("abc").find("1 to 1000000"), std::string::npos);
    EXPECT_NE(nMessage("nan").find("expected an integer"), std::string::npos);
    const scalar inf = std::numeric_limits<scalar>::infinity();
    EXPECT_EQ(scalarOption(parsed({"-x", "1e-7"}), "x", 0, true, inf, "dr [m]"), 1e-7);
    const auto xMessage = [&](const std::string& v) {
        return thrown([&] { scalarOption(parsed({"-x", v}), "x", 0, true, inf, "dr [m]"); });
    };
    EXPECT_NE(xMessage("0").find("-x 0 is out of range"), std::string::npos) << xMessage("0");
    EXPECT_NE(xMessage("inf").find("finite"), std::string::npos);
    EXPECT_NE(xMessage("1e999").find("finite"), std::string::npos);
    EXPECT_NE(xMessage("nan").find("expected a number"), std::string::npos);
    EXPECT_NE(xMessage("ten").find("expected a number"), std::string::npos);
}
