// Time: controlDict reading, write control, purgeWrite, start time, dry run, staging.
#include "testCase.H"

#include "Time.H"
#include "error.H"
#include "messageStream.H"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sys/wait.h>

using namespace packFoam;
using packFoam::test::TemporaryCase;
namespace fs = std::filesystem;

namespace
{

const char* header = R"(FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      controlDict;
}
)";

std::string controlDict(const std::string& body) { return std::string(header) + body; }

TimeOptions quietOptions()
{
    TimeOptions o;
    o.sync = false;
    return o;
}

// Run to the end; the time names of the steps that were write times.
std::vector<std::string> writeTimes(Time& t, bool write = false)
{
    std::vector<std::string> w;
    while (t.loop())
    {
        if (!t.writeTime()) continue;
        w.push_back(t.timeName());
        if (write) t.writeTimeDir([](const fs::path& d) { std::ofstream(d / "data") << "x\n"; });
    }
    return w;
}

std::string fatalText(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const FatalIOError& e)
    {
        return std::string(e.what()) + "@line=" + std::to_string(e.line());
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "";
}

struct QuietInfo
{
    QuietInfo() { setInfoQuiet(true); }
    ~QuietInfo() { setInfoQuiet(false); }
};

// A case with system/, and system/controlDict when the text is given.
TemporaryCase timeCase(const std::string& controlDictText = "")
{
    TemporaryCase c("time");
    c.mkdir("system");
    if (!controlDictText.empty()) c.writeFile("system/controlDict", controlDictText);
    return c;
}

} // namespace

// Fact: every controlDict key is read with its default when absent.
TEST(Time, ReadsControlDictWithDefaults)
{
    QuietInfo q;
    TemporaryCase c = timeCase(controlDict("endTime 0.01;\ndeltaT 1e-5;\nwriteInterval 10;\n"));
    Time t(c.path(), quietOptions());
    EXPECT_EQ(t.startFrom(), Time::StartFrom::latestTime);
    EXPECT_EQ(t.startTime(), 0);
    EXPECT_DOUBLE_EQ(t.endTime(), 0.01);
    EXPECT_DOUBLE_EQ(t.deltaT(), 1e-5);
    EXPECT_FALSE(t.deltaTIsAuto());
    EXPECT_EQ(t.writeControl(), Time::WriteControl::timeStep);
    EXPECT_EQ(t.purgeWrite(), 0);
    EXPECT_EQ(t.writeFormat(), Time::WriteFormat::ascii);
    EXPECT_EQ(t.writePrecision(), 6);
    EXPECT_EQ(t.timePrecision(), 6);
    EXPECT_EQ(t.startTimeName(), "0");
}

// Fact: unit annotations on times are converted to seconds.
TEST(Time, TimesAcceptUnits)
{
    QuietInfo q;
    TemporaryCase c = timeCase(controlDict("endTime 2 [ms];\ndeltaT 5 [ns];\nwriteControl runTime;\n"
                           "writeInterval 0.5 [ms];\nwriteFormat binary;\n"));
    Time t(c.path(), quietOptions());
    EXPECT_NEAR(t.endTime(), 2e-3, 1e-18);
    EXPECT_NEAR(t.deltaT(), 5e-9, 1e-22);
    EXPECT_NEAR(t.writeInterval(), 5e-4, 1e-18);
    EXPECT_EQ(t.writeFormat(), Time::WriteFormat::binary);
}

