// Hostile or broken input: numbers a double cannot hold, huge dictionaries, recursive
// #include, files that are no dictionary at all. Each refusal is a FatalIOError naming the
// file, the line and the keyword, and quoting no more of the file than the offending token.
#include "dictionary.H"
#include "testCase.H"
#include "messageStream.H"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace packFoam;
using packFoam::test::TemporaryCase;
using packFoam::test::contains;
using packFoam::test::expectIOError;

namespace fs = std::filesystem;

namespace
{

FatalIOError parseError(const std::string& text)
{
    return expectIOError([&] { Dictionary::parse(text, "constant/geometry"); });
}


void writeText(const fs::path& p, const std::string& text)
{
    std::ofstream(p) << text;
}

} // namespace

// -- Numbers ------------------------------------------------------------------------------

TEST(DictionaryRobustness, OverflowingNumberIsRefusedWithFileLineKeyword)
{
    const auto e = parseError("min (0 0 0);\nmax (60 60 1e999) [um];\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.file(), "constant/geometry");
    EXPECT_EQ(e.keyword(), "max");
    EXPECT_TRUE(contains(e.what(), "'1e999'")) << e.what();
    EXPECT_TRUE(contains(e.what(), "out of range")) << e.what();

    // In a sub-dictionary, negative, and through a list.
    const auto e2 = parseError("box\n{\n    max (1 -1e400 1);\n}\n");
    EXPECT_EQ(e2.line(), 3);
    EXPECT_EQ(e2.keyword(), "max");
    EXPECT_TRUE(contains(e2.what(), "-1e400"));
}

TEST(DictionaryRobustness, UnderflowAndDenormalsAreRefusedExactZeroIsNot)
{
    for (const std::string v : {"1e-999", "-2.5e-400", "1e-310", "4.9e-324"})
    {
        const auto e = parseError("a 1;\nrestitution " + v + ";\n");
        EXPECT_EQ(e.line(), 2) << v;
        EXPECT_EQ(e.keyword(), "restitution") << v;
        EXPECT_TRUE(contains(e.what(), "'" + v + "'")) << e.what();
        EXPECT_TRUE(contains(e.what(), "smallest normal double")) << e.what();
    }
    const Dictionary d = Dictionary::parse("a 0e-999;\nb 0.000e+5;\nc 2.2250738585072014e-308;\nd 1.7e308;\n");
    EXPECT_EQ(d.get<double>("a"), 0.0);
    EXPECT_EQ(d.get<double>("b"), 0.0);
    EXPECT_GT(d.get<double>("c"), 0.0);
    EXPECT_EQ(d.get<double>("d"), 1.7e308);
}

TEST(DictionaryRobustness, InfNanAndHexAreNotNumbers)
{
    const Dictionary d = Dictionary::parse("a inf;\nb (1 nan 2);\nc -Infinity;\n", "system/x");
    for (const char* k : {"a", "c"})
    {
        const auto e = expectIOError([&] { d.get<double>(k); });
        EXPECT_TRUE(contains(e.what(), "finite number")) << e.what();
        EXPECT_EQ(e.keyword(), k);
    }
    const auto eb = expectIOError([&] { d.get<vector>("b"); });
    EXPECT_TRUE(contains(eb.what(), "finite number")) << eb.what();
    EXPECT_TRUE(contains(eb.what(), "'nan'")) << eb.what();

    const auto eh = parseError("a 1;\nn 0x10;\n");
    EXPECT_EQ(eh.line(), 2);
    EXPECT_EQ(eh.keyword(), "n");
    EXPECT_TRUE(contains(eh.what(), "malformed number '0x10'")) << eh.what();
}

TEST(DictionaryRobustness, ValuesOutOfRangeAfterConversionOrNarrowing)
{
    const Dictionary d = Dictionary::parse("L 1e306 [km];\nf 1e39;\nn 3000000000;\nlist 100000000000 {1};\n",
                                           "system/x");
    const auto eL = expectIOError([&] { d.getDimensioned<double>("L", dimLength); });
    EXPECT_TRUE(contains(eL.what(), "out of range")) << eL.what();
    EXPECT_EQ(eL.line(), 1);
    const auto ef = expectIOError([&] { d.get<float>("f"); });
    EXPECT_TRUE(contains(ef.what(), "single precision")) << ef.what();
    const auto en = expectIOError([&] { d.get<int>("n"); });
    EXPECT_TRUE(contains(en.what(), "3000000000")) << en.what();
    EXPECT_EQ(en.line(), 3);
    const auto el = expectIOError([&] { d.get<std::vector<double>>("list"); });
    EXPECT_TRUE(contains(el.what(), "list size")) << el.what();
    EXPECT_EQ(el.line(), 4);
}

// -- Size: parsing is linear ------------------------------------------------------------

// A complexity test: one million entries (with duplicates, a sub-dictionary and $macros)
// parse and are looked up in seconds; a quadratic parser takes hours. The bound is generous
// for a loaded machine and a Debug build.
TEST(DictionaryRobustness, MillionEntriesParseInLinearTime)
{
    constexpr int n = 1000000;
    std::string text;
    text.reserve(std::size_t(n) * 20);
    text += "#inputMode merge\nbase 7;\nsub\n{\n    x 1;\n}\n";
    for (int i = 0; i < n; ++i) text += "k" + std::to_string(i) + " " + std::to_string(i) + ";\n";
    text += "k17 $base;\nsub\n{\n    y 2;\n}\n#remove k18\n";

    const auto start = std::chrono::steady_clock::now();
    const Dictionary d = Dictionary::parse(text, "system/big");
    label sum = 0;
    for (int i = 0; i < n; i += 1000) sum += d.found("k" + std::to_string(i)) ? 1 : 0;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    EXPECT_LT(seconds, 20.0) << "1e6 entries took " << seconds << " s";
    EXPECT_EQ(sum, n / 1000);
    EXPECT_EQ(d.size(), std::size_t(n) + 2 - 1); // base, sub, k0..k(n-1), less k18
    EXPECT_EQ(d.get<label>("k999999"), 999999);
    EXPECT_EQ(d.get<label>("k17"), 7);           // the later value wins
    EXPECT_FALSE(d.found("k18"));
    EXPECT_EQ(d.keys()[2], "k0");                 // insertion order kept
    EXPECT_EQ(d.subDict("sub").get<label>("x"), 1); // sub-dictionaries merge
    EXPECT_EQ(d.subDict("sub").get<label>("y"), 2);
}

TEST(DictionaryRobustness, IndexKeepsOpenFOAMDuplicateSemantics)
{
    const Dictionary d = Dictionary::parse("#inputMode overwrite\na 1;\nb 2;\na 3;\n\"c.*\" 4;\n\"c.*\" 5;\n"
                                           "#remove b\nb 6;\ncopy $a;\n",
                                           "system/x");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "c.*", "b", "copy"}));
    EXPECT_EQ(d.get<label>("a"), 3);
    EXPECT_EQ(d.get<label>("b"), 6);
    EXPECT_EQ(d.get<label>("cxy"), 5);
    EXPECT_EQ(d.get<label>("copy"), 3);
    Dictionary e(d);
    e.set("a", label(9));
    e.remove("c.*");
    e.set("z", label(1));
    EXPECT_EQ(e.keys(), (std::vector<std::string>{"a", "b", "copy", "z"}));
    EXPECT_EQ(e.get<label>("a"), 9);
    EXPECT_FALSE(e.found("cxy"));
    EXPECT_EQ(d.get<label>("cxy"), 5); // the copy is independent
    Dictionary m = std::move(e);
    EXPECT_EQ(m.get<label>("z"), 1);
}

