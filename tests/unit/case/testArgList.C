// argList: options, values, arguments, usage and errors; runApplication's exit codes.
#include "testCase.H"

#include "application.H"
#include "argList.H"
#include "error.H"

#include <gtest/gtest.h>

#include <sstream>

using namespace packFoam;
using packFoam::test::TemporaryCase;
namespace fs = std::filesystem;

namespace
{
argList initPackArgs()
{
    argList a("initPack", "Creates the initial packing");
    a.addBoolOption("overwrite", "replace an existing time 0");
    a.addOption("func", "NAME", "run function object NAME");
    return a;
}

std::string errorOf(argList& a, const std::vector<std::string>& args)
{
    try
    {
        a.parse(args);
    }
    catch (const FatalError& e)
    {
        return e.what();
    }
    return "";
}
} // namespace

// Fact: standard and registered options are parsed with their values; -case is made
// absolute.
TEST(ArgList, ParsesStandardAndRegisteredOptions)
{
    TemporaryCase c("argList");
    c.mkdir("system");
    argList a = initPackArgs();
    a.parse({"-case", c.path().string(), "-overwrite", "-time", "0:0.01", "-func", "rdf",
             "-dry-run", "-noFunctionObjects", "-latestTime", "-noZero"});
    EXPECT_EQ(a.caseDir(), fs::absolute(c.path()).lexically_normal());
    EXPECT_TRUE(a.found("overwrite"));
    EXPECT_EQ(a.get("time"), "0:0.01");
    EXPECT_EQ(a.get("func"), "rdf");
    EXPECT_TRUE(a.dryRun());
    EXPECT_FALSE(a.functionObjectsEnabled());
    EXPECT_TRUE(a.found("latestTime"));
    EXPECT_TRUE(a.found("noZero"));
    EXPECT_FALSE(a.helpRequested());
}

// Fact: without -case the case is the current directory; no option is "found".
TEST(ArgList, Defaults)
{
    argList a = initPackArgs();
    a.parse(std::vector<std::string>{});
    EXPECT_EQ(a.caseDir(), fs::current_path());
    EXPECT_FALSE(a.dryRun());
    EXPECT_TRUE(a.functionObjectsEnabled());
    EXPECT_FALSE(a.found("overwrite"));
    EXPECT_EQ(a.getOrDefault("func", "none"), "none");
}

