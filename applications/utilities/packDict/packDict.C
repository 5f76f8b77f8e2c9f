// packDict: read, query and edit OpenFOAM-format dictionaries from scripts
// (packFoam's foamDictionary).
//
//   packDict system/controlDict                          print it, macros and includes expanded
//   packDict system/controlDict -entry endTime           endTime 0.01;
//   packDict system/controlDict -entry endTime -value    0.01
//   packDict system/controlDict -keywords                the top-level keywords
//   packDict system/controlDict -entry endTime -set 0.02 change an existing entry
//   packDict constant/g -entry a/b -add '(0 0 -9.81)'    add (or replace) an entry
//   packDict system/controlDict -entry purgeWrite -remove
//   packDict system/sweepDict -entry axes/p/values -items   each item of a list, one a line
//
// A value given to -set or -add is data: exactly one value, as the dictionary grammar
// (token.H) reads it: one word, number, "string" or $variable, one balanced ( ... ) list
// or one { ... } dictionary, optionally with units [ ... ] before or after it
// (`2e-5 [s]`, `(40 40 60) [um]`, and OpenFOAM's old `nu [0 2 -1 0 0 0 0] 1e-6` after
// the keyword nu). Anything else ('0.01; writeFormat ascii', '3;touch',
// '1 2') is refused, naming the value: a ';' cannot smuggle in entries of its own. The
// value is written back in the tokenizer's spelling (comments and line breaks dropped).
// -value prints a value that is one "string" without its quotes (the string itself);
// -items prints each item of a ( ... ) list entry on its own line, as -set takes it back
// ("strings" quoted; an item followed by units keeps them: `2e-5 [s]`); -items -value
// prints a string item without its quotes (a list of commands or words for a script).
//
// Scoped keys use '/' or '.': functions/rdf/type, functions.rdf.type. An edit is written
// back atomically with the file's own FoamFile header. -set refuses a key that does not
// exist (a typo in a sweep script must not add a new, unused entry): use -add for that.
// An edit of an entry that sits on one line is made in the text itself, so comments,
// $macros and #includes elsewhere stay as they were (and an entry that copies the edited
// one, small { $large; }, follows it); any other edit rewrites the file as read, i.e. with
// $macros and #include expanded (and comments dropped).
// Errors go to stderr with exit status 1.

#include "application.H"
#include "dictionary.H"
#include "error.H"
#include "fileOps.H"

#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

using namespace packFoam;

namespace
{

std::vector<std::string> splitScoped(const Dictionary& top, const std::string& key)
{
    if (top.findEntry(key)) return {key};
    std::vector<std::string> parts;
    std::string part;
    const char sep = key.find('/') != std::string::npos ? '/' : '.';
    for (char c : key)
    {
        if (c == sep) { if (!part.empty()) parts.push_back(part); part.clear(); }
        else part += c;
    }
    if (!part.empty()) parts.push_back(part);
    if (parts.empty()) throw FatalError("-entry '" + key + "' names no keyword");
    return parts;
}

std::string joinScope(const std::vector<std::string>& parts, std::size_t n)
{
    std::string s;
    for (std::size_t i = 0; i < n; ++i) s += (i ? "/" : "") + parts[i];
    return s;
}

// The dictionary holding the last part; create missing levels if `create`.
Dictionary* parentOf(Dictionary& top, const std::vector<std::string>& parts, bool create)
{
    Dictionary* d = &top;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i)
    {
        const Entry* e = d->findEntry(parts[i]);
        if (!e)
        {
            if (!create)
            {
                const std::string near = nearestWord(parts[i], d->keys());
                throw FatalError("keyword '" + joinScope(parts, i + 1) + "' is undefined in "
                                 + top.file() + (near.empty() ? "" : " (did you mean '" + joinScope(parts, i) + (i ? "/" : "") + near + "'?)"));
            }
            d = &d->subDictOrAdd(parts[i]);
            continue;
        }
        if (!e->isDict())
            throw FatalError("'" + joinScope(parts, i + 1) + "' in " + top.file()
                             + " is a value, not a sub-dictionary");
        d = &d->subDict(parts[i]);
    }
    return d;
}