TEST(DictionaryRobustness, DeepNestingIsRefused)
{
    std::string text;
    for (int i = 0; i < 300; ++i) text += "a {\n";
    const auto e = parseError(text);
    EXPECT_TRUE(contains(e.what(), "nested deeper")) << e.what();
    EXPECT_EQ(e.line(), 257);
}

// -- #include ----------------------------------------------------------------------------

TEST(DictionaryRobustness, RecursiveIncludeIsOneErrorNamingTheChain)
{
    const TemporaryCase dCase("cycle");
    const fs::path d = dCase.path();
    writeText(d / "a", "x 1;\n#include \"b\"\n");
    writeText(d / "b", "y 2;\n\n#include \"a\"\n");
    const int warningsBefore = warningCount();
    const auto e = expectIOError([&] { Dictionary::readFile(d / "a"); });
    EXPECT_EQ(warningCount(), warningsBefore) << "no duplicate-keyword warnings before the error";
    EXPECT_EQ(e.file(), (d / "b").string());
    EXPECT_EQ(e.line(), 3);
    EXPECT_TRUE(contains(e.what(), "recursive #include")) << e.what();
    EXPECT_TRUE(contains(e.what(), (d / "a").string() + " includes " + (d / "b").string() + " includes "))
        << e.what();

    // A file including itself.
    writeText(d / "self", "z 1;\n#include \"self\"\n");
    const auto e2 = expectIOError([&] { Dictionary::readFile(d / "self"); });
    EXPECT_EQ(e2.line(), 2);
    EXPECT_TRUE(contains(e2.what(), "recursive #include")) << e2.what();

    // The same file included twice, not recursively, is fine.
    writeText(d / "inc", "w 1;\n");
    writeText(d / "twice", "#inputMode merge\n#include \"inc\"\n#include \"inc\"\n");
    EXPECT_EQ(Dictionary::readFile(d / "twice").get<label>("w"), 1);
}