// Fact: an unknown option is an error naming it and suggesting the nearest option.
TEST(ArgList, UnknownOptionSuggestsNearest)
{
    argList a = initPackArgs();
    const std::string msg = errorOf(a, {"-overwirte"});
    EXPECT_NE(msg.find("'-overwirte'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("did you mean '-overwrite'"), std::string::npos) << msg;
    argList b = initPackArgs();
    EXPECT_NE(errorOf(b, {"-latesttime"}).find("-latestTime"), std::string::npos);
}

// Fact: -parallel (OpenFOAM's MPI run) is refused by every application with what to use
// instead: no domain decomposition yet, the nThreads key of controlDict's solver dictionary
// for threads, packSweep for many cases.
TEST(ArgList, ParallelSaysNoDecompositionAndWhatToUse)
{
    for (const std::string app : {"packFoam", "initPack", "postRDF", "packDict"})
    {
        argList a(app);
        const std::string msg = errorOf(a, {"-parallel"});
        EXPECT_NE(msg.find("'-parallel'"), std::string::npos) << msg;
        EXPECT_NE(msg.find("MPI domain decomposition is not available"), std::string::npos) << msg;
        EXPECT_NE(msg.find("nThreads"), std::string::npos) << msg;
        EXPECT_NE(msg.find("solver"), std::string::npos) << msg;
        EXPECT_NE(msg.find("packSweep"), std::string::npos) << msg;
        EXPECT_EQ(msg.find("did you mean"), std::string::npos) << msg;
    }
}

// Fact: a value option without its value, a wrong argument count, a missing -case
// directory and a non-numeric number are errors.
TEST(ArgList, OtherErrors)
{
    argList a = initPackArgs();
    EXPECT_NE(errorOf(a, {"-time"}).find("needs a value"), std::string::npos);
    argList b = initPackArgs();
    EXPECT_NE(errorOf(b, {"extra"}).find("expects 0 argument"), std::string::npos);
    argList c = initPackArgs();
    EXPECT_NE(errorOf(c, {"-case", "/no/such/case/dir"}).find("does not exist"), std::string::npos);

    argList d("packDict");
    d.addArgument("FILE");
    EXPECT_NE(errorOf(d, {}).find("expects 1 argument"), std::string::npos);
    d.parse({"f"});
    EXPECT_EQ(d.argument(0), "f");

    argList e = initPackArgs();
    e.addOption("n", "N", "count");
    e.parse({"-n", "x1"});
    EXPECT_THROW(e.getLabel("n"), FatalError);
    e.parse({"-n", "-3"});
    EXPECT_EQ(e.getLabel("n"), -3);
}

// Fact: -help is accepted without the required arguments and the usage table lists every
// registered option with its description.
TEST(ArgList, HelpListsEveryOption)
{
    argList a = initPackArgs();
    a.addArgument("FILE", "input");
    a.parse({"-help"});
    EXPECT_TRUE(a.helpRequested());
    std::ostringstream os;
    a.printUsage(os);
    const std::string u = os.str();
    for (const char* s : {"-case <DIR>", "-dry-run", "-time <RANGES>", "-latestTime", "-noZero",
                          "-noFunctionObjects", "-help", "-overwrite", "replace an existing time 0",
                          "-func <NAME>", "<FILE>", "Usage: initPack"})
        EXPECT_NE(u.find(s), std::string::npos) << "usage lacks " << s << "\n" << u;
}

// Fact: removed options are unknown afterwards.
TEST(ArgList, NoTimeOptions)
{
    argList a("initPack");
    a.noTimeOptions();
    EXPECT_NE(errorOf(a, {"-latestTime"}).find("unknown option"), std::string::npos);
}

// Fact: the banner carries OpenFOAM's fields.
TEST(ArgList, BannerFields)
{
    argList a = initPackArgs();
    a.parse({"-overwrite"});
    std::ostringstream os;
    a.printBanner(os);
    for (const char* s : {"Build  :", "Exec   : initPack -overwrite", "Date   :", "Time   :", "Host   :",
                          "PID    :", "Case   :", "nProcs :", "Threads:"})
        EXPECT_NE(os.str().find(s), std::string::npos) << s << "\n" << os.str();
}

// Fact: runApplication returns the body's code, 0 for -help, and 1 (message on stderr)
// for a FatalError or FatalIOError thrown by the body or by parsing.
TEST(RunApplication, ExitCodes)
{
    auto run = [](std::vector<std::string> words, const ApplicationBody& body) {
        std::vector<char*> argv;
        std::string name = "app";
        argv.push_back(name.data());
        for (auto& w : words) argv.push_back(w.data());
        argList a("app");
        a.noBanner();
        return runApplication(a, int(argv.size()), argv.data(), body);
    };
    EXPECT_EQ(run({}, [](const argList&) { return 0; }), 0);
    EXPECT_EQ(run({}, [](const argList&) { return 3; }), 3);
    EXPECT_EQ(run({"-help"}, [](const argList&) { return 7; }), 0);
    EXPECT_EQ(run({"-bogus"}, [](const argList&) { return 0; }), 1);
    testing::internal::CaptureStderr();
    EXPECT_EQ(run({}, [](const argList&) -> int { throw FatalIOError("bad", "f", 3, "k"); }), 1);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_NE(err.find("line 3"), std::string::npos) << err;
    EXPECT_EQ(run({}, [](const argList&) -> int { throw FatalError("bad"); }), 1);
}
