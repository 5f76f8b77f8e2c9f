// VTK output read back with VTK's own readers (vtkXMLPolyDataReader, vtkXMLDataParser).
#include "vtkCloudWriter.H"
#include "error.H"
#include "testCase.H"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <Eigen/Geometry>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>

using namespace packFoam;
using packFoam::test::TemporaryCase;
namespace fs = std::filesystem;

namespace
{


ParticleCloud makeCloud(std::size_t n)
{
    ParticleCloud c;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    for (std::size_t i = 0; i < n; ++i)
        c.addParticle(vector(u(rng), u(rng), u(rng)) * 1e-4, (i % 3 ? 2e-6 : 4e-6) * (1 + u(rng) / 3),
                      std::int32_t(i % 3 == 0), label(5000000000LL + i), vector(u(rng), -u(rng), 0.1),
                      vector(0, 1.0 / 3.0, u(rng)));
    return c;
}

std::size_t countHidden(const fs::path& dir)
{
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string()[0] == '.') ++n;
    return n;
}

} // namespace

// Fact: VTK's own reader sees N points at the centres, N cells all of type VTK_VERTEX, and
// point arrays radius, d = 2 radius, U, omega, typeId, origId (64-bit) and an extra field,
// with the values written (exactly: the arrays are written as binary doubles).
TEST(VtkCloudWriter, vtpReadsBackWithVtk)
{
    const std::size_t n = 257;
    const ParticleCloud c = makeCloud(n);
    std::vector<scalar> coordination(n);
    std::vector<vector> force(n);
    for (std::size_t i = 0; i < n; ++i) { coordination[i] = double(i % 7); force[i] = vector(i, -1.5 * i, 1e-9); }
    VtkExtraFields extra;
    extra.addScalar("coordination", coordination);
    extra.addVector("force", force);

    const TemporaryCase dirCase("vtp");
    const fs::path dir = dirCase.path();
    writeCloudVtp(dir / "particles_0.vtp", c, extra);
    EXPECT_EQ(countHidden(dir), 0u); // the temporary was renamed
    {
        // binary appended (raw, not base64), compressed, 64-bit headers
        std::ifstream is(dir / "particles_0.vtp", std::ios::binary);
        std::string head(8000, '\0');
        is.read(head.data(), std::streamsize(head.size()));
        EXPECT_NE(head.find("type=\"PolyData\""), std::string::npos);
        EXPECT_NE(head.find("compressor=\"vtkLZ4DataCompressor\""), std::string::npos);
        EXPECT_NE(head.find("header_type=\"UInt64\""), std::string::npos);
        EXPECT_NE(head.find("<AppendedData encoding=\"raw\">"), std::string::npos);
    }

    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((dir / "particles_0.vtp").c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    ASSERT_EQ(poly->GetNumberOfPoints(), vtkIdType(n));
    ASSERT_EQ(poly->GetNumberOfVerts(), vtkIdType(n));
    ASSERT_EQ(poly->GetNumberOfCells(), vtkIdType(n));
    for (vtkIdType i = 0; i < vtkIdType(n); ++i)
    {
        ASSERT_EQ(poly->GetCellType(i), VTK_VERTEX);
        vtkIdType npts;
        const vtkIdType* pts;
        poly->GetCellPoints(i, npts, pts);
        ASSERT_EQ(npts, 1);
        EXPECT_EQ(pts[0], i);
    }
    vtkPointData* pd = poly->GetPointData();
    for (const char* name : {"radius", "d", "U", "omega", "typeId", "origId", "coordination", "force"})
        ASSERT_NE(pd->GetArray(name), nullptr) << name;
    EXPECT_EQ(pd->GetArray("U")->GetNumberOfComponents(), 3);
    EXPECT_EQ(pd->GetArray("origId")->GetDataTypeSize(), 8);
    for (std::size_t i = 0; i < n; ++i)
    {
        double x[3];
        poly->GetPoint(vtkIdType(i), x);
        EXPECT_EQ(vector(x[0], x[1], x[2]), c.position()[i]);
        EXPECT_EQ(pd->GetArray("radius")->GetTuple1(vtkIdType(i)), c.radius()[i]);
        EXPECT_EQ(pd->GetArray("d")->GetTuple1(vtkIdType(i)), 2 * c.radius()[i]);
        const double* u = pd->GetArray("U")->GetTuple3(vtkIdType(i));
        EXPECT_EQ(vector(u[0], u[1], u[2]), c.U()[i]);
        const double* w = pd->GetArray("omega")->GetTuple3(vtkIdType(i));
        EXPECT_EQ(vector(w[0], w[1], w[2]), c.omega()[i]);
        EXPECT_EQ(pd->GetArray("typeId")->GetTuple1(vtkIdType(i)), c.typeId()[i]);
        EXPECT_EQ(label(pd->GetArray("origId")->GetTuple1(vtkIdType(i))), c.origId()[i]);
        EXPECT_EQ(pd->GetArray("coordination")->GetTuple1(vtkIdType(i)), coordination[i]);
        const double* f = pd->GetArray("force")->GetTuple3(vtkIdType(i));
        EXPECT_EQ(vector(f[0], f[1], f[2]), force[i]);
    }
    // A wrongly sized extra field is refused.
    std::vector<scalar> shortField(n - 1);
    VtkExtraFields bad;
    bad.addScalar("short", shortField);
    EXPECT_THROW(writeCloudVtp(dir / "bad.vtp", c, bad), FatalError);
}

// Fact: the .pvd is a VTK Collection that VTK's XML parser reads, with strictly increasing
// timesteps naming files that exist; a step at an existing time replaces it; a step before
// the last drops the later ones; a new series object (a restarted run) continues it.
TEST(VtkCloudSeries, pvdIsValidIncreasingAndRestartable)
{
    const TemporaryCase dirCase("pvd");
    const fs::path dir = dirCase.path() / "VTK";
    const ParticleCloud c = makeCloud(10);
    {
        VtkCloudSeries s(dir);
        s.write(0.0, c);
        s.write(1e-3, c);
        s.write(2e-3, c);
        s.write(1e-3, c); // replace
        EXPECT_EQ(s.steps().size(), 3u);
    }
    auto parse = [&](std::vector<double>& times, std::vector<std::string>& files)
    {
        vtkNew<vtkXMLDataParser> parser;
        parser->SetFileName((dir / "particles.pvd").c_str());
        ASSERT_EQ(parser->Parse(), 1);
        vtkXMLDataElement* root = parser->GetRootElement();
        ASSERT_STREQ(root->GetName(), "VTKFile");
        ASSERT_STREQ(root->GetAttribute("type"), "Collection");
        vtkXMLDataElement* coll = root->FindNestedElementWithName("Collection");
        ASSERT_NE(coll, nullptr);
        times.clear();
        files.clear();
        for (int i = 0; i < coll->GetNumberOfNestedElements(); ++i)
        {
            vtkXMLDataElement* e = coll->GetNestedElement(i);
            ASSERT_STREQ(e->GetName(), "DataSet");
            times.push_back(std::stod(e->GetAttribute("timestep")));
            files.push_back(e->GetAttribute("file"));
        }
    };
    std::vector<double> times;
    std::vector<std::string> files;
    parse(times, files);
    ASSERT_EQ(times, (std::vector<double>{0.0, 1e-3, 2e-3}));
    EXPECT_EQ(files, (std::vector<std::string>{"particles_0.vtp", "particles_1.vtp", "particles_2.vtp"}));
    for (const auto& f : files) EXPECT_TRUE(fs::exists(dir / f)) << f;

    {
        VtkCloudSeries s(dir); // restart: reads the .pvd back
        ASSERT_EQ(s.steps().size(), 3u);
        s.write(3e-3, c);
        s.write(2.5e-3, c); // before the last: drops 3e-3
    }
    parse(times, files);
    ASSERT_EQ(times, (std::vector<double>{0.0, 1e-3, 2e-3, 2.5e-3}));
    for (std::size_t i = 1; i < times.size(); ++i) EXPECT_LT(times[i - 1], times[i]);
    EXPECT_EQ(files.back(), "particles_3.vtp");
    {
        VtkCloudSeries s(dir);
        const std::vector<VtkSeriesStep> dropped = s.truncateAfter(1e-3);
        EXPECT_EQ(s.steps().size(), 2u);
        // The steps dropped are returned (the solver names them in its restart warning).
        ASSERT_EQ(dropped.size(), 2u);
        EXPECT_EQ(dropped[0].time, 2e-3);
        EXPECT_EQ(dropped[1].time, 2.5e-3);
        EXPECT_EQ(dropped[1].file, "particles_3.vtp");
        EXPECT_TRUE(s.truncateAfter(1e-3).empty());
    }
    parse(times, files);
    EXPECT_EQ(times.size(), 2u);
    EXPECT_EQ(readPvd(dir / "particles.pvd").size(), 2u);
    EXPECT_EQ(countHidden(dir), 0u);
}

// Fact: the walls file is a closed box of 6 quads over 8 corner points, each quad's
// normal pointing out of the box, with a `patch` cell array 0..5.
TEST(VtkCloudWriter, wallsBoxReadsBack)
{
    const TemporaryCase dirCase("walls");
    const fs::path dir = dirCase.path();
    const vector lo(0, 0, 0), hi(1.6e-4, 1.6e-4, 2e-4);
    writeBoxVtp(dir / "walls.vtp", lo, hi);
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((dir / "walls.vtp").c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    ASSERT_EQ(poly->GetNumberOfPoints(), 8);
    ASSERT_EQ(poly->GetNumberOfPolys(), 6);
    const vector centre = 0.5 * (lo + hi);
    vector sum = vector::Zero();
    for (vtkIdType c = 0; c < 6; ++c)
    {
        vtkIdType npts;
        const vtkIdType* pts;
        poly->GetCellPoints(c, npts, pts);
        ASSERT_EQ(npts, 4);
        vector p[4];
        for (int k = 0; k < 4; ++k)
        {
            double x[3];
            poly->GetPoint(pts[k], x);
            p[k] = vector(x[0], x[1], x[2]);
        }
        const vector area = 0.5 * (p[2] - p[0]).cross(p[3] - p[1]);
        EXPECT_GT(area.dot(0.25 * (p[0] + p[1] + p[2] + p[3]) - centre), 0);
        sum += area;
    }
    EXPECT_LT(sum.norm(), 1e-20);
    ASSERT_NE(poly->GetCellData()->GetArray("patch"), nullptr);
    EXPECT_EQ(poly->GetCellData()->GetArray("patch")->GetTuple1(5), 5);
}