TEST(DictionaryRobustness, IncludedNonDictionaryIsNotEchoed)
{
    // A password-like file reached through an absolute #include: the error names the file and
    // the line, and quotes none of its lines.
    const TemporaryCase dCase("secret");
    const fs::path d = dCase.path();
    const std::string secret1 = "root:$y$j9T$S3cr3tSaltValue$HashHashHashHashHashHash:19000:0:99999:7:::";
    const std::string secret2 = "daemon:*:19000:0:99999:7:::";
    const std::string secret3 = "alice:$6$AnotherSecretSalt$MoreHash:19000:0:99999:7:::";
    writeText(d / "shadow", secret1 + "\n" + secret2 + "\n" + secret3 + "\n");
    writeText(d / "controlDict", "endTime 1;\n#include \"" + (d / "shadow").string() + "\"\n");
    const auto e = expectIOError([&] { Dictionary::readFile(d / "controlDict"); });
    EXPECT_EQ(e.file(), (d / "shadow").string());
    EXPECT_GT(e.line(), 0);
    for (const std::string& part : {std::string("S3cr3tSalt"), std::string(":19000:"), std::string("daemon:"),
                                    std::string("alice:"), std::string("root:")})
        EXPECT_FALSE(contains(e.what(), part)) << e.what();

    // A long token is cut.
    const auto e2 = parseError("a 1;\n#" + std::string(300, 'x') + "\n");
    EXPECT_TRUE(contains(e2.what(), "unknown directive #xxx")) << e2.what();
    EXPECT_FALSE(contains(e2.what(), std::string(41, 'x'))) << e2.what();
}

TEST(DictionaryRobustness, IncludeCaseOnlySwitch)
{
    const TemporaryCase dCase("caseOnly");
    const fs::path d = dCase.path();
    const TemporaryCase outsideCase("caseOnlyOutside");
    const fs::path outside = outsideCase.path();
    writeText(outside / "extra", "b 2;\n");
    fs::create_directories(d / "system");
    writeText(d / "system/inc", "a 1;\n");
    writeText(d / "system/controlDict", "#include \"inc\"\n#include \"" + (outside / "extra").string() + "\"\n");
    const fs::path cwd = fs::current_path();
    fs::current_path(d);
    EXPECT_EQ(Dictionary::readFile("system/controlDict").get<label>("b"), 2); // allowed by default
    ::setenv("PACKFOAM_INCLUDE_CASE_ONLY", "1", 1);
    const auto e = expectIOError([&] { Dictionary::readFile("system/controlDict"); });
    ::unsetenv("PACKFOAM_INCLUDE_CASE_ONLY");
    fs::current_path(cwd);
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.file(), "system/controlDict");
    EXPECT_TRUE(contains(e.what(), "outside the case")) << e.what();
}

TEST(DictionaryRobustness, KeywordPatternsMatchInLinearTime)
{
    // Exponential for a backtracking matcher (2^40 paths).
    const Dictionary d = Dictionary::parse("\"(a*)*b\" 1;\n", "system/x");
    const auto start = std::chrono::steady_clock::now();
    EXPECT_FALSE(d.found(std::string(40, 'a')));
    EXPECT_TRUE(d.found(std::string(40, 'a') + "b"));
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);

    for (const std::string p : {"x\\\\1", "a{999999999999}", "((a{9}){9}){9}"})
    {
        // Refused at the first look-up that reaches the pattern (parse itself looks for FoamFile).
        const auto e = expectIOError([&] { Dictionary::parse("ok 1;\n\"" + p + "\" 2;\n", "system/x").found("y"); });
        EXPECT_EQ(e.line(), 2) << p;
        EXPECT_TRUE(contains(e.what(), "not supported in a keyword pattern")) << e.what();
    }
}
