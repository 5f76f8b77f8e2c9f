// Every syntax element of the OpenFOAM dictionary format that packFoam accepts, checked
// against the value OpenFOAM's own reading rules give (OpenFOAM v1912 dictionary
// semantics: later duplicate wins, sub-dictionaries merge, $ looks upward).
#include "dictionary.H"
#include "testCase.H"
#include "messageStream.H"

#include <filesystem>
#include <fstream>

using namespace packFoam;
using packFoam::test::TemporaryCase;
using packFoam::test::contains;

TEST(DictionarySyntax, PrimitiveTypes)
{
    const Dictionary d = Dictionary::parse(R"(
        aScalar   -1.5e-3;
        anInt     42;
        aBig      1e5;      // an integral float is accepted as an integer
        aWord     binary;
        aString   "two words";
        aVector   (1 2.5 -3);
        yesNo     yes;
        onOff     off;
        trueFalse true;
        empty;
    )");
    EXPECT_DOUBLE_EQ(d.get<double>("aScalar"), -1.5e-3);
    EXPECT_EQ(d.get<label>("anInt"), 42);
    EXPECT_EQ(d.get<int>("aBig"), 100000);
    EXPECT_EQ(d.get<std::string>("aWord"), "binary");
    EXPECT_EQ(d.get<std::string>("aString"), "two words");
    EXPECT_EQ(d.get<vector>("aVector"), vector(1, 2.5, -3));
    EXPECT_TRUE(d.get<bool>("yesNo"));
    EXPECT_FALSE(d.get<bool>("onOff"));
    EXPECT_TRUE(d.get<bool>("trueFalse"));
    EXPECT_TRUE(d.found("empty"));
}

TEST(DictionarySyntax, SubDictionariesAndDefaults)
{
    const Dictionary d = Dictionary::parse("outer { inner { x 3; } y 2; }");
    EXPECT_EQ(d.subDict("outer").subDict("inner").get<label>("x"), 3);
    EXPECT_EQ(d.subDict("outer").get<label>("y"), 2);
    EXPECT_EQ(d.getOrDefault<label>("missing", 7), 7);
    EXPECT_EQ(d.subDict("outer").getOrDefault<label>("y", 7), 2);
    EXPECT_TRUE(d.isDict("outer"));
    EXPECT_FALSE(d.subDict("outer").isDict("y"));
    // optionalSubDict falls back to the dictionary itself (OpenFOAM's behaviour).
    EXPECT_EQ(&d.optionalSubDict("noSuchCoeffs"), &d);
}

TEST(DictionarySyntax, Lists)
{
    const Dictionary d = Dictionary::parse(R"(
        plain    (1 2 3);
        counted  3(4 5 6);
        spaced   2
        (
            7
            8
        );
        uniform  4{0.5};
        vectors  2((0 0 1) (1 0 0));
        words    (small large);
        emptyL   ();
    )");
    EXPECT_EQ(d.get<std::vector<label>>("plain"), (std::vector<label>{1, 2, 3}));
    EXPECT_EQ(d.get<std::vector<label>>("counted"), (std::vector<label>{4, 5, 6}));
    EXPECT_EQ(d.get<std::vector<label>>("spaced"), (std::vector<label>{7, 8}));
    EXPECT_EQ(d.get<std::vector<double>>("uniform"), (std::vector<double>(4, 0.5)));
    const auto v = d.get<std::vector<vector>>("vectors");
    ASSERT_EQ(v.size(), 2u);
    EXPECT_EQ(v[1], vector(1, 0, 0));
    EXPECT_EQ(d.get<std::vector<std::string>>("words"), (std::vector<std::string>{"small", "large"}));
    EXPECT_TRUE(d.get<std::vector<double>>("emptyL").empty());
}

TEST(DictionarySyntax, Comments)
{
    const Dictionary d = Dictionary::parse("a 1; // b 2;\n/* c 3;\n d 4; */ e 5;");
    EXPECT_TRUE(d.found("a"));
    EXPECT_FALSE(d.found("b"));
    EXPECT_FALSE(d.found("c"));
    EXPECT_FALSE(d.found("d"));
    EXPECT_TRUE(d.found("e"));
}