// Fact: a bad word in controlDict is a FatalIOError at its line listing the valid choices.
TEST(Time, BadWordListsChoicesWithLine)
{
    QuietInfo q;
    // header is 7 lines; writeControl is on line 11.
    TemporaryCase c = timeCase(controlDict("endTime 0.01;\ndeltaT 1e-5;\nwriteInterval 10;\nwriteControl timestep;\n"));
    const std::string msg = fatalText([&] { Time t(c.path(), quietOptions()); });
    EXPECT_NE(msg.find("@line=11"), std::string::npos) << msg;
    EXPECT_NE(msg.find("writeControl"), std::string::npos) << msg;
    for (const char* choice : {"timeStep", "runTime", "adjustableRunTime", "clockTime"})
        EXPECT_NE(msg.find(choice), std::string::npos) << msg;

    TemporaryCase d = timeCase(controlDict("endTime 0.01;\ndeltaT 1e-5;\nwriteInterval 10;\nstartFrom last;\n"));
    const std::string m2 = fatalText([&] { Time t(d.path(), quietOptions()); });
    EXPECT_NE(m2.find("@line=11"), std::string::npos) << m2;
    EXPECT_NE(m2.find("latestTime"), std::string::npos) << m2;
}

// Fact: missing endTime, a zero deltaT and a fractional timeStep interval are errors.
TEST(Time, InvalidControlsAreErrors)
{
    QuietInfo q;
    TemporaryCase a = timeCase(controlDict("deltaT 1e-5;\nwriteInterval 10;\n"));
    EXPECT_NE(fatalText([&] { Time t(a.path(), quietOptions()); }).find("endTime"), std::string::npos);
    TemporaryCase b = timeCase(controlDict("endTime 1;\ndeltaT 0;\nwriteInterval 10;\n"));
    EXPECT_NE(fatalText([&] { Time t(b.path(), quietOptions()); }).find("deltaT"), std::string::npos);
    TemporaryCase d = timeCase(controlDict("endTime 1;\ndeltaT 0.1;\nwriteInterval 2.5;\n"));
    EXPECT_NE(fatalText([&] { Time t(d.path(), quietOptions()); }).find("whole number"), std::string::npos);
    TemporaryCase e = timeCase();
    EXPECT_NE(fatalText([&] { Time t(e.path(), quietOptions()); }).find("controlDict"), std::string::npos);
}

// Fact: keys other code reads (application, functions, timeStepCheck) cause no unread
// warning; a typo does.
TEST(Time, UnreadWarningsOnlyForTypos)
{
    QuietInfo q;
    TemporaryCase c = timeCase(controlDict("application packFoam;\nendTime 0.01;\ndeltaT 1e-5;\nwriteInterval 10;\n"
                           "timeStepCheck yes;\nfunctions\n{\n    rdf { type rdf; nBins 10; }\n}\n"));
    const int before = warningCount();
    {
        Time t(c.path(), quietOptions());
        EXPECT_EQ(warningCount(), before);
        // The function objects' own entries are still unread for their owner's check.
        const Dictionary& rdf = t.controlDict().subDict("functions").subDict("rdf");
        EXPECT_EQ(rdf.get<std::string>("type"), "rdf");
        testing::internal::CaptureStderr();
        EXPECT_EQ(rdf.warnUnread(), 1); // nBins
        EXPECT_NE(testing::internal::GetCapturedStderr().find("nBins"), std::string::npos);
    }
    const int afterOwnCheck = warningCount();

    TemporaryCase d = timeCase(controlDict("endTime 0.01;\ndeltaT 1e-5;\nwriteInterval 10;\npurgeWrte 2;\n"));
    testing::internal::CaptureStderr();
    { Time t(d.path(), quietOptions()); }
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(warningCount(), afterOwnCheck + 1);
    EXPECT_NE(err.find("purgeWrte"), std::string::npos) << err;
    EXPECT_NE(err.find("purgeWrite"), std::string::npos) << err; // the suggestion

    TemporaryCase e = timeCase(controlDict("endTime 0.01;\ndeltaT 1e-5;\nwriteInterval 10;\nmySolverKey 2;\n"));
    TimeOptions o = quietOptions();
    o.keysReadElsewhere = {"mySolverKey"};
    { Time t(e.path(), o); }
    EXPECT_EQ(warningCount(), afterOwnCheck + 1);
}

