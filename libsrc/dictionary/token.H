// Tokens of OpenFOAM's dictionary format, each knowing the line it came from.
#pragma once

#include <string>
#include <vector>

namespace packFoam
{

struct Token
{
    enum class Type
    {
        word,        // type, binary, small-large, on
        string,      // "quoted text" (text holds the unquoted, unescaped content)
        number,      // 1, -2.5e-6 (text holds the spelling as read)
        punctuation, // ( ) { } ;
        variable,    // $name, $:a.b, ${a.b} (text holds what follows '$', braces removed)
        directive,   // #include, #remove ... (text holds the name without '#')
        dimensions   // [ ... ] (text holds the inside, trimmed)
    };

    Type type = Type::word;
    std::string text;
    double number = 0;
    bool isInteger = false;
    int line = 0;

    bool isPunctuation(char c) const { return type == Type::punctuation && text.size() == 1 && text[0] == c; }
    bool isWord() const { return type == Type::word; }
    bool isNumber() const { return type == Type::number; }

    // How the token is written back (quotes for strings, brackets for dimensions).
    std::string spelling() const;
    // A short description for error messages: "word 'abc'", "number 3", "';'".
    std::string describe() const;
};

using TokenList = std::vector<Token>;

// Split text into tokens. Comments are dropped. FatalIOError for an unterminated string
// or comment, or a malformed number such as `1.5e`.
TokenList tokenize(const std::string& text, const std::string& fileName);

} // namespace packFoam
