#include "dictionaryParser.H"
#include "fileOps.H"
#include "messageStream.H"

#include <filesystem>

namespace packFoam
{
namespace parser
{

namespace
{

const std::vector<std::string> directives = {"include", "includeIfPresent", "includeEtc",
                                             "remove", "inputMode"};
const std::vector<std::string> inputModes = {"merge", "overwrite", "warn", "error", "protect",
                                             "default"};

class Parser
{
public:
    Parser(const TokenList& tokens, const std::string& file, State& state)
    : t_(tokens), file_(file), state_(state)
    {}

    // Entries until end of tokens (closeBrace false) or a matching '}' (true).
    void entries(Dictionary& dict, bool closeBrace, int openLine)
    {
        while (true)
        {
            if (pos_ >= t_.size())
            {
                if (closeBrace)
                    throw FatalIOError("unbalanced '{' opened at line " + std::to_string(openLine)
                                       + ": no matching '}' before end of file", file_, openLine);
                return;
            }
            const Token& tok = t_[pos_++];
            if (tok.isPunctuation('}'))
            {
                if (!closeBrace) throw FatalIOError("unbalanced '}': no '{' to close", file_, tok.line);
                return;
            }
            if (tok.isPunctuation(';')) continue; // a stray ';' is harmless
            if (tok.type == Token::Type::directive) { directive(dict, tok); continue; }
            if (tok.type == Token::Type::variable) { mergeVariable(dict, tok); continue; }
            if (tok.type == Token::Type::word || tok.type == Token::Type::string)
            {
                entry(dict, tok);
                continue;
            }
            throw FatalIOError("expected a keyword, found " + tok.describe(), file_, tok.line);
        }
    }

private:
    const Token& need(const std::string& what, int line)
    {
        if (pos_ >= t_.size())
            throw FatalIOError("expected " + what + ", found end of file", file_, line);
        return t_[pos_++];
    }

    void entry(Dictionary& dict, const Token& key)
    {
        if (key.isWord() && key.text.find('=') != std::string::npos)
            throw FatalIOError("'=' is not dictionary syntax: write 'keyword value;'", file_, key.line,
                               key.text);
        auto e = std::make_unique<Entry>();
        e->keyword = key.text;
        e->file = file_;
        e->line = key.line;
        e->isPattern = key.type == Token::Type::string;

        if (pos_ < t_.size() && t_[pos_].isPunctuation('{'))
        {
            const int openLine = t_[pos_].line;
            ++pos_;
            std::string scope = dict.name() + (dict.parent() ? "." : "::") + key.text;
            if (!dict.parent()) scope = dict.file() + "::" + key.text;
            e->dict = std::make_unique<Dictionary>(scope, file_, key.line);
            setParent(*e->dict, dict);
            entries(*e->dict, true, openLine);
            dict.addEntry(std::move(e), state_.inputMode);
            return;
        }

        // Primitive entry: tokens up to ';' at depth 0.
        TokenList value;
        int depth = 0;
        std::vector<int> openLines;
        int lastLine = key.line;
        while (true)
        {
            if (pos_ >= t_.size())
            {
                if (depth > 0)
                    throw FatalIOError("unbalanced '" + std::string(1, t_[std::size_t(openLines.back())].text[0])
                                       + "' opened at line " + std::to_string(t_[std::size_t(openLines.back())].line),
                                       file_, t_[std::size_t(openLines.back())].line, key.text);
                throw FatalIOError("missing ';' at the end of entry '" + key.text + "' (end of file reached)",
                                   file_, lastLine, key.text);
            }
            const Token& tok = t_[pos_];
            if (depth == 0 && tok.isPunctuation(';')) { ++pos_; break; }
            if (depth == 0 && tok.isPunctuation('}'))
                throw FatalIOError("missing ';' before '}' (entry '" + key.text + "')", file_, tok.line,
                                   key.text);
            if (tok.isPunctuation('(') || tok.isPunctuation('{')) { ++depth; openLines.push_back(int(pos_)); }
            if (tok.isPunctuation(')') || tok.isPunctuation('}'))
            {
                if (depth == 0)
                    throw FatalIOError("unbalanced '" + tok.text + "'", file_, tok.line, key.text);
                const char open = t_[std::size_t(openLines.back())].text[0];
                if ((open == '(') != tok.isPunctuation(')'))
                    throw FatalIOError("'" + tok.text + "' does not match '" + std::string(1, open)
                                       + "' opened at line " + std::to_string(t_[std::size_t(openLines.back())].line),
                                       file_, tok.line, key.text);
                --depth;
                openLines.pop_back();
            }
            // foamDictionary silently merges two entries when a ';' is missing mid-file;
            // packFoam refuses: a word that starts a new line after a complete value at
            // depth 0 is the next keyword.
            if (depth == 0 && !value.empty() && tok.line > lastLine
                && (tok.isWord() || tok.type == Token::Type::directive) && !tok.isPunctuation('('))
            {
                throw FatalIOError("missing ';' at the end of entry '" + key.text + "' (line "
                                   + std::to_string(lastLine) + "): found " + tok.describe()
                                   + " on the next line", file_, lastLine, key.text);
            }
            if (value.empty() && tok.isWord() && tok.text == "=")
                throw FatalIOError("'=' is not dictionary syntax: write 'keyword value;'", file_, tok.line,
                                   key.text);
            if (tok.type == Token::Type::directive)
                throw FatalIOError("directive #" + tok.text + " is not allowed inside a value", file_,
                                   tok.line, key.text);
            value.push_back(tok);
            lastLine = tok.line;
            ++pos_;
        }

        // `key $subDict;` copies a dictionary.
        if (value.size() == 1 && value[0].type == Token::Type::variable)
        {
            const Entry* ref = dict.findScoped(value[0].text);
            if (ref && ref->isDict())
            {
                ref->read = true;
                e->dict = std::make_unique<Dictionary>(*ref->dict);
                e->dict->markCopied();
                setParent(*e->dict, dict);
                dict.addEntry(std::move(e), state_.inputMode);
                return;
            }
        }
        e->tokens = expandValue(dict, value, file_, key.text);
        dict.addEntry(std::move(e), state_.inputMode);
    }