// Fact: writeControl timeStep writes every writeInterval steps, and at the end.
TEST(Time, WriteControlTimeStep)
{
    QuietInfo q;
    TemporaryCase c = timeCase(controlDict("endTime 1;\ndeltaT 0.1;\nwriteControl timeStep;\nwriteInterval 3;\n"));
    Time t(c.path(), quietOptions());
    EXPECT_EQ(writeTimes(t), (std::vector<std::string>{"0.3", "0.6", "0.9", "1"}));
    EXPECT_EQ(t.timeIndex(), 10);
}

// Fact: writeControl runTime writes the step nearest each multiple of writeInterval
// (t + dt/2 passes it) and never changes the step.
TEST(Time, WriteControlRunTime)
{
    QuietInfo q;
    TemporaryCase c = timeCase(controlDict("endTime 3;\ndeltaT 0.3;\nwriteControl runTime;\nwriteInterval 1;\n"));
    Time t(c.path(), quietOptions());
    std::vector<std::string> w;
    while (t.loop())
    {
        EXPECT_DOUBLE_EQ(t.deltaT(), 0.3);
        if (t.writeTime()) w.push_back(t.timeName());
    }
    EXPECT_EQ(w, (std::vector<std::string>{"0.9", "2.1", "3"}));
}

// Fact: writeControl adjustableRunTime lands exactly on each multiple of writeInterval
// and on endTime by shortening steps, never lengthening them.
TEST(Time, WriteControlAdjustableRunTime)
{
    QuietInfo q;
    TemporaryCase c = timeCase(controlDict("endTime 2.5;\ndeltaT 0.3;\nwriteControl adjustableRunTime;\nwriteInterval 1;\n"));
    Time t(c.path(), quietOptions());
    std::vector<scalar> w;
    while (t.loop())
    {
        EXPECT_LE(t.deltaT(), 0.3 * (1 + 1e-12));
        if (t.writeTime()) w.push_back(t.value());
    }
    ASSERT_EQ(w.size(), 3u);
    EXPECT_EQ(w[0], 1.0);
    EXPECT_EQ(w[1], 2.0);
    EXPECT_EQ(w[2], 2.5);
}

// Fact: writeControl clockTime writes when the wall clock passes each writeInterval.
TEST(Time, WriteControlClockTime)
{
    QuietInfo q;
    TemporaryCase c = timeCase(controlDict("endTime 1;\ndeltaT 0.1;\nwriteControl clockTime;\nwriteInterval 1;\n"));
    Time t(c.path(), quietOptions());
    double fakeClock = 0;
    t.setClock([&] { return fakeClock; });
    std::vector<label> steps;
    while (t.loop())
    {
        fakeClock += 0.4; // each step takes 0.4 s of wall time
        if (t.writeTime()) steps.push_back(t.timeIndex());
    }
    // clock after step k is 0.4 (k-1) when checked: passes 1 s at k=4, 2 s at k=6, 3.2 at k=9.
    EXPECT_EQ(steps, (std::vector<label>{4, 6, 9, 10}));
}

// Fact: deltaT auto needs setDeltaT before the first step, then steps by it.
TEST(Time, DeltaTAuto)
{
    QuietInfo q;
    TemporaryCase c = timeCase(controlDict("endTime 1e-6;\ndeltaT auto;\nwriteControl runTime;\nwriteInterval 5e-7;\n"));
    Time t(c.path(), quietOptions());
    EXPECT_TRUE(t.deltaTIsAuto());
    EXPECT_THROW(++t, FatalError);
    EXPECT_THROW(t.setDeltaT(-1), FatalError);
    t.setDeltaT(1e-7);
    EXPECT_EQ(writeTimes(t), (std::vector<std::string>{"5e-07", "1e-06"}));
}

