// The tests' shared scaffolding (header only; target packFoamTestCommon, which every
// packfoam_add_unit_test links):
//   TemporaryCase  a case directory of its own under the temporary path (mkdtemp: unique
//                  across processes and parallel ctest runs), files written and read by
//                  path relative to it, edits of its dictionaries, executables run on it, its
//                  tree and time directories; removed with everything in it at destruction
//                  unless PACKFOAM_KEEP_TEST_CASES is set (then its path goes to stderr).
//   contains, expectIOError, numberAfter, num   small checks the suites share.
#pragma once

#include "error.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <utility>
#include <vector>

namespace packFoam
{
namespace test
{

namespace fs = std::filesystem;

struct RunResult
{
    int status = -1;    // exit status (-1: killed by a signal)
    std::string output; // stdout and stderr together
};

class TemporaryCase
{
public:
    // A new empty directory <temp>/packFoam-<tag>-XXXXXX (tag: a word naming the test).
    explicit TemporaryCase(const std::string& tag = "case")
    {
        std::string name = (fs::temp_directory_path() / ("packFoam-" + tag + "-XXXXXX")).string();
        if (!::mkdtemp(name.data()))
            throw std::runtime_error("cannot create a temporary case " + name + ": " + std::strerror(errno));
        dir_ = name;
    }
    ~TemporaryCase()
    {
        if (dir_.empty()) return;
        if (std::getenv("PACKFOAM_KEEP_TEST_CASES"))
        {
            std::cerr << "kept test case " << dir_.string() << '\n';
            return;
        }
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    TemporaryCase(TemporaryCase&& other) noexcept : dir_(std::move(other.dir_)) { other.dir_.clear(); }
    TemporaryCase(const TemporaryCase&) = delete;
    TemporaryCase& operator=(const TemporaryCase&) = delete;
    TemporaryCase& operator=(TemporaryCase&&) = delete;

    const fs::path& path() const { return dir_; }
    fs::path path(const std::string& rel) const { return dir_ / rel; }

    // Write `text` (bytes as given) to `rel`, creating the directories above it.
    fs::path writeFile(const std::string& rel, const std::string& text) const
    {
        const fs::path p = dir_ / rel;
        fs::create_directories(p.parent_path());
        std::ofstream os(p, std::ios::binary);
        os << text;
        if (!os) throw std::runtime_error("cannot write " + p.string());
        return p;
    }

    // The whole of `rel`; throws if it cannot be opened.
    std::string read(const std::string& rel) const
    {
        std::ifstream is(dir_ / rel, std::ios::binary);
        if (!is) throw std::runtime_error("cannot read " + (dir_ / rel).string());
        std::ostringstream ss;
        ss << is.rdbuf();
        return ss.str();
    }

    fs::path mkdir(const std::string& rel) const
    {
        fs::create_directories(dir_ / rel);
        return dir_ / rel;
    }

    // Replace the text matched by `pattern` (ECMAScript regex) in file `rel`; it must match
    // exactly once, so a changed input fails loudly here rather than silently testing
    // something else.
    void replace(const std::string& rel, const std::string& pattern, const std::string& replacement) const
    {
        const std::string text = read(rel);
        const std::regex re(pattern);
        const auto n = std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator());
        if (n != 1)
            throw std::runtime_error("pattern '" + pattern + "' matches " + std::to_string(n) + " times in " + rel);
        writeFile(rel, std::regex_replace(text, re, replacement));
    }

    // Set `keyword value;` on the line where `keyword` starts an entry (exactly one such
    // line in the file, at any depth).
    void set(const std::string& rel, const std::string& keyword, const std::string& value) const
    {
        replace(rel, "(^|\\n)([ \\t]*)" + keyword + "[ \\t]+[^;\\n]*;", "$1$2" + keyword + " " + value + ";");
    }

    // Run `exe -case <dir> args` through the shell, output to a file beside the case (not in it).
    RunResult run(const std::string& exe, const std::string& args = "") const
    {
        const fs::path log = fs::path(dir_.string() + ".log");
        const std::string cmd = "'" + exe + "' -case '" + dir_.string() + "' " + args + " > '" + log.string()
            + "' 2>&1";
        const int rc = std::system(cmd.c_str());
        RunResult r;
        r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
        std::ifstream is(log, std::ios::binary);
        std::ostringstream ss;
        ss << is.rdbuf();
        r.output = ss.str();
        std::error_code ec;
        fs::remove(log, ec);
        return r;
    }

    // Every path below the case (relative), for "nothing was written" checks.
    std::set<std::string> tree() const
    {
        std::set<std::string> out;
        for (const auto& e : fs::recursive_directory_iterator(dir_))
            out.insert(fs::relative(e.path(), dir_).string());
        return out;
    }

    // Time directories (names that parse whole as numbers), sorted by time.
    std::vector<std::pair<double, std::string>> times() const
    {
        std::vector<std::pair<double, std::string>> t;
        for (const auto& e : fs::directory_iterator(dir_))
        {
            if (!e.is_directory()) continue;
            const std::string name = e.path().filename().string();
            char* end = nullptr;
            const double v = std::strtod(name.c_str(), &end);
            if (end && *end == '\0' && !name.empty()) t.emplace_back(v, name);
        }
        std::sort(t.begin(), t.end());
        return t;
    }

private:
    fs::path dir_;
};

inline bool contains(const std::string& s, const std::string& part)
{
    return s.find(part) != std::string::npos;
}

// Run f, which must throw FatalIOError; return it.
inline FatalIOError expectIOError(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const FatalIOError& e)
    {
        return e;
    }
    ADD_FAILURE() << "expected a FatalIOError";
    return FatalIOError("none", "", -1);
}

// First number after `key` in `text` (NaN if absent).
inline double numberAfter(const std::string& text, const std::string& key)
{
    const auto at = text.find(key);
    if (at == std::string::npos) return std::nan("");
    return std::strtod(text.c_str() + at + key.size(), nullptr);
}

// `v` with 17 significant digits (round trips a double).
inline std::string num(double v)
{
    std::ostringstream os;
    os.precision(17);
    os << v;
    return os.str();
}

} // namespace test
} // namespace packFoam