    void mergeVariable(Dictionary& dict, const Token& tok)
    {
        const Entry* ref = dict.findScoped(tok.text);
        if (!ref) throw FatalIOError("undefined variable $" + tok.text, file_, tok.line);
        if (!ref->isDict())
            throw FatalIOError("$" + tok.text + " at keyword position must name a dictionary", file_, tok.line);
        ref->read = true;
        const Dictionary copy(*ref->dict);
        for (const auto& sub : copy.entries())
        {
            auto e = std::make_unique<Entry>();
            e->keyword = sub->keyword;
            e->file = sub->file;
            e->line = sub->line;
            e->isPattern = sub->isPattern;
            e->tokens = sub->tokens;
            e->copied = true;
            if (sub->dict) { e->dict = std::make_unique<Dictionary>(*sub->dict); e->dict->markCopied(); setParent(*e->dict, dict); }
            dict.addEntry(std::move(e), "merge");
        }
        if (pos_ < t_.size() && t_[pos_].isPunctuation(';')) ++pos_;
    }

    void directive(Dictionary& dict, const Token& tok)
    {
        const std::string& name = tok.text;
        if (name == "include" || name == "includeIfPresent" || name == "includeEtc")
        {
            const Token& arg = need("a file name after #" + name, tok.line);
            if (arg.type != Token::Type::string && arg.type != Token::Type::word)
                throw FatalIOError("#" + name + " expects a file name in quotes, found " + arg.describe(),
                                   file_, arg.line);
            std::filesystem::path path;
            if (name == "includeEtc")
            {
                path = etcDirectory() / arg.text;
            }
            else
            {
                std::string text;
                try { text = expandEnv(arg.text); }
                catch (const FatalError& e) { throw FatalIOError(e.message(), file_, arg.line); }
                path = text;
                if (path.is_relative())
                {
                    const std::filesystem::path here(file_);
                    path = (here.has_parent_path() ? here.parent_path() : std::filesystem::path(".")) / path;
                }
            }
            if (!std::filesystem::is_regular_file(path))
            {
                if (name == "includeIfPresent") return;
                throw FatalIOError("cannot open #" + name + " file " + path.string(), file_, arg.line);
            }
            if (state_.includeDepth > 32)
                throw FatalIOError("#include nested deeper than 32 (recursive include?)", file_, arg.line);
            const std::string text = readFile(path);
            const TokenList inc = tokenize(text, path.string());
            ++state_.includeDepth;
            Parser sub(inc, path.string(), state_);
            sub.entries(dict, false, 0);
            --state_.includeDepth;
            return;
        }
        if (name == "remove")
        {
            const Token& arg = need("a keyword or (list) after #remove", tok.line);
            if (arg.isPunctuation('('))
            {
                while (true)
                {
                    const Token& k = need("')' closing #remove's list", arg.line);
                    if (k.isPunctuation(')')) break;
                    dict.remove(k.text);
                }
            }
            else
            {
                dict.remove(arg.text);
            }
            return;
        }
        if (name == "inputMode")
        {
            const Token& arg = need("a mode after #inputMode", tok.line);
            std::string mode = arg.text;
            if (mode == "default") mode = "warn";
            bool ok = false;
            for (const auto& m : inputModes) ok = ok || m == arg.text;
            if (!ok)
            {
                std::string list;
                for (const auto& m : inputModes) list += " " + m;
                throw FatalIOError("unknown #inputMode '" + arg.text + "'; valid modes:" + list, file_, arg.line);
            }
            state_.inputMode = mode;
            return;
        }
        std::string list;
        for (const auto& d : directives) list += " #" + d;
        const std::string near = nearestWord(name, directives);
        throw FatalIOError("unknown directive #" + name + (near.empty() ? "" : " (did you mean #" + near + "?)")
                           + "; valid directives:" + list, file_, tok.line);
    }

    static void setParent(Dictionary& child, const Dictionary& parent) { child.setParent(&parent); }

    const TokenList& t_;
    std::size_t pos_ = 0;
    std::string file_;
    State& state_;
};

} // namespace

TokenList expandValue(const Dictionary& dict, const TokenList& tokens, const std::string& file,
                      const std::string& keyword)
{
    TokenList out;
    for (const Token& tok : tokens)
    {
        if (tok.type != Token::Type::variable) { out.push_back(tok); continue; }
        const Entry* ref = dict.findScoped(tok.text);
        if (!ref) throw FatalIOError("undefined variable $" + tok.text, file, tok.line, keyword);
        if (ref->isDict())
            throw FatalIOError("$" + tok.text + " is a dictionary; it can only stand alone as a value",
                               file, tok.line, keyword);
        ref->read = true;
        for (Token t : ref->tokens)
        {
            t.line = tok.line; // errors point at the use, not the definition
            out.push_back(t);
        }
    }
    return out;
}

void parseEntries(Dictionary& dict, const TokenList& tokens, const std::string& file, State& state)
{
    Parser p(tokens, file, state);
    p.entries(dict, false, 0);
}

} // namespace parser
} // namespace packFoam