// Fact: at dt = 1e-9 s the names of all written time directories are unique and the
// precision was raised from 6 (names like 0.001000001).
TEST(Time, UniqueNamesAtNanosecondSteps)
{
    QuietInfo q;
    TemporaryCase c = timeCase(controlDict("startFrom startTime;\nstartTime 1e-3;\nendTime 1.00002e-3;\ndeltaT 1e-9;\n"
                           "writeControl timeStep;\nwriteInterval 1;\n"));
    Time t(c.path(), quietOptions());
    std::set<std::string> seen;
    while (t.loop()) EXPECT_TRUE(seen.insert(t.timeName()).second) << t.timeName();
    EXPECT_EQ(seen.size(), 20u);
    EXPECT_GT(t.timePrecision(), 6);
    EXPECT_TRUE(seen.count("0.001000001"));
}

// Fact: purgeWrite N keeps only the last N directories this run wrote (the start time's
// directory is not the run's to remove).
TEST(Time, PurgeWriteKeepsLastN)
{
    QuietInfo q;
    TemporaryCase c = timeCase(controlDict("endTime 1;\ndeltaT 0.1;\nwriteControl timeStep;\nwriteInterval 2;\npurgeWrite 2;\n"));
    c.mkdir("0");
    Time t(c.path(), quietOptions());
    writeTimes(t, true);
    std::vector<std::string> left;
    for (const auto& d : timeDirectories(c.path())) left.push_back(d.name);
    EXPECT_EQ(left, (std::vector<std::string>{"0", "0.8", "1"}));
    EXPECT_EQ(std::vector<std::string>(t.writtenTimes().begin(), t.writtenTimes().end()),
              (std::vector<std::string>{"0.8", "1"}));
    for (const auto& e : fs::directory_iterator(c.path()))
        EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
}

// Fact: startFrom latestTime / firstTime / startTime choose the start directory, and
// a restart continues the time index written in uniform/time.
TEST(Time, StartFrom)
{
    QuietInfo q;
    TemporaryCase c = timeCase(controlDict("startFrom latestTime;\nendTime 1;\ndeltaT 0.1;\nwriteInterval 1;\n"));
    for (const char* d : {"0", "0.2", "0.5"}) c.mkdir(d);
    {
        Time t(c.path(), quietOptions());
        EXPECT_EQ(t.startTimeName(), "0.5");
        EXPECT_DOUBLE_EQ(t.value(), 0.5);
    }
    c.writeFile("system/controlDict", controlDict("startFrom firstTime;\nendTime 1;\ndeltaT 0.1;\nwriteInterval 1;\n"));
    { Time t(c.path(), quietOptions()); EXPECT_EQ(t.startTimeName(), "0"); }
    c.writeFile("system/controlDict", controlDict("startFrom startTime;\nstartTime 0.2;\nendTime 1;\ndeltaT 0.1;\nwriteInterval 1;\n"));
    { Time t(c.path(), quietOptions()); EXPECT_EQ(t.startTimeName(), "0.2"); }

    c.writeFile("system/controlDict", controlDict("endTime 0.3;\ndeltaT 0.1;\nwriteInterval 1;\n"));
    c.writeFile("0.5/uniform/time", "index 42;\n");
    c.writeFile("system/controlDict", controlDict("endTime 0.8;\ndeltaT 0.1;\nwriteInterval 1;\n"));
    Time t(c.path(), quietOptions());
    EXPECT_EQ(t.timeIndex(), 42);
    ++t;
    EXPECT_EQ(t.timeName(), "0.6");
    EXPECT_EQ(t.timeIndex(), 43);
}

// Fact: -dry-run reads and runs the whole write path but leaves the case untouched, even
// stale staging directories.
TEST(Time, DryRunWritesNothing)
{
    QuietInfo q;
    TemporaryCase c = timeCase(controlDict("endTime 1;\ndeltaT 0.25;\nwriteControl timeStep;\nwriteInterval 1;\npurgeWrite 1;\n"));
    c.mkdir("0");
    c.mkdir(".0.5.writing-999999999");
    const auto before = c.tree();
    TimeOptions o = quietOptions();
    o.dryRun = true;
    Time t(c.path(), o);
    int written = 0;
    while (t.loop())
    {
        t.writeTimeDir([&](const fs::path& d) {
            std::ofstream(d / "positions") << "data\n";
            EXPECT_TRUE(fs::exists(d / "positions")); // callers can write and read back
            ++written;
        });
    }
    EXPECT_EQ(written, 4);
    EXPECT_EQ(c.tree(), before);
}