std::string valueText(const Entry& e)
{
    std::ostringstream os;
    if (e.isDict())
    {
        os << "{\n";
        e.dict->write(os, 1);
        os << "}";
        return os.str();
    }
    // Write through a scratch dictionary so spacing matches the writer's.
    Dictionary scratch;
    scratch.setTokens(e.keyword, e.tokens);
    std::string s = scratch.str();
    // "keyword<pad>value;\n" -> "value"
    std::size_t pos = e.keyword.size();
    while (pos < s.size() && s[pos] == ' ') ++pos;
    s = s.substr(pos);
    while (!s.empty() && (s.back() == '\n' || s.back() == ';')) s.pop_back();
    return s;
}

// The file's own header text (banner comment, FoamFile { ... } and the separator line
// after it), verbatim; "" if it has none that can be cut out safely.
std::string originalHeader(const std::string& text)
{
    const auto at = text.find("FoamFile");
    if (at == std::string::npos) return "";
    const auto open = text.find('{', at);
    const auto close = text.find('}', at);
    if (open == std::string::npos || close == std::string::npos || close < open) return "";
    if (text.find('{', open + 1) < close) return ""; // nested braces: not a plain header
    std::size_t end = text.find('\n', close);
    end = end == std::string::npos ? text.size() : end + 1;
    // Keep blank lines and a "// * * *" separator that follow.
    while (end < text.size())
    {
        std::size_t next = text.find('\n', end);
        next = next == std::string::npos ? text.size() : next + 1;
        const std::string line = text.substr(end, next - end);
        const auto b = line.find_first_not_of(" \t\r\n");
        if (b != std::string::npos && line.compare(b, 4, "// *") != 0) break;
        end = next;
        if (b != std::string::npos) break; // the separator: stop after it
    }
    std::string h = text.substr(0, end);
    if (h.size() < 2 || h.compare(h.size() - 2, 2, "\n\n") != 0) h += "\n";
    return h;
}

void writeBack(const Dictionary& dict, const std::filesystem::path& file)
{
    const std::string original = readFile(file);
    std::string header = dict.findDict("FoamFile") ? originalHeader(original) : std::string();
    if (header.empty() && dict.findDict("FoamFile"))
    {
        const Dictionary& h = dict.subDict("FoamFile");
        header = foamFileHeader(h.getOrDefault<std::string>("class", "dictionary"),
                                h.getOrDefault<std::string>("object", file.filename().string()),
                                h.getOrDefault<std::string>("location", ""),
                                h.getOrDefault<std::string>("format", "ascii"));
    }
    std::string body = dict.str();
    while (!body.empty() && body.back() == '\n') body.pop_back();
    std::string text = header + body + "\n";
    if (!header.empty())
        text += "\n\n// ************************************************************************* //\n";
    writeFileAtomic(file, text);
}


// Edit the file's text in place when the entry sits on one line of this file: replace
// its value (or drop the line), keeping comments, $macros and #includes elsewhere. Used
// only if the edited text parses and holds the edited entry as the edited dictionary does
// (or lacks it, for a removal); entries that copy it through a $macro (small { $large; })
// follow it, as the text says they should, and a note says so. Returns false (the caller
// rewrites the whole file) otherwise.
bool editInPlace(const std::filesystem::path& file, const Entry& e, const std::string* newValue,
                 Dictionary& expected, const std::vector<std::string>& parts)
{
    if (e.isDict() || e.line <= 0 || e.isPattern || e.copied) return false; // a copy's line is its original's
    std::error_code ec;
    if (!std::filesystem::equivalent(std::filesystem::path(e.file), file, ec)) return false;
    for (const Token& t : e.tokens)
        if (t.line != e.line) return false;
    const std::string text = readFile(file);
    std::size_t begin = 0;
    for (int l = 1; l < e.line; ++l)
    {
        begin = text.find('\n', begin);
        if (begin == std::string::npos) return false;
        ++begin;
    }
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(begin, end - begin);
    const std::size_t kw = line.find_first_not_of(" \t");
    if (kw == std::string::npos || line.compare(kw, e.keyword.size(), e.keyword) != 0) return false;
    const std::size_t afterKw = kw + e.keyword.size();
    if (afterKw >= line.size() || (line[afterKw] != ' ' && line[afterKw] != '\t')) return false;
    const std::size_t semi = line.find(';', afterKw);
    if (semi == std::string::npos) return false;
    std::string edited;
    if (newValue)
    {
        const std::size_t v = line.find_first_not_of(" \t", afterKw);
        edited = text.substr(0, begin) + line.substr(0, v) + *newValue + line.substr(semi)
            + text.substr(end);
    }
    else
    {
        edited = text.substr(0, begin) + text.substr(std::min(text.size(), end + 1));
    }
    try
    {
        Dictionary check = Dictionary::parse(edited, file.string());
        if (check.str() != expected.str())
        {
            Dictionary* a = parentOf(check, parts, false);
            Dictionary* b = parentOf(expected, parts, false);
            const Entry* x = a ? a->findEntry(parts.back()) : nullptr;
            const Entry* y = b ? b->findEntry(parts.back()) : nullptr;
            if (bool(x) != bool(y) || (x && (x->isDict() || valueText(*x) != valueText(*y)))) return false;
            std::cerr << "packDict: note: " << file.string() << ": entries that copy '" << joinScope(parts, parts.size())
                      << "' through a $macro follow the edit\n";
        }
    }
    catch (const FatalError&)
    {
        return false;
    }
    writeFileAtomic(file, edited);
    return true;
}


