#include "token.H"
#include "error.H"

#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstdlib>

namespace packFoam
{

std::string Token::spelling() const
{
    switch (type)
    {
        case Type::string:
        {
            std::string s = "\"";
            for (char c : text)
            {
                if (c == '"' || c == '\\') s += '\\';
                s += c;
            }
            return s + "\"";
        }
        case Type::variable: return "$" + text;
        case Type::directive: return "#" + text;
        case Type::dimensions: return "[" + text + "]";
        default: return text;
    }
}

std::string Token::describe() const
{
    switch (type)
    {
        case Type::word: return "word '" + abbreviate(text) + "'";
        case Type::string: return "string \"" + abbreviate(text) + "\"";
        case Type::number: return "number " + abbreviate(text);
        case Type::punctuation: return "'" + text + "'";
        case Type::variable: return "variable $" + abbreviate(text);
        case Type::directive: return "directive #" + abbreviate(text);
        case Type::dimensions: return "units [" + abbreviate(text) + "]";
    }
    return abbreviate(text);
}

std::string abbreviate(const std::string& text, std::size_t maxChars)
{
    std::string out;
    const bool cut = text.size() > maxChars;
    const std::size_t n = cut ? maxChars : text.size();
    out.reserve(n + 3);
    for (std::size_t i = 0; i < n; ++i)
    {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        out += (c < 0x20 || c == 0x7f) ? '?' : char(c);
    }
    if (cut)
    {
        // Do not end inside a UTF-8 sequence.
        while (!out.empty() && (static_cast<unsigned char>(out.back()) & 0xC0) == 0x80) out.pop_back();
        if (!out.empty() && (static_cast<unsigned char>(out.back()) & 0xC0) == 0xC0) out.pop_back();
        out += "...";
    }
    return out;
}

namespace
{

// [+-] (digits [. digits] | . digits) [(e|E) [+-] digits]: the whole of `s`.
// `mantissaNonZero` tells whether a digit 1-9 comes before the exponent.
bool isNumberSpelling(const std::string& s, bool& mantissaNonZero)
{
    std::size_t i = 0;
    const std::size_t n = s.size();
    mantissaNonZero = false;
    auto digit = [&](std::size_t k) { return k < n && std::isdigit(static_cast<unsigned char>(s[k])); };
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t digits = 0;
    while (digit(i)) { mantissaNonZero = mantissaNonZero || s[i] != '0'; ++i; ++digits; }
    if (i < n && s[i] == '.')
    {
        ++i;
        while (digit(i)) { mantissaNonZero = mantissaNonZero || s[i] != '0'; ++i; ++digits; }
    }
    if (digits == 0) return false;
    if (i < n && (s[i] == 'e' || s[i] == 'E'))
    {
        ++i;
        if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
        if (!digit(i)) return false;
        while (digit(i)) ++i;
    }
    return i == n;
}

bool isDelimiter(char c)
{
    return std::isspace(static_cast<unsigned char>(c)) || c == ';' || c == '{' || c == '}'
        || c == '(' || c == ')' || c == '[' || c == ']' || c == '"' || c == '\'';
}

// A keyword that may be named in a message (doc/dictionary.md, include policy).
bool nameable(const std::string& w)
{
    if (w.empty() || w.size() > 64) return false;
    for (char c : w)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' || c == '+'
              || c == '<' || c == '>' || c == ',' || c == '|'))
            return false;
    return true;
}

} // namespace

