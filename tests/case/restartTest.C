// Bitwise restart through the application: a dense pile run to t2 in one
// go (A) and run to t1, stopped, and restarted to t2 (B) leave byte-identical fields at t2:
// positions, U, omega, force, torque, contactHistory (and d, typeId, origId). The state at
// t1 has many open contacts, so the restart has to carry the tangential springs; a control
// run that restarts from t1 without its contactHistory must end elsewhere (the comparison
// is sensitive to a lost history). In the long variants (~2900 steps to t1) the neighbour
// list is rebuilt and the particles are re-sorted (every 150 steps) between t1 and t2, at
// steps that are not multiples of the interval counted from the restart.
#include "tutorialCase.H"
#include "contactHistory.H"

#include <gtest/gtest.h>

#include <map>

using namespace packFoam;
using namespace packFoam::casetest;

namespace
{

struct RestartParam
{
    const char* name;
    WriteFormat format;
    int threads;
    double t1; // the restart time; the runs end at 2 t1
};

void PrintTo(const RestartParam& p, std::ostream* os) { *os << p.name << ", t1 = " << p.t1 << " s"; }

class BitwiseRestart : public ::testing::TestWithParam<RestartParam>
{
};

// The pile under 100 g (so that its contacts persist: the random velocities lift a sphere
// by ~10 nm only), and controls: deltaT auto, writes every t1 (A writes t1 and t2), re-sort
// every 150 steps.
void makeCase(const TutorialCase& c, const RestartParam& p, double endTime, double t1)
{
    PileSpec spec;
    const vector hi = writePile(c.path(), spec, p.format);
    c.writeFile("constant/geometry", geometryText(hi));
    c.set("constant/g", "value", "(0 0 -1000)");
    c.set("system/controlDict", "endTime", num(endTime));
    c.set("system/controlDict", "writeInterval", num(t1));
    c.set("system/controlDict", "writeFormat", p.format == WriteFormat::binary ? "binary" : "ascii");
    c.set("system/controlDict", "resortInterval", "150");
    c.set("system/controlDict", "reportInterval", "100000; parallelThreshold 0; nThreads " + std::to_string(p.threads));
}

std::vector<std::string> fieldFiles(const fs::path& dir)
{
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// Every file below `dir` (relative path -> content).
std::map<std::string, std::string> treeFiles(const fs::path& dir)
{
    std::map<std::string, std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = readFile(e.path());
    return out;
}

std::string firstDifference(const std::string& a, const std::string& b)
{
    std::size_t i = 0;
    while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
    return "sizes " + std::to_string(a.size()) + " / " + std::to_string(b.size()) + ", first difference at byte "
        + std::to_string(i);
}

} // namespace

// Fact: A (0 -> t2) and B (0 -> t1, restart t1 -> t2) write byte-identical fields at t1 and
// at t2; the history at t1 is non-empty (particle and wall springs); dropping it changes t2.
TEST_P(BitwiseRestart, uninterruptedAndRestartedRunsWriteIdenticalFields)
{
    const RestartParam p = GetParam();
    // dt auto is ~1.7e-8 s here: t1 = 5e-5 s is ~2900 steps.
    const double t1 = p.t1, t2 = 2 * p.t1;

    TutorialCase a(std::string("restartA-") + p.name), b(std::string("restartB-") + p.name);
    makeCase(a, p, t2, t1);
    makeCase(b, p, t1, t1);

    const RunResult ra = a.run(PACKFOAM_EXE);
    ASSERT_EQ(ra.status, 0) << ra.output;
    const RunResult rb1 = b.run(PACKFOAM_EXE);
    ASSERT_EQ(rb1.status, 0) << rb1.output;

    const auto timesA = a.times();
    ASSERT_EQ(timesA.size(), 3u) << ra.output; // 0, t1, t2
    const std::string name1 = timesA[1].second, name2 = timesA[2].second;
    EXPECT_DOUBLE_EQ(timesA[1].first, t1);
    EXPECT_DOUBLE_EQ(timesA[2].first, t2);
    ASSERT_TRUE(fs::exists(b.path(name1))) << rb1.output;

    // The state at t1 carries contact history: many particle-particle and wall springs.
    const ContactHistory history = readContactHistory(contactHistoryFile(b.path(name1), "particles"));
    long pairs = 0, walls = 0, loaded = 0;
    for (const auto& h : history)
    {
        (h.isWall() ? walls : pairs) += 1;
        if (h.deltaT.norm() > 0) ++loaded;
    }
    EXPECT_GT(pairs, 50) << "too few open contacts at t1 for a meaningful restart test";
    EXPECT_GT(walls, 10);
    EXPECT_GT(loaded, 50) << "the tangential springs at t1 should be loaded";

    // A control: restart from t1 without its contact history (made before B restarts).
    TutorialCase c(std::string("restartC-") + p.name);
    fs::remove_all(c.path());
    fs::copy(b.path(), c.path(), fs::copy_options::recursive);
    // (force and torque too: without them the directory is an initial state, which may lack a
    // history; a restart directory lacking only its history is refused)
    fs::remove(contactHistoryFile(c.path(name1), "particles"));
    fs::remove(lagrangianDir(c.path(name1), "particles") / "force");
    fs::remove(lagrangianDir(c.path(name1), "particles") / "torque");
    c.set("system/controlDict", "endTime", num(t2));

    b.set("system/controlDict", "endTime", num(t2));
    const RunResult rb2 = b.run(PACKFOAM_EXE);
    ASSERT_EQ(rb2.status, 0) << rb2.output;
    ASSERT_TRUE(fs::exists(b.path(name2))) << rb2.output;

    for (const std::string& t : {name1, name2})
    {
        const fs::path la = lagrangianDir(a.path(t), "particles"), lb = lagrangianDir(b.path(t), "particles");
        const std::vector<std::string> files = fieldFiles(la);
        EXPECT_EQ(files, fieldFiles(lb)) << "time " << t;
        for (const char* required : {"positions", "U", "omega", "force", "torque", "contactHistory", "d", "origId"})
            EXPECT_TRUE(std::find(files.begin(), files.end(), required) != files.end()) << required << " at " << t;
        for (const std::string& f : files)
        {
            const std::string fa = readFile(la / f), fb = readFile(lb / f);
            EXPECT_TRUE(fa == fb) << "time " << t << ", field " << f << " differs between the uninterrupted and "
                                  << "the restarted run: " << firstDifference(fa, fb);
        }
    }
    // The whole time directories, uniform/ included (time value, index, precision, the
    // guard's baseline), are the same.
    for (const std::string& t : {name1, name2})
    {
        const auto fa = treeFiles(a.path(t)), fb = treeFiles(b.path(t));
        ASSERT_EQ(fa.size(), fb.size()) << "time " << t;
        for (const auto& [rel, text] : fa)
        {
            ASSERT_TRUE(fb.count(rel)) << rel << " missing from the restarted run at " << t;
            EXPECT_TRUE(text == fb.at(rel)) << "time " << t << ": " << rel << " differs: " << firstDifference(text, fb.at(rel));
        }
    }
    // And the particles moved between t1 and t2 (the comparison is not of a frozen state).
    EXPECT_NE(readFile(lagrangianDir(a.path(name1), "particles") / "positions"),
              readFile(lagrangianDir(a.path(name2), "particles") / "positions"));

    // The control ends elsewhere: the comparison above sees a lost history.
    const RunResult rc = c.run(PACKFOAM_EXE);
    ASSERT_EQ(rc.status, 0) << rc.output;
    ASSERT_TRUE(fs::exists(c.path(name2))) << rc.output;
    EXPECT_NE(readFile(lagrangianDir(a.path(name2), "particles") / "positions"),
              readFile(lagrangianDir(c.path(name2), "particles") / "positions"))
        << "restarting without contact history gave the same positions: the test cannot see history";
}

INSTANTIATE_TEST_SUITE_P(Case, BitwiseRestart,
                         ::testing::Values(RestartParam{"binary", WriteFormat::binary, 1, 5e-5},
                                           RestartParam{"ascii", WriteFormat::ascii, 1, 5e-5},
                                           // short: 2 threads on a loaded 2-core machine are slow
                                           RestartParam{"binary2threads", WriteFormat::binary, 2, 1e-6}),
                         [](const ::testing::TestParamInfo<RestartParam>& i) { return std::string(i.param.name); });

// Fact: with writeControl timeStep and an odd interval the time names are long (up to 17
// digits, the run raises the precision to keep consecutive names apart); a run stopped at one
// of its write times and restarted writes every later time under the same name with the same
// files, uniform/time included, as the uninterrupted run (the restart reads the exact time
// value, index and precision from uniform/time, not from the rounded directory name).
TEST(BitwiseRestartNames, timeStepWritesKeepTheirNamesAndFiles)
{
    const RestartParam p{"names", WriteFormat::binary, 1, 1.0};
    TutorialCase a("restartNamesA"), b("restartNamesB");
    for (const TutorialCase* c : {&a, &b})
    {
        makeCase(*c, p, 6e-5, 1);
        c->set("system/controlDict", "writeControl", "timeStep");
        c->set("system/controlDict", "writeInterval", "1237");
        c->set("system/controlDict", "timePrecision", "4");
    }
    const RunResult ra = a.run(PACKFOAM_EXE);
    ASSERT_EQ(ra.status, 0) << ra.output;
    const auto timesA = a.times();
    ASSERT_GE(timesA.size(), 4u) << ra.output;
    const std::string stopAt = timesA[1].second;
    b.set("system/controlDict", "endTime", stopAt);
    const RunResult rb1 = b.run(PACKFOAM_EXE);
    ASSERT_EQ(rb1.status, 0) << rb1.output;
    ASSERT_TRUE(fs::exists(b.path(stopAt))) << "the first part should end on A's write time " << stopAt << "\n" << rb1.output;
    b.set("system/controlDict", "endTime", "6e-5");
    const RunResult rb2 = b.run(PACKFOAM_EXE);
    ASSERT_EQ(rb2.status, 0) << rb2.output;

    int compared = 0;
    for (const auto& [value, name] : timesA)
    {
        if (value < timesA[1].first) continue;
        ASSERT_TRUE(fs::exists(b.path(name))) << "the restarted run has no time " << name << "; it has:\n"
                                              << [&] { std::string l; for (const auto& t : b.times()) l += t.second + " "; return l; }();
        const auto fa = treeFiles(a.path(name)), fb = treeFiles(b.path(name));
        EXPECT_EQ(fa.size(), fb.size()) << name;
        for (const auto& [rel, text] : fa)
        {
            ASSERT_TRUE(fb.count(rel)) << rel << " missing at " << name;
            EXPECT_TRUE(text == fb.at(rel)) << "time " << name << ": " << rel << " differs: " << firstDifference(text, fb.at(rel));
        }
        ++compared;
    }
    EXPECT_GE(compared, 3);
}