TEST(DictionarySyntax, VariableSubstitution)
{
    const Dictionary d = Dictionary::parse(R"(
        radius   2e-6;
        top      { a 10; sub { b 20; } }
        copyR    $radius;
        scoped   $top.sub.b;
        slashed  $top/a;
        braced   ${top.a};
        list     ($radius $top.a);
        level1
        {
            x        1;
            level2
            {
                up       $x;        // upward look-up: finds level1.x
                parentX  $..x;      // explicit parent scope
                fromTop  $:top.a;   // top-level scope
            }
        }
    )");
    EXPECT_DOUBLE_EQ(d.get<double>("copyR"), 2e-6);
    EXPECT_EQ(d.get<label>("scoped"), 20);
    EXPECT_EQ(d.get<label>("slashed"), 10);
    EXPECT_EQ(d.get<label>("braced"), 10);
    EXPECT_EQ(d.get<std::vector<double>>("list"), (std::vector<double>{2e-6, 10}));
    const Dictionary& l2 = d.subDict("level1").subDict("level2");
    EXPECT_EQ(l2.get<label>("up"), 1);
    EXPECT_EQ(l2.get<label>("parentX"), 1);
    EXPECT_EQ(l2.get<label>("fromTop"), 10);
}

TEST(DictionarySyntax, DictionaryVariablesCopyAndMerge)
{
    const Dictionary d = Dictionary::parse(R"(
        base     { Y 1e8; nu 0.3; }
        copy     $base;
        derived  { $base; nu 0.25; }
    )");
    EXPECT_DOUBLE_EQ(d.subDict("copy").get<double>("Y"), 1e8);
    EXPECT_DOUBLE_EQ(d.subDict("derived").get<double>("Y"), 1e8);
    EXPECT_DOUBLE_EQ(d.subDict("derived").get<double>("nu"), 0.25);
}

TEST(DictionarySyntax, UndefinedVariableIsAnError)
{
    const auto e = test::expectIOError([] { Dictionary::parse("a 1;\nb $nope;\n", "f"); });
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(contains(e.what(), "$nope"));
}

namespace
{
void writeText(const std::filesystem::path& p, const std::string& s) { std::ofstream(p) << s; }
} // namespace

TEST(DictionarySyntax, IncludeRelativeToIncludingFile)
{
    const TemporaryCase dirCase("include");
    const std::filesystem::path dir = dirCase.path();
    std::filesystem::create_directories(dir / "system");
    writeText(dir / "system" / "common", "Y 1e8;\nnu 0.3;\n");
    writeText(dir / "system" / "main", "#include \"common\"\nnu 0.25;\n#includeIfPresent \"absent\"\n");
    const Dictionary d = Dictionary::readFile(dir / "system" / "main");
    EXPECT_DOUBLE_EQ(d.get<double>("Y"), 1e8);
    EXPECT_DOUBLE_EQ(d.get<double>("nu"), 0.25); // later entry overrides the included one
}

TEST(DictionarySyntax, MissingIncludeIsAnError)
{
    const TemporaryCase dirCase("includeMissing");
    const std::filesystem::path dir = dirCase.path();
    writeText(dir / "main", "a 1;\n\n#include \"nothere\"\n");
    const auto e = test::expectIOError([&] { Dictionary::readFile(dir / "main"); });
    EXPECT_EQ(e.line(), 3);
    EXPECT_TRUE(contains(e.what(), "nothere"));
}

TEST(DictionarySyntax, IncludeEtcFindsCaseDicts)
{
    // etc/caseDicts/materials/silica ships with packFoam; PACKFOAM_ETC points at etc/.
    const Dictionary d = Dictionary::parse("#includeEtc \"caseDicts/materials/silica\"\n");
    EXPECT_TRUE(d.found("Y"));
}

TEST(DictionarySyntax, Remove)
{
    const Dictionary d = Dictionary::parse("a 1; b 2; c 3; d 4;\n#remove b\n#remove (c d)\n");
    EXPECT_TRUE(d.found("a"));
    EXPECT_FALSE(d.found("b"));
    EXPECT_FALSE(d.found("c"));
    EXPECT_FALSE(d.found("d"));
}