// The text of tokens [b, e) as the dictionary writes them: one space between tokens,
// none after '(' or before ')' and ';'.
std::string joinTokens(const TokenList& t, std::size_t b, std::size_t e)
{
    std::string s;
    for (std::size_t i = b; i < e; ++i)
    {
        if (i > b && !t[i - 1].isPunctuation('(') && !t[i].isPunctuation(')') && !t[i].isPunctuation(';'))
            s += ' ';
        s += t[i].spelling();
    }
    return s;
}

// The end (one past) of the item starting at t[i]: one token, or a balanced ( ... ) or
// { ... } group. FatalError (through `bad`) for a close without an open, a mismatched
// close, a group left open, or a ';' directly inside a ( ... ) list.
template<class Bad>
std::size_t itemEnd(const TokenList& t, std::size_t i, Bad bad)
{
    if (t[i].isPunctuation(';')) bad("';' ends an entry; it cannot be part of a value");
    if (t[i].isPunctuation(')') || t[i].isPunctuation('}')) bad("'" + t[i].text + "' closes nothing");
    if (t[i].type == Token::Type::directive) bad("directive #" + t[i].text + " is not a value");
    if (!t[i].isPunctuation('(') && !t[i].isPunctuation('{')) return i + 1;
    std::vector<char> open;
    for (std::size_t j = i; j < t.size(); ++j)
    {
        const Token& k = t[j];
        if (k.type == Token::Type::directive) bad("directive #" + k.text + " is not allowed inside a value");
        if (k.isPunctuation('(') || k.isPunctuation('{')) { open.push_back(k.text[0]); continue; }
        if (k.isPunctuation(';') && open.back() == '(')
            bad("';' inside a ( ... ) list (a list holds values, not entries)");
        if (k.isPunctuation(')') || k.isPunctuation('}'))
        {
            if ((open.back() == '(') != k.isPunctuation(')'))
                bad("'" + k.text + "' does not match '" + std::string(1, open.back()) + "'");
            open.pop_back();
            if (open.empty()) return j + 1;
        }
    }
    bad("'" + std::string(1, open.back()) + "' is not closed");
    return t.size();
}

const char* const allowedValues =
    "a value is one word, number, \"string\" or $variable, one ( ... ) list or one { ... } "
    "dictionary, optionally with units [ ... ] before or after it (2e-5 [s], (40 40 60) [um])";

