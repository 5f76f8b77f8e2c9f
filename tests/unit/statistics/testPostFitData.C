// postFit's column selection: rows of several tables concatenated in order, -where keeps one
// value of another column, and a wrong column name names the file it is missing from and
// that file's valid columns.
#include "error.H"
#include "fileOps.H"
#include "postFitData.H"
#include "testCase.H"

#include <gtest/gtest.h>

#include <filesystem>

using namespace packFoam;

using packFoam::test::TemporaryCase;

TEST(PostFitData, ConcatenatesFilesAndSelectsRows)
{
    const TemporaryCase dCase("postFitData");
    const std::filesystem::path d = dCase.path();
    writeFileAtomic(d / "a.dat", "# p [-]  eps [uJ]  phi [-]\n0.7 0 0.60\n1.0 0 0.58\n0.7 10 0.59\n");
    writeFileAtomic(d / "b.dat", "# p eps phi\n0.7 0 0.61\n");
    FitDataRequest r;
    r.files = {(d / "a.dat").string(), (d / "b.dat").string()};
    r.x = "eps";
    r.y = "phi";
    parseWhere("p=0.7", r.whereColumn, r.whereValue);
    const FitData f = loadFitData(r);
    EXPECT_EQ(f.x, (std::vector<scalar>{0, 10, 0}));
    EXPECT_EQ(f.y, (std::vector<scalar>{0.60, 0.59, 0.61}));
    EXPECT_EQ(f.xUnit, "[uJ]");

    r.sigma = "phi_err";
    try
    {
        loadFitData(r);
        FAIL() << "no error for a missing sigma column";
    }
    catch (const FatalError& e)
    {
        const std::string m = e.what();
        EXPECT_NE(m.find("a.dat"), std::string::npos) << m;
        EXPECT_NE(m.find("p eps phi"), std::string::npos) << m;
    }
    std::string col;
    scalar v;
    EXPECT_THROW(parseWhere("p0.7", col, v), FatalError);
    EXPECT_THROW(parseWhere("p=abc", col, v), FatalError);
}

TEST(PostFitData, OutputThatIsAnInputIsRefused)
{
    namespace fs = std::filesystem;
    const TemporaryCase dCase("postFitData");
    const std::filesystem::path d = dCase.path();
    writeFileAtomic(d / "in.dat", "# x y\n1 2\n");
    fs::create_directories(d / "sub");
    const std::vector<std::string> in{(d / "in.dat").string()};
    const auto refused = [&](const fs::path& out) {
        try
        {
            checkOutputIsNotAnInput(out.string(), in);
        }
        catch (const FatalError& e)
        {
            EXPECT_NE(e.message().find("-output"), std::string::npos) << e.message();
            return true;
        }
        return false;
    };
    EXPECT_TRUE(refused(d / "in.dat"));                  // the same path
    EXPECT_TRUE(refused(d / "sub" / ".." / "in.dat"));   // another spelling
    fs::create_symlink(d / "in.dat", d / "link.dat");
    EXPECT_TRUE(refused(d / "link.dat"));                // a symlink to it
    fs::create_hard_link(d / "in.dat", d / "hard.dat");
    EXPECT_TRUE(refused(d / "hard.dat"));                // a hard link: same inode
    EXPECT_TRUE(refused(d / "sub"));                     // a directory
    EXPECT_FALSE(refused(d / "out.dat"));                // a new file
    writeFileAtomic(d / "other.dat", "# x y\n1 2\n");
    EXPECT_FALSE(refused(d / "other.dat"));              // an existing file that is no input
}