TokenList tokenize(const std::string& s, const std::string& fileName)
{
    TokenList out;
    int line = 1;
    std::size_t i = 0;
    const std::size_t n = s.size();

    auto fail = [&](const std::string& msg, int atLine) -> void {
        throw FatalIOError(msg, fileName, atLine);
    };
    // The keyword whose value is being read (a word or string that starts an entry), named
    // in errors about numbers.
    auto currentKeyword = [&]() -> std::string {
        for (std::size_t k = out.size(); k-- > 0;)
        {
            const Token& p = out[k];
            const bool starts = k == 0 || out[k - 1].isPunctuation(';') || out[k - 1].isPunctuation('{')
                || out[k - 1].isPunctuation('}');
            if (starts && (p.type == Token::Type::word || p.type == Token::Type::string))
                return p.type == Token::Type::string || nameable(p.text) ? abbreviate(p.text) : std::string();
            if (p.isPunctuation(';') || p.isPunctuation('}')) break;
            if (out.size() - k > 64) break;
        }
        return "";
    };
    auto failNumber = [&](const std::string& msg, int atLine) -> void {
        throw FatalIOError(msg, fileName, atLine, currentKeyword());
    };

    while (i < n)
    {
        const char c = s[i];
        if (c == '\n') { ++line; ++i; continue; }
        if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }

        // Comments.
        if (c == '/' && i + 1 < n && s[i + 1] == '/')
        {
            while (i < n && s[i] != '\n') ++i;
            continue;
        }
        if (c == '/' && i + 1 < n && s[i + 1] == '*')
        {
            const int start = line;
            i += 2;
            bool closed = false;
            while (i < n)
            {
                if (s[i] == '*' && i + 1 < n && s[i + 1] == '/') { i += 2; closed = true; break; }
                if (s[i] == '\n') ++line;
                ++i;
            }
            if (!closed) fail("unterminated comment '/*' (no closing '*/' before end of file)", start);
            continue;
        }

        Token t;
        t.line = line;

        if (c == ';' || c == '{' || c == '}' || c == '(' || c == ')')
        {
            t.type = Token::Type::punctuation;
            t.text = std::string(1, c);
            out.push_back(t);
            ++i;
            continue;
        }
        if (c == ']') fail("']' without a matching '['", line);
        if (c == '[')
        {
            const std::size_t close = s.find_first_of("]\n;{}", i + 1);
            if (close == std::string::npos || s[close] != ']')
                fail("unterminated units '[' (expected ']' on the same line)", line);
            t.type = Token::Type::dimensions;
            std::string inside = s.substr(i + 1, close - i - 1);
            const auto b = inside.find_first_not_of(" \t");
            const auto e = inside.find_last_not_of(" \t");
            t.text = b == std::string::npos ? "" : inside.substr(b, e - b + 1);
            out.push_back(t);
            i = close + 1;
            continue;
        }
        if (c == '"')
        {
            const int start = line;
            ++i;
            bool closed = false;
            while (i < n)
            {
                if (s[i] == '\\' && i + 1 < n) { t.text += s[i + 1]; if (s[i + 1] == '\n') ++line; i += 2; continue; }
                if (s[i] == '"') { ++i; closed = true; break; }
                if (s[i] == '\n') ++line;
                t.text += s[i++];
            }
            if (!closed) fail("unterminated string (no closing '\"')", start);
            t.type = Token::Type::string;
            out.push_back(t);
            continue;
        }
        if (c == '\'') fail("single quotes are not dictionary syntax: use \"...\"", line);

        // Variables: $name, $:a.b, $..a, ${a.b}
        if (c == '$')
        {
            ++i;
            if (i < n && s[i] == '{')
            {
                const std::size_t close = s.find('}', i);
                if (close == std::string::npos) fail("unterminated '${'", line);
                t.text = s.substr(i + 1, close - i - 1);
                i = close + 1;
            }
            else
            {
                while (i < n && !isDelimiter(s[i])) t.text += s[i++];
            }
            if (t.text.empty()) fail("'$' without a variable name", line);
            t.type = Token::Type::variable;
            out.push_back(t);
            continue;
        }

        // Everything else: a run of non-delimiter characters. A '/' that starts a comment
        // ends the run.
        std::string run;
        while (i < n && !isDelimiter(s[i]))
        {
            if (s[i] == '/' && i + 1 < n && (s[i + 1] == '/' || s[i + 1] == '*')) break;
            run += s[i++];
        }

        if (run[0] == '#')
        {
            t.type = Token::Type::directive;
            t.text = run.substr(1);
            out.push_back(t);
            continue;
        }

        const bool looksNumeric = std::isdigit(static_cast<unsigned char>(run[0]))
            || ((run[0] == '-' || run[0] == '+' || run[0] == '.') && run.size() > 1
                && (std::isdigit(static_cast<unsigned char>(run[1]))
                    || (run[1] == '.' && run.size() > 2 && std::isdigit(static_cast<unsigned char>(run[2])))));
        if (looksNumeric)
        {
            bool mantissaNonZero = false;
            if (!isNumberSpelling(run, mantissaNonZero))
                failNumber("malformed number '" + abbreviate(run) + "' (OpenFOAM reads a token that starts"
                           " with a digit as a number; if it is text, quote it: \"" + abbreviate(run) + "\")", line);
            const double v = std::strtod(run.c_str(), nullptr);
            if (!std::isfinite(v))
                failNumber("number '" + abbreviate(run) + "' is out of range: beyond the largest double"
                     " (about 1.8e308)", line);
            if (mantissaNonZero && (v == 0 || std::fabs(v) < DBL_MIN))
                failNumber("number '" + abbreviate(run) + "' is out of range: not zero, but smaller in"
                     " magnitude than the smallest normal double (about 2.2e-308); write 0 if zero"
                     " is meant", line);
            t.type = Token::Type::number;
            t.number = v;
            t.text = run;
            t.isInteger = run.find_first_of(".eE") == std::string::npos;
            out.push_back(t);
            continue;
        }

        // A token starting with '.' is a number to OpenFOAM (`../x`, `./x`, `.x`: foamDictionary
        // stops), so packFoam refuses it too. (OpenFOAM's word also stops at '/' and takes a
        // leading sign as a token of its own: `a/b` is `a / b` to it, read without complaint;
        // packFoam reads one word there and quotes such values when it writes them.)
        if (run[0] == '.')
            failNumber("'" + abbreviate(run) + "' cannot be read by OpenFOAM (a token starting with '.'"
                       " is a number to it: foamDictionary stops with 'ill defined primitiveEntry'); quote it: \""
                       + abbreviate(run) + "\"", line);
        t.type = Token::Type::word;
        t.text = run;
        out.push_back(t);
    }
    return out;
}

} // namespace packFoam
