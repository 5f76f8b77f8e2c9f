// Internal: the recursive-descent parser behind Dictionary::readFile/parse/setFromText.
#pragma once

#include "dictionary.H"

namespace packFoam
{
namespace parser
{

struct State
{
    std::string inputMode = "warn"; // warn | merge | overwrite | error | protect
    int includeDepth = 0;
};

// Parse `tokens` (from `file`) as entries of `dict`, to the end of the tokens.
void parseEntries(Dictionary& dict, const TokenList& tokens, const std::string& file, State& state);

// Parse `tokens` as the value of `keyword` in `dict` (variables expanded in its scope).
TokenList expandValue(const Dictionary& dict, const TokenList& tokens, const std::string& file,
                      const std::string& keyword);

} // namespace parser
} // namespace packFoam