// Check that `text` is exactly one value of entry `key` of `file` and return it as the
// tokenizer spells it; FatalError naming the value and what a value may be otherwise.
std::string checkedValue(const std::string& text, const std::string& key, const std::string& leaf,
                         const std::string& file)
{
    auto bad = [&](const std::string& why) {
        throw FatalError("refusing value '" + text + "' for '" + key + "' in " + file + ": " + why
                         + "; " + allowedValues);
    };
    TokenList t;
    try { t = tokenize(text, "<value>"); }
    catch (const FatalError& e) { bad(e.message()); }
    if (t.empty()) bad("it is empty");
    std::size_t i = 0;
    // OpenFOAM's old form repeats the keyword: nu nu [0 2 -1 0 0 0 0] 1e-6;
    if (t.size() >= 3 && t[0].isWord() && t[0].text == leaf && t[1].type == Token::Type::dimensions) i = 1;
    const bool unitsBefore = t[i].type == Token::Type::dimensions;
    if (unitsBefore && t.size() == i + 1) return joinTokens(t, 0, t.size()); // dimensions [0 1 -2 0 0 0 0];
    if (unitsBefore) ++i;
    const bool isDict = t[i].isPunctuation('{');
    if (isDict && unitsBefore) bad("units cannot go with a { ... } dictionary");
    i = itemEnd(t, i, bad);
    if (i < t.size() && !unitsBefore && !isDict && t[i].type == Token::Type::dimensions) ++i;
    if (i < t.size())
        bad("it is more than one value (" + t[i].describe() + " follows '" + joinTokens(t, 0, i) + "')");
    return joinTokens(t, 0, t.size());
}

// The items of list entry `e` (tokens "( ... )"): one token or balanced group each, with
// the units token that follows an item attached to it.
std::vector<std::pair<std::size_t, std::size_t>> listItems(const Entry& e, const std::string& key,
                                                           const std::string& file)
{
    const TokenList& t = e.tokens;
    auto bad = [&](const std::string& why) {
        throw FatalError("'" + key + "' in " + file + " is not a list ( ... ) of values: " + why);
    };
    if (e.isDict()) bad("it is a sub-dictionary");
    if (t.empty() || !t[0].isPunctuation('(')) bad("it does not start with '('");
    if (itemEnd(t, 0, bad) != t.size()) bad("something follows its closing ')'");
    std::vector<std::pair<std::size_t, std::size_t>> items;
    for (std::size_t i = 1; i + 1 < t.size();)
    {
        std::size_t j = itemEnd(t, i, bad);
        if (j + 1 < t.size() && t[j].type == Token::Type::dimensions) ++j;
        items.emplace_back(i, j);
        i = j;
    }
    return items;
}

} // namespace

