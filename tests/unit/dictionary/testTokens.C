// Tokenizer: each token type and the line it was read on (the fact checked: the line
// numbers count newlines in the source, including those inside comments and strings).
#include "dictionary.H"
#include "testCase.H"

using namespace packFoam;

TEST(Tokens, TypesAndLines)
{
    const TokenList t = tokenize("a 1;\n/* two\nlines */ \"s t\" -2.5e-6 $x.y #include (\n) [um] {}", "t");
    ASSERT_EQ(t.size(), 12u);
    EXPECT_TRUE(t[0].isWord());
    EXPECT_EQ(t[0].line, 1);
    EXPECT_TRUE(t[1].isNumber());
    EXPECT_TRUE(t[1].isInteger);
    EXPECT_TRUE(t[2].isPunctuation(';'));
    EXPECT_EQ(t[3].type, Token::Type::string);
    EXPECT_EQ(t[3].text, "s t");
    EXPECT_EQ(t[3].line, 3);
    EXPECT_DOUBLE_EQ(t[4].number, -2.5e-6);
    EXPECT_FALSE(t[4].isInteger);
    EXPECT_EQ(t[5].type, Token::Type::variable);
    EXPECT_EQ(t[5].text, "x.y");
    EXPECT_EQ(t[6].type, Token::Type::directive);
    EXPECT_EQ(t[6].text, "include");
    EXPECT_TRUE(t[7].isPunctuation('('));
    EXPECT_TRUE(t[8].isPunctuation(')'));
    EXPECT_EQ(t[8].line, 4);
    EXPECT_EQ(t[9].type, Token::Type::dimensions);
    EXPECT_EQ(t[9].text, "um");
}

TEST(Tokens, LineCommentsAndWordsWithSlash)
{
    const TokenList t = tokenize("a/b c // comment ; {\nd", "t");
    ASSERT_EQ(t.size(), 3u);
    EXPECT_EQ(t[0].text, "a/b");
    EXPECT_EQ(t[2].text, "d");
    EXPECT_EQ(t[2].line, 2);
}

TEST(Tokens, EscapedQuotesInStrings)
{
    const TokenList t = tokenize(R"("say \"hi\"")", "t");
    ASSERT_EQ(t.size(), 1u);
    EXPECT_EQ(t[0].text, "say \"hi\"");
    EXPECT_EQ(t[0].spelling(), R"("say \"hi\"")");
}