// Fact: start-up removes staging directories of dead processes (with a warning) and
// leaves those of live ones alone.
TEST(Time, StartupRemovesStaleStagingDirs)
{
    QuietInfo q;
    TemporaryCase c = timeCase(controlDict("endTime 1;\ndeltaT 0.1;\nwriteInterval 1;\n"));
    // A pid that is certainly dead: a child we waited for.
    const pid_t dead = ::fork();
    if (dead == 0) ::_exit(0);
    ::waitpid(dead, nullptr, 0);
    const std::string staleName = ".0.3.writing-" + std::to_string(dead);
    c.mkdir(staleName + "/lagrangian");
    const std::string liveName = ".0.4.writing-1"; // pid 1 is alive
    c.mkdir(liveName);
    const int before = warningCount();
    testing::internal::CaptureStderr();
    { Time t(c.path(), quietOptions()); }
    testing::internal::GetCapturedStderr();
    EXPECT_FALSE(fs::exists(c.path() / staleName));
    EXPECT_TRUE(fs::exists(c.path() / liveName));
    EXPECT_EQ(warningCount(), before + 1);
}

// Fact: a writer not committed leaves nothing; commit replaces an existing directory
// whole; without overwrite an existing directory is an error before anything is written.
TEST(TimeDirWriter, CommitReplaceAndAbandon)
{
    TemporaryCase c = timeCase();
    {
        TimeDirWriter w(c.path(), "0.1");
        std::ofstream(w.path() / "a") << "1";
        EXPECT_TRUE(fs::exists(w.path() / "a"));
        EXPECT_TRUE(timeDirectories(c.path()).empty()); // staging is not a time directory
    }
    EXPECT_EQ(c.tree(), (std::set<std::string>{"system"}));

    {
        TimeDirWriter w(c.path(), "0.1");
        std::ofstream(w.path() / "old") << "1";
        w.commit();
    }
    {
        TimeDirWriter w(c.path(), "0.1");
        std::ofstream(w.path() / "new") << "2";
        w.commit();
    }
    EXPECT_EQ(c.tree(), (std::set<std::string>{"system", "0.1", "0.1/new"}));
    EXPECT_THROW(TimeDirWriter(c.path(), "0.1", false), FatalError);
    EXPECT_TRUE(fs::exists(c.path() / "0.1/new"));
}

// Fact: a directory moved aside by a run killed between its two renames is restored at
// start-up when its replacement never arrived.
TEST(TimeDirWriter, RestoresMovedAsideDirectory)
{
    TemporaryCase c = timeCase();
    const pid_t dead = ::fork();
    if (dead == 0) ::_exit(0);
    ::waitpid(dead, nullptr, 0);
    c.writeFile(".0.2.old-" + std::to_string(dead) + "/positions", "complete\n");
    testing::internal::CaptureStderr();
    EXPECT_EQ(TimeDirWriter::cleanStale(c.path()), 1);
    testing::internal::GetCapturedStderr();
    EXPECT_TRUE(fs::exists(c.path() / "0.2/positions"));
}

// Fact: setTime moves the clock (initPack writes time 0 of a case that has later times).
TEST(Time, SetTime)
{
    QuietInfo q;
    TemporaryCase c = timeCase(controlDict("endTime 1;\ndeltaT 0.1;\nwriteInterval 1;\n"));
    c.mkdir("0.5");
    Time t(c.path(), quietOptions());
    EXPECT_EQ(t.timeName(), "0.5");
    t.setTime(0, 0);
    EXPECT_EQ(t.timeName(), "0");
    t.writeTimeDir([](const fs::path& d) { std::ofstream(d / "positions") << "p\n"; }, false);
    EXPECT_TRUE(fs::exists(c.path() / "0" / "positions"));
    EXPECT_TRUE(fs::exists(c.path() / "0" / "uniform" / "time"));
    EXPECT_THROW(t.writeTimeDir(nullptr, false), FatalError); // no -overwrite: refuses
    ++t;
    EXPECT_EQ(t.timeName(), "0.1");
}

