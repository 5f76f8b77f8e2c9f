#include "token.H"
#include "error.H"

#include <cctype>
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
        case Type::word: return "word '" + text + "'";
        case Type::string: return "string \"" + text + "\"";
        case Type::number: return "number " + text;
        case Type::punctuation: return "'" + text + "'";
        case Type::variable: return "variable $" + text;
        case Type::directive: return "directive #" + text;
        case Type::dimensions: return "units [" + text + "]";
    }
    return text;
}

namespace
{

bool isDelimiter(char c)
{
    return std::isspace(static_cast<unsigned char>(c)) || c == ';' || c == '{' || c == '}'
        || c == '(' || c == ')' || c == '[' || c == ']' || c == '"' || c == '\'';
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
            char* end = nullptr;
            const double v = std::strtod(run.c_str(), &end);
            if (end != run.c_str() + run.size())
                fail("malformed number '" + run + "'", line);
            t.type = Token::Type::number;
            t.number = v;
            t.text = run;
            t.isInteger = run.find_first_of(".eE") == std::string::npos;
            out.push_back(t);
            continue;
        }

        t.type = Token::Type::word;
        t.text = run;
        out.push_back(t);
    }
    return out;
}

} // namespace packFoam
