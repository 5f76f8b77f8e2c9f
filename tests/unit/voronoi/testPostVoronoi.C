// postVoronoi's recipe on a tiny case: a simple cubic lattice of touching spheres (cells a^3,
// local phi = pi / 6 exactly) plus one small sphere inside a lattice sphere (hidden: it must be
// named, with the sphere covering it, and the lattice cells stay a^3); the written fields and
// tables read back. And system/postVoronoiDict: bad entries are refused with file, line and
// keyword; a misspelt one is reported unread.
#include "postVoronoiCase.H"

#include "dictionary.H"
#include "error.H"
#include "fileOps.H"
#include "lagrangianIO.H"
#include "testCase.H"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace packFoam;
namespace fs = std::filesystem;

namespace
{

const scalar um = 1e-6;

struct LatticeCase
{
    test::TemporaryCase tmp{"postVoronoi"};
    fs::path dir = tmp.path();
    ParticleCloud cloud;
    const scalar a = 4 * um;
    static constexpr int n = 5;

    explicit LatticeCase(const std::string& dict = "")
    {
        fs::create_directories(dir / "constant");
        fs::create_directories(dir / "system");
        writeFileAtomic(dir / "constant" / "geometry", "min (0 0 0) [um]; max (20 20 20) [um];\n");
        writeFileAtomic(dir / "constant" / "g", "value (0 0 -9.81);\n");
        if (!dict.empty()) writeFileAtomic(dir / "system" / "postVoronoiDict", dict);
        cloud.speciesNames() = {"large", "small"};
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                for (int k = 0; k < n; ++k)
                    cloud.addParticle((vector(i, j, k) + vector(0.5, 0.5, 0.5)) * a, 0.5 * a, (i + j + k) % 2,
                                      label(1000 + cloud.size()));
        // Inside sphere 62 (the centre one, at (10 10 10) um): hidden.
        cloud.addParticle(vector(10.3, 10, 10) * um, 0.4 * um, 1, 7);
        writeLagrangianCloud(dir / "0.001", cloud);
    }

    argList args() const
    {
        argList a("postVoronoi");
        a.parse(std::vector<std::string>{"-case", dir.string()});
        return a;
    }
};

std::vector<std::vector<double>> readRows(const fs::path& file)
{
    std::ifstream is(file);
    std::vector<std::vector<double>> rows;
    for (std::string line; std::getline(is, line);)
    {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ls(line);
        std::vector<double> row;
        for (std::string w; ls >> w;) row.push_back(w == "nan" ? NAN : std::stod(w));
        rows.push_back(row);
    }
    return rows;
}

} // namespace

TEST(PostVoronoi, LatticeCaseWritesCellsLocalPhiAndHiddenSpheres)
{
    // Fixed bulk region: the inner 3^3 block of lattice centres.
    LatticeCase c("region { min (4.5 4.5 4.5) [um]; max (15.5 15.5 15.5) [um]; }\nnBins 20;\n");
    const argList args = c.args();
    PostCase post(args, "postVoronoi");
    const PostVoronoiSettings s = readPostVoronoiDict(post.settings());
    EXPECT_EQ(post.settings().warnUnread(), 0);
    std::ostringstream log;
    const PostVoronoiResult r = postVoronoiTime(post, post.times()[0], s, vector(0, 0, -9.81), log);

    ASSERT_EQ(r.hiddenIds.size(), 1u);
    EXPECT_EQ(r.hiddenIds[0], 7);
    EXPECT_EQ(r.hiddenByIds[0], 1062);
    EXPECT_NEAR(r.totalVolume / (8000 * um * um * um), 1, 1e-9);

    const fs::path fields = c.dir / "0.001" / "lagrangian" / "particles";
    const std::vector<scalar> V = readScalarField(fields / "voronoiVolume", long(c.cloud.size()));
    const std::vector<scalar> phi = readScalarField(fields / "localPhi", long(c.cloud.size()));
    for (std::size_t i = 0; i + 1 < c.cloud.size(); ++i)
    {
        EXPECT_NEAR(V[i] / (c.a * c.a * c.a), 1, 1e-8) << i;
        EXPECT_NEAR(phi[i], pi / 6, 1e-8) << i;
    }
    EXPECT_EQ(V.back(), 0);

    const fs::path out = c.dir / "postProcessing" / "postVoronoi" / "0.001";
    const auto summary = readRows(out / "summary.dat");
    ASSERT_EQ(summary.size(), 3u); // large, small, all
    EXPECT_EQ(summary[2][0], -1);
    EXPECT_EQ(summary[2][1], 27);  // the inner block
    EXPECT_EQ(summary[2][2], 1);   // the hidden one is in it
    EXPECT_NEAR(summary[2][3], pi / 6, 1e-8);
    EXPECT_NEAR(summary[2][7], pi / 6, 1e-8);
    EXPECT_EQ(summary[0][1] + summary[1][1], 27);
    const auto histogram = readRows(out / "histogram.dat");
    ASSERT_EQ(histogram.size(), 20u);
    const std::size_t bin = std::size_t(pi / 6 * 20);
    EXPECT_EQ(histogram[bin][3 + 2 * 2], 27); // count_all
    const auto hidden = readRows(out / "hidden.dat");
    ASSERT_EQ(hidden.size(), 1u);
    EXPECT_EQ(hidden[0][0], 7);
    EXPECT_EQ(hidden[0][1], 1062);
}

TEST(PostVoronoi, BadSettingsNameFileLineAndKeyword)
{
    const auto refused = [](const std::string& text, const std::string& keyword, int line) {
        const Dictionary d = Dictionary::parse(text, "system/postVoronoiDict");
        try
        {
            readPostVoronoiDict(d);
        }
        catch (const FatalIOError& e)
        {
            EXPECT_EQ(e.keyword(), keyword) << text;
            EXPECT_EQ(e.line(), line) << text;
            EXPECT_NE(std::string(e.what()).find("system/postVoronoiDict"), std::string::npos) << e.what();
            return;
        }
        ADD_FAILURE() << "accepted: " << text;
    };
    refused("nBins 0;\n", "nBins", 1);
    refused("\nnBins 2.5;\n", "nBins", 2);
    refused("phiRange (0.8 0.2);\n", "phiRange", 1);
    refused("phiRange (0 0.5 1);\n", "phiRange", 1);
    refused("\n\nimageDistance -1 [um];\n", "imageDistance", 3);
    refused("imageDistance 3 [s];\n", "imageDistance", 1);
    refused("maxIterations 0;\n", "maxIterations", 1);
    refused("writeFields maybe;\n", "writeFields", 1);
    refused("wallOffset -2 [um];\n", "wallOffset", 1);

    const Dictionary typo = Dictionary::parse("nBin 20;\n", "system/postVoronoiDict");
    const PostVoronoiSettings s = readPostVoronoiDict(typo);
    EXPECT_EQ(s.histogram.nBins, 50);
    EXPECT_EQ(typo.warnUnread(), 1);
}
