// Time names, time-directory listing and -time selection.
#include "testCase.H"

#include "argList.H"
#include "error.H"
#include "timeNames.H"

#include <gtest/gtest.h>

#include <set>

using namespace packFoam;
using packFoam::test::TemporaryCase;
namespace fs = std::filesystem;

namespace
{
std::vector<std::string> names(const std::vector<TimeDir>& t)
{
    std::vector<std::string> n;
    for (const auto& x : t) n.push_back(x.name);
    return n;
}
} // namespace

// Fact: time names follow OpenFOAM's general (%g) format at the given precision.
TEST(TimeName, GeneralFormatLikeOpenFOAM)
{
    EXPECT_EQ(timeName(0.0), "0");
    EXPECT_EQ(timeName(-0.0), "0");
    EXPECT_EQ(timeName(0.001), "0.001");
    EXPECT_EQ(timeName(1e-5), "1e-05");
    EXPECT_EQ(timeName(0.1 + 0.2), "0.3");
    EXPECT_EQ(timeName(12.5), "12.5");
    EXPECT_EQ(timeName(1.0000001e-3, 6), "0.001");
    EXPECT_EQ(timeName(0.5, 6, TimeFormat::fixed), "0.500000");
}

// Fact: a time a 1e-9 s step away from 1e-3 s needs more than 6 digits, and the
// precision found names it so that it reads back within a small fraction of the step.
TEST(TimeName, PrecisionRaisedForNanosecondSteps)
{
    const scalar dt = 1e-9;
    const scalar t = 1.000000001e-3; // the brief's example
    const int p = requiredTimePrecision(t, dt, 6);
    EXPECT_GT(p, 6);
    EXPECT_NE(timeName(t, p), "0.001");
    scalar back = 0;
    ASSERT_TRUE(parseTimeName(timeName(t, p), back));
    EXPECT_LE(std::abs(back - t), 1e-4 * dt);

    // A time that 6 digits already name exactly keeps 6.
    EXPECT_EQ(requiredTimePrecision(0.002, dt, 6), 6);
}

// Fact: over many consecutive 1e-9 s steps the names at the required precision are all
// different (unique time directories).
TEST(TimeName, UniqueAtNanosecondSteps)
{
    const scalar dt = 1e-9;
    std::set<std::string> seen;
    int precision = 6;
    for (int k = 0; k < 3000; ++k)
    {
        const scalar t = 1e-3 + k * dt;
        precision = requiredTimePrecision(t, dt, precision);
        EXPECT_TRUE(seen.insert(timeName(t, precision)).second) << "duplicate name at k=" << k;
    }
    EXPECT_GE(precision, 7);
}

// Fact: only sub-directories whose names are whole numbers are time directories, sorted
// by value, not by spelling; constant, system, 0.orig, hidden (staging) dirs and plain
// files are not.
TEST(TimeDirectories, ListsAndSortsNumerically)
{
    TemporaryCase c("timeNames");
    c.mkdir("system");
    for (const char* d : {"0", "0.5", "1e-05", "10", "2", "constant", "0.orig", ".0.1.writing-12",
                          ".hidden", "abc", "1.5e"})
        c.mkdir(d);
    c.writeFile("3", "a file, not a directory");
    const auto t = timeDirectories(c.path());
    EXPECT_EQ(names(t), (std::vector<std::string>{"0", "1e-05", "0.5", "2", "10"}));
    EXPECT_DOUBLE_EQ(t[1].value, 1e-5);
}

class TimeSelection : public ::testing::Test
{
protected:
    std::vector<TimeDir> times{{"0", 0}, {"0.01", 0.01}, {"0.02", 0.02}, {"0.03", 0.03}, {"0.1", 0.1}};
    std::vector<std::string> sel(const std::string& ranges, bool latest = false, bool noZero = false)
    {
        TimeRanges r;
        if (!ranges.empty()) r = TimeRanges::parse(ranges);
        return names(selectTimes(times, r, latest, noZero));
    }
};

// Fact: each OpenFOAM -time form selects the documented subset.
TEST_F(TimeSelection, RangesLikeOpenFOAM)
{
    using V = std::vector<std::string>;
    EXPECT_EQ(sel("0.01"), V({"0.01"}));
    EXPECT_EQ(sel("0:0.02"), V({"0", "0.01", "0.02"}));
    EXPECT_EQ(sel(":0.01"), V({"0", "0.01"}));
    EXPECT_EQ(sel("0.02:"), V({"0.02", "0.03", "0.1"}));
    EXPECT_EQ(sel("0.01,0.1"), V({"0.01", "0.1"}));
    EXPECT_EQ(sel("0.03:, 0"), V({"0", "0.03", "0.1"}));
    // A single value that is no time selects the nearest one (OpenFOAM).
    EXPECT_EQ(sel("0.011"), V({"0.01"}));
    EXPECT_EQ(sel(""), V({"0", "0.01", "0.02", "0.03", "0.1"}));
}

// Fact: -latestTime picks only the latest; -noZero drops time 0 from any selection.
TEST_F(TimeSelection, LatestTimeAndNoZero)
{
    using V = std::vector<std::string>;
    EXPECT_EQ(sel("", true), V({"0.1"}));
    EXPECT_EQ(sel("0:0.01", true), V({"0.1"}));
    EXPECT_EQ(sel("", false, true), V({"0.01", "0.02", "0.03", "0.1"}));
    EXPECT_EQ(sel(":0.01", false, true), V({"0.01"}));
    EXPECT_TRUE(names(selectTimes({}, TimeRanges(), true, false)).empty());
}

// Fact: malformed -time arguments are errors naming the argument.
TEST_F(TimeSelection, MalformedRangesAreErrors)
{
    for (const char* bad : {"a", "0.1:x", ":", "0:1:2", "0.2:0.1", ","})
    {
        try
        {
            TimeRanges::parse(bad);
            ADD_FAILURE() << "no error for -time '" << bad << "'";
        }
        catch (const FatalError& e)
        {
            EXPECT_NE(std::string(e.what()).find("-time"), std::string::npos) << e.what();
        }
    }
}

// Fact: selectTimes(args) applies -time/-latestTime/-noZero to the case given by -case.
TEST(TimeSelectionArgs, FromCommandLine)
{
    TemporaryCase c("timeNames");
    c.mkdir("system");
    for (const char* d : {"0", "0.5", "1"}) c.mkdir(d);
    argList args("tool");
    args.parse({"-case", c.path().string(), "-time", "0.5:", "-noZero"});
    EXPECT_EQ(names(selectTimes(args)), (std::vector<std::string>{"0.5", "1"}));
    args.parse({"-case", c.path().string(), "-latestTime"});
    EXPECT_EQ(names(selectTimes(args)), (std::vector<std::string>{"1"}));
}