int main(int argc, char* argv[])
{
    argList args("packDict", "Reads, queries and edits an OpenFOAM-format dictionary");
    args.noTimeOptions();
    args.removeOption("noFunctionObjects");
    args.noBanner();
    args.addArgument("FILE", "the dictionary file (relative to the -case directory if one is given)");
    args.addOption("entry", "KEY", "the entry to act on; scoped as a/b or a.b");
    args.addBoolOption("value", "print the value only (with -entry)");
    args.addBoolOption("keywords", "list the keywords (of -entry's sub-dictionary)");
    args.addBoolOption("items", "print each item of a list entry on its own line (with -entry)");
    args.addOption("set", "VALUE", "set an existing entry (with -entry)");
    args.addOption("add", "VALUE", "add or replace an entry (with -entry)");
    args.addBoolOption("remove", "remove an entry (with -entry)");
    args.addBoolOption("expand", "print the dictionary with macros and includes expanded");
    args.addNote("Edits are written back atomically with the file's FoamFile header;\n"
                 "-dry-run checks an edit and prints the result instead of writing it.\n"
                 "-case DIR: a relative FILE is read in DIR, as OpenFOAM's foamDictionary does "
                 "(packDict -case run/c1 system/controlDict is run/c1/system/controlDict); an absolute "
                 "FILE is used as it is. Without -case, FILE is relative to the current directory.");

    return runApplication(args, argc, argv, [](const argList& args) {
        // -case DIR: a relative FILE is the case's file (DIR as spelled, so messages name
        // the path the user would write).
        const std::filesystem::path given = args.argument(0);
        const std::filesystem::path file =
            args.found("case") && given.is_relative() ? std::filesystem::path(args.get("case")) / given : given;
        Dictionary dict = Dictionary::readFile(file);

        const int edits = int(args.found("set")) + int(args.found("add")) + int(args.found("remove"));
        if (edits > 1) throw FatalError("packDict: use one of -set, -add, -remove at a time");
        if (edits && !args.found("entry"))
            throw FatalError("packDict: -set, -add and -remove need -entry KEY");
        if ((args.found("value") || args.found("items")) && !args.found("entry"))
            throw FatalError(std::string("packDict: ") + (args.found("items") ? "-items" : "-value")
                             + " needs -entry KEY");
        if (args.found("items") && edits) throw FatalError("packDict: -items does not go with -set, -add, -remove");

        if (!args.found("entry"))
        {
            if (args.found("keywords"))
            {
                for (const auto& k : dict.keys())
                    if (k != "FoamFile") std::cout << k << "\n";
                return 0;
            }
            std::cout << dict.str();
            return 0;
        }

        const std::string key = args.get("entry");
        const std::vector<std::string> parts = splitScoped(dict, key);

        if (edits)
        {
            Dictionary* parent = parentOf(dict, parts, args.found("add"));
            const std::string& leaf = parts.back();
            // The entry as it is in the file (for an in-place edit).
            std::unique_ptr<Entry> before;
            if (const Entry* e = parent->findEntry(leaf); e && !e->isDict())
            {
                before = std::make_unique<Entry>();
                before->keyword = e->keyword;
                before->file = e->file;
                before->line = e->line;
                before->isPattern = e->isPattern;
                before->tokens = e->tokens;
                before->copied = e->copied;
            }
            if (args.found("remove"))
            {
                if (!parent->findEntry(leaf))
                {
                    const std::string near = nearestWord(leaf, parent->keys());
                    throw FatalError("cannot remove '" + key + "': no such entry in " + file.string()
                                     + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
                }
                parent->remove(leaf);
            }
            else if (args.found("set"))
            {
                if (!parent->findEntry(leaf))
                {
                    const std::string near = nearestWord(leaf, parent->keys());
                    throw FatalError("cannot set '" + key + "': no such entry in " + file.string()
                                     + (near.empty() ? "" : " (did you mean '" + near + "'?)")
                                     + "; use -add to add a new entry");
                }
                parent->setFromText(leaf, checkedValue(args.get("set"), key, parts.back(), file.string()));
            }
            else
            {
                parent->setFromText(leaf, checkedValue(args.get("add"), key, parts.back(), file.string()));
            }
            if (args.dryRun())
            {
                std::cout << dict.str();
                return 0;
            }
            const std::string value = args.found("set") ? checkedValue(args.get("set"), key, parts.back(), file.string())
                : args.found("add") ? checkedValue(args.get("add"), key, parts.back(), file.string()) : "";
            if (before && value.find_first_of("{}\n") == std::string::npos
                && editInPlace(file, *before, args.found("remove") ? nullptr : &value, dict, parts))
                return 0;
            writeBack(dict, file);
            return 0;
        }

        Dictionary* parent = parentOf(dict, parts, false);
        const Entry* e = parent->findEntry(parts.back());
        if (!e)
        {
            const std::string near = nearestWord(parts.back(), parent->keys());
            throw FatalError("keyword '" + key + "' is undefined in " + file.string()
                             + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
        }
        if (args.found("keywords"))
        {
            if (!e->isDict()) throw FatalError("'" + key + "' is not a sub-dictionary");
            for (const auto& k : e->dict->keys()) std::cout << k << "\n";
            return 0;
        }
        if (args.found("items"))
        {
            for (const auto& [b, end] : listItems(*e, key, file.string()))
            {
                const bool unquote = args.found("value") && end == b + 1 && e->tokens[b].type == Token::Type::string;
                const std::string item = unquote ? e->tokens[b].text : joinTokens(e->tokens, b, end);
                if (item.find('\n') != std::string::npos)
                    throw FatalError("item " + joinTokens(e->tokens, b, end) + " of '" + key + "' in "
                                     + file.string() + " holds a line break: -items prints one item a line");
                std::cout << item << "\n";
            }
            return 0;
        }
        if (args.found("value"))
        {
            if (!e->isDict() && e->tokens.size() == 1 && e->tokens[0].type == Token::Type::string)
                std::cout << e->tokens[0].text << "\n"; // the string, not its spelling
            else
                std::cout << valueText(*e) << "\n";
            return 0;
        }
        if (e->isDict()) std::cout << e->keyword << "\n" << valueText(*e) << "\n";
        else std::cout << e->keyword << " " << valueText(*e) << ";\n";
        return 0;
    });
}