// Fact: adjustTimeStep yes (OpenFOAM's key) is deltaT auto in a form OpenFOAM's tools read:
// the solver supplies the step (deltaTIsAuto, 0 until setDeltaT), deltaT is only the
// initial value, nothing is warned; the write times are those of deltaT auto.
TEST(Time, AdjustTimeStepYesIsDeltaTAuto)
{
    QuietInfo q;
    TemporaryCase a = timeCase(controlDict("endTime 1e-6;\nadjustTimeStep yes;\ndeltaT 1e-9;\nwriteControl runTime;\n"
                                           "writeInterval 5e-7;\n"));
    const int before = warningCount();
    std::vector<std::string> adjusted;
    {
        Time t(a.path(), quietOptions());
        EXPECT_EQ(warningCount(), before);
        EXPECT_TRUE(t.deltaTIsAuto());
        EXPECT_EQ(t.deltaT(), 0);
        EXPECT_THROW(++t, FatalError);
        t.setDeltaT(1e-7);
        adjusted = writeTimes(t);
    }
    TemporaryCase b = timeCase(controlDict("endTime 1e-6;\ndeltaT auto;\nwriteControl runTime;\nwriteInterval 5e-7;\n"));
    testing::internal::CaptureStderr();
    Time t(b.path(), quietOptions());
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(warningCount(), before + 1);
    EXPECT_NE(err.find("line 9"), std::string::npos) << err; // deltaT auto's line (after the 7-line header)
    EXPECT_NE(err.find("adjustTimeStep yes"), std::string::npos) << err;
    EXPECT_NE(err.find("expected scalar value, found word 'auto'"), std::string::npos) << err;
    EXPECT_TRUE(t.deltaTIsAuto());
    t.setDeltaT(1e-7);
    EXPECT_EQ(writeTimes(t), adjusted);
    EXPECT_EQ(adjusted, (std::vector<std::string>{"5e-07", "1e-06"}));
}

// Fact: adjustTimeStep no (and its absence) keeps the given step; auto with an explicit
// 'no' and a non-positive initial step are refused at their line.
TEST(Time, AdjustTimeStepNoAndRefusals)
{
    QuietInfo q;
    TemporaryCase a = timeCase(controlDict("endTime 1e-6;\nadjustTimeStep no;\ndeltaT 1e-7;\nwriteInterval 5;\n"));
    {
        Time t(a.path(), quietOptions());
        EXPECT_FALSE(t.deltaTIsAuto());
        EXPECT_EQ(t.deltaT(), 1e-7);
    }
    TemporaryCase b = timeCase(controlDict("endTime 1e-6;\nadjustTimeStep no;\ndeltaT auto;\nwriteInterval 5;\n"));
    const std::string eb = fatalText([&] { Time t(b.path(), quietOptions()); });
    EXPECT_NE(eb.find("contradicts 'adjustTimeStep no'"), std::string::npos) << eb;
    EXPECT_NE(eb.find("@line=10"), std::string::npos) << eb;
    TemporaryCase c = timeCase(controlDict("endTime 1e-6;\nadjustTimeStep yes;\ndeltaT 0;\nwriteInterval 5;\n"));
    const std::string ec = fatalText([&] { Time t(c.path(), quietOptions()); });
    EXPECT_NE(ec.find("positive initial time step"), std::string::npos) << ec;
    TemporaryCase d = timeCase(controlDict("endTime 1e-6;\nadjustTimeStep maybe;\ndeltaT 1e-7;\nwriteInterval 5;\n"));
    const std::string ed = fatalText([&] { Time t(d.path(), quietOptions()); });
    EXPECT_NE(ed.find("adjustTimeStep"), std::string::npos) << ed;
}
