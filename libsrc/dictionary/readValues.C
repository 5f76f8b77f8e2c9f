#include "dictionary.H"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>

namespace packFoam
{

const char* const booleanWords = "yes no on off true false";

TokenStream::TokenStream(const TokenList& tokens, const std::string& file, const std::string& keyword,
                         int entryLine)
: tokens_(tokens), file_(file), keyword_(keyword), entryLine_(entryLine)
{}

const Token& TokenStream::peek() const
{
    if (eof()) fail("a value");
    return tokens_[pos_];
}

const Token& TokenStream::next()
{
    if (eof()) fail("a value");
    return tokens_[pos_++];
}

int TokenStream::line() const
{
    if (pos_ < tokens_.size()) return tokens_[pos_].line;
    if (!tokens_.empty()) return tokens_.back().line;
    return entryLine_;
}

void TokenStream::fail(const std::string& expected) const
{
    const std::string found = eof() ? "the end of the entry" : tokens_[pos_].describe();
    throw FatalIOError("expected " + expected + ", found " + found, file_, line(), keyword_);
}

void TokenStream::failAt(const Token& at, const std::string& message) const
{
    throw FatalIOError(message, file_, at.line, keyword_);
}

void TokenStream::expectPunctuation(char c)
{
    if (eof() || !tokens_[pos_].isPunctuation(c)) fail("'" + std::string(1, c) + "'");
    ++pos_;
}

void TokenStream::expectEnd() const
{
    if (!eof())
        failAt(tokens_[pos_], "unexpected " + tokens_[pos_].describe()
                                  + " after the value (a missing ';' between two entries?)");
}

namespace
{

// inf, nan, infinity (any case, any sign): words a user may mean as numbers.
bool isNonFiniteWord(const Token& t)
{
    if (!t.isWord()) return false;
    std::string w;
    for (char c : t.text) w += char(std::tolower(static_cast<unsigned char>(c)));
    if (!w.empty() && (w[0] == '-' || w[0] == '+')) w.erase(0, 1);
    return w == "inf" || w == "infinity" || w == "nan";
}

} // namespace

void readValue(TokenStream& ts, double& v)
{
    if (!ts.eof() && isNonFiniteWord(ts.peek()))
        ts.failAt(ts.peek(), "expected a number, found " + ts.peek().describe()
                                 + " (inf and nan are not accepted: a value must be a finite number)");
    if (ts.eof() || !ts.peek().isNumber()) ts.fail("a number");
    v = ts.next().number;
}

void readValue(TokenStream& ts, float& v)
{
    double d;
    if (!ts.eof() && ts.peek().isNumber())
    {
        const Token& t = ts.peek();
        if (std::fabs(t.number) > double(std::numeric_limits<float>::max())
            || (t.number != 0 && std::fabs(t.number) < double(std::numeric_limits<float>::min())))
            ts.failAt(t, "number " + abbreviate(t.text) + " is out of range for single precision"
                         " (about 1.2e-38 to 3.4e38 in magnitude, or 0)");
    }
    readValue(ts, d);
    v = float(d);
}

void readValue(TokenStream& ts, label& v)
{
    if (ts.eof() || !ts.peek().isNumber()) ts.fail("an integer");
    const Token& t = ts.peek();
    // 1e5 is accepted where it is exactly an integer (users write nParticles 1e5;).
    if (!t.isInteger && (std::floor(t.number) != t.number || std::abs(t.number) > 9.0e15))
        ts.fail("an integer");
    ts.next();
    v = t.isInteger ? 0 : label(t.number);
    if (t.isInteger)
    {
        try { v = std::stoll(t.text); }
        catch (...) { ts.failAt(t, "integer " + abbreviate(t.text) + " is out of range"); }
    }
}

void readValue(TokenStream& ts, int& v)
{
    label l;
    const Token* at = ts.eof() ? nullptr : &ts.peek();
    readValue(ts, l);
    if (l > std::numeric_limits<int>::max() || l < std::numeric_limits<int>::min())
        throw FatalIOError("integer " + std::to_string(l) + " is out of range (at most "
                               + std::to_string(std::numeric_limits<int>::max()) + " in magnitude)",
                           ts.file(), at ? at->line : ts.line(), ts.keyword());
    v = int(l);
}

void readValue(TokenStream& ts, bool& v)
{
    if (ts.eof() || !ts.peek().isWord()) ts.fail(std::string("a boolean (") + booleanWords + ")");
    const std::string& w = ts.peek().text;
    if (w == "yes" || w == "on" || w == "true") v = true;
    else if (w == "no" || w == "off" || w == "false") v = false;
    else ts.fail(std::string("a boolean (") + booleanWords + ")");
    ts.next();
}

void readValue(TokenStream& ts, std::string& v)
{
    if (ts.eof() || !(ts.peek().isWord() || ts.peek().type == Token::Type::string))
        ts.fail("a word or \"string\"");
    v = ts.next().text;
}

void readValue(TokenStream& ts, vector& v)
{
    ts.expectPunctuation('(');
    for (int i = 0; i < 3; ++i)
    {
        if (ts.eof() || !ts.peek().isNumber())
        {
            if (!ts.eof() && isNonFiniteWord(ts.peek()))
                ts.failAt(ts.peek(), "expected a number, found " + ts.peek().describe()
                                         + " (inf and nan are not accepted: a value must be a finite number)");
            ts.fail("a vector (x y z) with 3 numbers");
        }
        v[i] = ts.next().number;
    }
    if (ts.eof() || !ts.peek().isPunctuation(')')) ts.fail("')' closing a vector of 3 components");
    ts.next();
}

namespace
{

Token makeToken(Token::Type type, const std::string& text)
{
    Token t;
    t.type = type;
    t.text = text;
    return t;
}

Token numberToken(double v, int precision)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    Token t = makeToken(Token::Type::number, buf);
    t.number = v;
    t.isInteger = t.text.find_first_of(".eEn") == std::string::npos; // n: nan, inf
    return t;
}

} // namespace

TokenList toTokens(double v, int precision) { return {numberToken(v, precision)}; }

TokenList toTokens(label v)
{
    Token t = makeToken(Token::Type::number, std::to_string(v));
    t.number = double(v);
    t.isInteger = true;
    return {t};
}

TokenList toTokens(int v) { return toTokens(label(v)); }

TokenList toTokens(bool v) { return {makeToken(Token::Type::word, v ? "true" : "false")}; }

TokenList toTokens(const std::string& word)
{
    bool isWord = !word.empty();
    for (char c : word)
        if (std::isspace(static_cast<unsigned char>(c)) || c == ';' || c == '{' || c == '}' || c == '('
            || c == ')' || c == '[' || c == ']' || c == '"' || c == '\'' || c == '$' || c == '#')
            isWord = false;
    if (isWord && (std::isdigit(static_cast<unsigned char>(word[0])) || word[0] == '-' || word[0] == '.'
                   || word[0] == '+' || word.find('/') != std::string::npos))
        isWord = false;
    return {makeToken(isWord ? Token::Type::word : Token::Type::string, word)};
}

TokenList toTokens(const char* word) { return toTokens(std::string(word)); }

TokenList toTokens(const vector& v, int precision)
{
    TokenList out{makeToken(Token::Type::punctuation, "(")};
    for (int i = 0; i < 3; ++i) out.push_back(numberToken(v[i], precision));
    out.push_back(makeToken(Token::Type::punctuation, ")"));
    return out;
}

} // namespace packFoam
