// Words as OpenFOAM's tokenizer (v1912, ISstream) reads them, checked against foamDictionary:
// a token starting with '.' or a digit is a number to OpenFOAM, so `../x`, `./x`, `.x` and
// `2d` stop foamDictionary ("ill defined primitiveEntry"); packFoam refuses them too, naming
// the file, the line and the keyword, with the quoted form as the fix. OpenFOAM's word stops
// at '/' and a leading sign is a token of its own: `a/b` is `a / b` and `-x` is `- x` to it,
// read without complaint; packFoam reads one word, and writes such values quoted.
// What OpenFOAM reads as packFoam does (macros, directives, regex keys, unit annotations,
// numbers, quoted paths) passes silently.
#include "dictionary.H"
#include "messageStream.H"
#include "testCase.H"

using namespace packFoam;
using packFoam::test::contains;
using packFoam::test::expectIOError;

namespace
{

FatalIOError parseError(const std::string& text)
{
    return expectIOError([&] { Dictionary::parse(text, "system/sweepDict"); });
}

// Parses `text`; returns the warnings' text (stderr) and how many were issued.
std::pair<std::string, int> parseWarnings(const std::string& text, Dictionary* out = nullptr)
{
    const int before = warningCount();
    testing::internal::CaptureStderr();
    Dictionary d = Dictionary::parse(text, "system/sweepDict");
    const std::string err = testing::internal::GetCapturedStderr();
    if (out) *out = std::move(d);
    return {err, warningCount() - before};
}

} // namespace

// Fact: an unquoted path starting with '.' (the sweepDicts' old `output ../kappa/stage1;`)
// is refused with file, line, keyword and the quoted fix; quoted, it reads as the path.
TEST(OpenFOAMWords, LeadingDotIsRefusedWithTheFix)
{
    const auto e = parseError("jobs 2;\noutput      ../kappa/stage1;\n");
    EXPECT_EQ(e.file(), "system/sweepDict");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.keyword(), "output");
    EXPECT_TRUE(contains(e.what(), "OpenFOAM")) << e.what();
    EXPECT_TRUE(contains(e.what(), "quote it: \"../kappa/stage1\"")) << e.what();

    for (const char* v : {"./x", ".x", "..", ".", ".hidden/file"})
    {
        const auto ev = parseError(std::string("a 1;\n\nb ") + v + ";\n");
        EXPECT_EQ(ev.line(), 3) << v;
        EXPECT_EQ(ev.keyword(), "b") << v;
    }
    // In a list and at keyword position too.
    EXPECT_EQ(parseError("a (x ../y);\n").line(), 1);
    EXPECT_EQ(parseError("a 1;\n.b 2;\n").line(), 2);

    Dictionary d = Dictionary::parse("output \"../kappa/stage1\";\n", "system/sweepDict");
    EXPECT_EQ(d.get<std::string>("output"), "../kappa/stage1");
}

// Fact: a word starting with a digit that is no number (`2d`) is refused; the message says
// to quote it.
TEST(OpenFOAMWords, LeadingDigitWordIsRefused)
{
    const auto e = parseError("a 1;\ntype 2d;\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.keyword(), "type");
    EXPECT_TRUE(contains(e.what(), "quote it: \"2d\"")) << e.what();
}

// Fact: `a/b` and `-x` unquoted are read as one word, without error or warning: OpenFOAM
// reads them too (as `a / b` and `- x`, foamDictionary does not complain), and the old
// sweepDicts' `file system/initPackDict;` keeps working. Quoted, they read the same.
TEST(OpenFOAMWords, SlashAndLeadingSignAreOneWord)
{
    Dictionary d;
    const auto [err, n] = parseWarnings("p { file system/initPackDict; entry distribution/binaryCoeffs/p; }\nsign -x;\n"
                                        "abs /abs/path;\n", &d);
    EXPECT_EQ(n, 0) << err;
    EXPECT_EQ(d.subDict("p").get<std::string>("file"), "system/initPackDict");
    EXPECT_EQ(d.subDict("p").get<std::string>("entry"), "distribution/binaryCoeffs/p");
    EXPECT_EQ(d.get<std::string>("sign"), "-x");
    EXPECT_EQ(d.get<std::string>("abs"), "/abs/path");
    Dictionary q;
    const auto [err2, n2] = parseWarnings("p { file \"system/initPackDict\"; }\nsign \"-x\";\n", &q);
    EXPECT_EQ(n2, 0) << err2;
    EXPECT_EQ(q.subDict("p").get<std::string>("file"), "system/initPackDict");
    EXPECT_EQ(q.get<std::string>("sign"), "-x");
}

// Fact: what OpenFOAM reads as packFoam does passes without error or warning: macros of every
// scope, directives, regex keys, `uniform`, unit annotations (with '/' and signs inside),
// signed and exponent numbers, a lone sign, words with . - + : , | < > and UTF-8.
TEST(OpenFOAMWords, OpenFOAMSyntaxPassesSilently)
{
    const std::string text = "#inputMode merge\n"
                             "#includeIfPresent \"absentFile\"\n"
                             "sub { x 1; y { z 2; } }\n"
                             "m1 $sub;\n"
                             "m2 $sub.x;\n"
                             "m3 ${sub.y.z};\n"
                             "m4 $:sub.x;\n"
                             "inner { w $..sub.x; }\n"
                             "\"(small|large)-wall\" { mu 0.4; }\n"
                             "value uniform (0 0 -9.81);\n"
                             "rho 2.5 [g/cm^3];\n"
                             "g (0 0 -9.81) [m/s^2];\n"
                             "rho2 2500 [kg m^-3];\n"
                             "Y [1 -1 -2 0 0 0 0] 1e8;\n"
                             "n (-1 +1 1e-6 -2.5e-6 .5 -.5 1. 1E5);\n"
                             "words (small-large x.y a+b a:b a,b a|b a<b> µm x_y e5 inf -);\n"
                             "quoted (\"../x\" \"a/b\" \"/abs/path\" \"2d\");\n";
    Dictionary d;
    const auto [err, n] = parseWarnings(text, &d);
    EXPECT_EQ(n, 0) << err;
    EXPECT_EQ(d.get<label>("m2"), 1);
    EXPECT_EQ(d.get<label>("m3"), 2);
    EXPECT_EQ(d.get<label>("m4"), 1);
    EXPECT_EQ(d.subDict("inner").get<label>("w"), 1);
}

// Fact: packFoam writes a value with '/' or a leading '.', digit or sign quoted, so what it
// writes reads back without warning (and foamDictionary reads it as one string).
TEST(OpenFOAMWords, WrittenPathsAreQuoted)
{
    Dictionary d;
    d.set("output", "../sweep");
    d.set("file", "system/initPackDict");
    d.set("type", "binary");
    std::ostringstream os;
    d.write(os);
    const std::string s = os.str();
    EXPECT_TRUE(contains(s, "\"../sweep\"")) << s;
    EXPECT_TRUE(contains(s, "\"system/initPackDict\"")) << s;
    EXPECT_FALSE(contains(s, "\"binary\"")) << s;
    Dictionary back;
    const auto [err, n] = parseWarnings(s, &back);
    EXPECT_EQ(n, 0) << err;
    EXPECT_EQ(back.get<std::string>("output"), "../sweep");
}
