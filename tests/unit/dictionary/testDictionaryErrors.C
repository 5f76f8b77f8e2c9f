// Each kind of malformed input: the error names the right line (counted by hand in the
// source text below) and says what was expected. The first group is what foamDictionary
// also rejects; the second what it lets through and packFoam refuses (doc/dictionary.md).
#include "dictionary.H"
#include "testCase.H"

using namespace packFoam;
using packFoam::test::contains;
using packFoam::test::expectIOError;

namespace
{
FatalIOError parseError(const std::string& text)
{
    return expectIOError([&] { Dictionary::parse(text, "system/testDict"); });
}
} // namespace

TEST(DictionaryErrors, UnbalancedBrace)
{
    const auto e = parseError("a 1;\nsub\n{\n  b 2;\n");
    EXPECT_EQ(e.line(), 3);
    EXPECT_TRUE(contains(e.what(), "unbalanced '{'"));
    EXPECT_TRUE(contains(e.what(), "system/testDict"));
    const auto e2 = parseError("a 1;\n}\n");
    EXPECT_EQ(e2.line(), 2);
}

TEST(DictionaryErrors, UnbalancedParenthesis)
{
    const auto e = parseError("a 1;\nb (1 2\n  3;\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(contains(e.what(), "unbalanced '('"));
    const auto e2 = parseError("a 1;\nb 1 2);\n");
    EXPECT_EQ(e2.line(), 2);
    EXPECT_EQ(e2.keyword(), "b");
}

TEST(DictionaryErrors, MissingSemicolonAtEndOfFile)
{
    const auto e = parseError("a 1;\nb 2");
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(contains(e.what(), "missing ';'"));
}

TEST(DictionaryErrors, MissingSemicolonBeforeBrace)
{
    const auto e = parseError("s\n{\n    a 1;\n    b 2\n}\n");
    EXPECT_EQ(e.line(), 5);
    EXPECT_TRUE(contains(e.what(), "missing ';' before '}'"));
}

TEST(DictionaryErrors, MissingSemicolonMidFile)
{
    // foamDictionary merges these two entries into `a 1 b 2;`; packFoam refuses.
    const auto e = parseError("x 0;\na 1\nb 2;\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.keyword(), "a");
    EXPECT_TRUE(contains(e.what(), "missing ';'"));
}

TEST(DictionaryErrors, UnterminatedString)
{
    const auto e = parseError("a 1;\nb \"open\n\nc 3;\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(contains(e.what(), "unterminated string"));
}

TEST(DictionaryErrors, UnterminatedComment)
{
    const auto e = parseError("a 1;\n\n/* never closed\nb 2;\n");
    EXPECT_EQ(e.line(), 3);
    EXPECT_TRUE(contains(e.what(), "unterminated comment"));
}

TEST(DictionaryErrors, MalformedNumber)
{
    const auto e = parseError("a 1;\nb 1.5e;\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(contains(e.what(), "malformed number '1.5e'"));
}

TEST(DictionaryErrors, EqualsSign)
{
    const auto e = parseError("a 1;\nb = 2;\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(contains(e.what(), "'='"));
    const auto e2 = parseError("a 1;\n\nb=2;\n");
    EXPECT_EQ(e2.line(), 3);
}

TEST(DictionaryErrors, DimensionSetOfWrongLength)
{
    const Dictionary d = Dictionary::parse("a 1;\nY [1 -1 -2 0] 1e8;\n", "f");
    const auto e = expectIOError([&] { d.getDimensioned<double>("Y", dimPressure); });
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(contains(e.what(), "5 or 7"));
}

TEST(DictionaryErrors, UnknownDirective)
{
    const auto e = parseError("a 1;\n#inclde \"x\"\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(contains(e.what(), "did you mean #include"));
}

TEST(DictionaryErrors, MissingKeywordNamesDictionaryAndSuggests)
{
    const Dictionary d = Dictionary::parse("endTme 1;\n", "system/controlDict");
    const auto e = expectIOError([&] { d.get<double>("endTime"); });
    EXPECT_EQ(e.keyword(), "endTime");
    EXPECT_TRUE(contains(e.what(), "did you mean 'endTme'"));
    EXPECT_TRUE(contains(e.what(), "system/controlDict"));
}

TEST(DictionaryErrors, WrongTypeNamesLineAndWhatWasFound)
{
    const Dictionary d = Dictionary::parse("a 1;\n\nnParticles many;\nflag maybe;\nv (1 2);\n", "f");
    auto e = expectIOError([&] { d.get<label>("nParticles"); });
    EXPECT_EQ(e.line(), 3);
    EXPECT_TRUE(contains(e.what(), "expected an integer, found word 'many'"));
    e = expectIOError([&] { d.get<bool>("flag"); });
    EXPECT_EQ(e.line(), 4);
    EXPECT_TRUE(contains(e.what(), "yes no on off true false"));
    e = expectIOError([&] { d.get<vector>("v"); });
    EXPECT_EQ(e.line(), 5);
    e = expectIOError([&] { d.get<label>("a"); (void)d.get<double>("v"); });
    EXPECT_EQ(e.line(), 5);
}

TEST(DictionaryErrors, NonIntegerForInteger)
{
    const Dictionary d = Dictionary::parse("n 2.5;\n", "f");
    const auto e = expectIOError([&] { d.get<label>("n"); });
    EXPECT_TRUE(contains(e.what(), "an integer"));
}

TEST(DictionaryErrors, ExtraTokensAfterValue)
{
    const Dictionary d = Dictionary::parse("a 1 2;\n", "f");
    const auto e = expectIOError([&] { d.get<double>("a"); });
    EXPECT_EQ(e.line(), 1);
    EXPECT_TRUE(contains(e.what(), "after the value"));
}

TEST(DictionaryErrors, WordChoiceListsValidChoices)
{
    const Dictionary d = Dictionary::parse("\nwriteControl timeStpe;\n", "system/controlDict");
    const auto e = expectIOError([&] {
        d.getWord("writeControl", {"timeStep", "runTime", "adjustableRunTime", "clockTime"});
    });
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(contains(e.what(), "did you mean 'timeStep'"));
    EXPECT_TRUE(contains(e.what(), "timeStep runTime adjustableRunTime clockTime"));
}

TEST(DictionaryErrors, CountedListOfWrongLength)
{
    const Dictionary d = Dictionary::parse("l 3(1 2);\n", "f");
    const auto e = expectIOError([&] { d.get<std::vector<double>>("l"); });
    EXPECT_TRUE(contains(e.what(), "3 entries"));
}

TEST(DictionaryErrors, SubDictExpectedButValueFound)
{
    const Dictionary d = Dictionary::parse("\ndistribution binary;\n", "system/initPackDict");
    const auto e = expectIOError([&] { d.subDict("distribution"); });
    EXPECT_EQ(e.line(), 2);
    EXPECT_TRUE(contains(e.what(), "sub-dictionary"));
}
