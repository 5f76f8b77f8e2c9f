// packFoam errors, in OpenFOAM's words.
// FatalError: something is wrong that no input file is to blame for.
// FatalIOError: an input file is wrong; carries the file, the line and the keyword, so the
// message reads "file: system/controlDict at line 12, keyword endTime: expected ...".
// Applications catch them in main (see case/application.H), print, exit non-zero and
// write nothing.
#pragma once

#include <stdexcept>
#include <string>

namespace packFoam
{

class FatalError : public std::runtime_error
{
public:
    explicit FatalError(const std::string& message);
    const std::string& message() const { return message_; }

private:
    std::string message_;
};

class FatalIOError : public FatalError
{
public:
    FatalIOError(const std::string& message, const std::string& file, int line,
                 const std::string& keyword = "");

    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& keyword() const { return keyword_; }

    // The full OpenFOAM-style text.
    static std::string format(const std::string& message, const std::string& file,
                              int line, const std::string& keyword);

private:
    std::string file_;
    int line_;
    std::string keyword_;
};

// Levenshtein distance, for "did you mean" suggestions.
int editDistance(const std::string& a, const std::string& b);

// The candidate nearest to `word` if it is plausibly a typo of it, else "".
template<class Container>
std::string nearestWord(const std::string& word, const Container& candidates)
{
    std::string best;
    int bestDistance = 1 << 30;
    for (const auto& c : candidates)
    {
        const int d = editDistance(word, c);
        if (d < bestDistance) { bestDistance = d; best = c; }
    }
    const int allowed = word.size() < 4 ? 1 : (word.size() < 8 ? 2 : 3);
    return bestDistance <= allowed ? best : std::string();
}

} // namespace packFoam