TEST(DictionarySyntax, InputModeMergeAndOverwrite)
{
    const int before = warningCount();
    const Dictionary merged = Dictionary::parse(R"(
        #inputMode merge
        s { a 1; b 2; }
        s { b 3; c 4; }
    )");
    EXPECT_EQ(warningCount(), before); // meant, so no warning
    EXPECT_EQ(merged.subDict("s").get<label>("a"), 1);
    EXPECT_EQ(merged.subDict("s").get<label>("b"), 3);
    EXPECT_EQ(merged.subDict("s").get<label>("c"), 4);

    const Dictionary over = Dictionary::parse(R"(
        #inputMode overwrite
        s { a 1; b 2; }
        s { b 3; }
    )");
    EXPECT_FALSE(over.subDict("s").found("a"));
    EXPECT_EQ(over.subDict("s").get<label>("b"), 3);

    const auto e = test::expectIOError([] { Dictionary::parse("#inputMode error\na 1;\na 2;\n", "f"); });
    EXPECT_EQ(e.line(), 3);
}

TEST(DictionarySyntax, DuplicateKeyWarnsAndLaterWins)
{
    const int before = warningCount();
    const Dictionary d = Dictionary::parse("a 1;\na 2;\n");
    EXPECT_EQ(warningCount(), before + 1);
    EXPECT_EQ(d.get<label>("a"), 2);
    EXPECT_EQ(d.size(), 1u);
}

TEST(DictionarySyntax, RegexKeys)
{
    const Dictionary d = Dictionary::parse("\"(small|large)-wall\" { mu 0.5; }\nsmall-large { mu 0.3; }\n");
    EXPECT_DOUBLE_EQ(d.subDict("small-wall").get<double>("mu"), 0.5);
    EXPECT_DOUBLE_EQ(d.subDict("small-large").get<double>("mu"), 0.3);
    EXPECT_FALSE(d.found("medium-wall"));
}

TEST(DictionarySyntax, FoamFileHeaderIsKeptAndNotReportedUnread)
{
    const Dictionary d = Dictionary::parse(
        "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\nendTime 1;\n");
    EXPECT_EQ(d.subDict("FoamFile").get<std::string>("object"), "controlDict");
    (void)d.get<double>("endTime");
    EXPECT_TRUE(d.unreadKeys().empty());
}

TEST(DictionarySyntax, UnreadKeysSuggestNearest)
{
    const Dictionary d = Dictionary::parse("nParticle 5000;\nseed 1;\nsub { used 1; typo 2; }\n");
    EXPECT_EQ(d.getOrDefault<label>("nParticles", 10), 10); // the typo hides the real key
    (void)d.get<label>("seed");
    (void)d.subDict("sub").get<label>("used");
    const auto unread = d.unreadKeys();
    ASSERT_EQ(unread.size(), 2u);
    EXPECT_EQ(unread[0], "nParticle");
    EXPECT_EQ(unread[1], "sub.typo");
    testing::internal::CaptureStderr();
    EXPECT_EQ(d.warnUnread(), 2);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_TRUE(contains(err, "did you mean 'nParticles'")) << err;
    EXPECT_TRUE(contains(err, "at line 1")) << err;
}

TEST(DictionarySyntax, SetAndRemoveProgrammatically)
{
    Dictionary d = Dictionary::parse("endTime 0.01;\nsub { a 1; }\n");
    d.set("endTime", 0.02);
    d.set("name", std::string("two words"));
    d.setFromText("g", "(0 0 -9.81)");
    d.setFromText("newSub", "{ x 1; }");
    d.subDictOrAdd("sub").set("b", label(2));
    EXPECT_DOUBLE_EQ(d.get<double>("endTime"), 0.02);
    EXPECT_EQ(d.get<std::string>("name"), "two words");
    EXPECT_EQ(d.get<vector>("g"), vector(0, 0, -9.81));
    EXPECT_EQ(d.subDict("newSub").get<label>("x"), 1);
    EXPECT_EQ(d.subDict("sub").get<label>("b"), 2);
    EXPECT_TRUE(d.remove("sub"));
    EXPECT_FALSE(d.found("sub"));
}
