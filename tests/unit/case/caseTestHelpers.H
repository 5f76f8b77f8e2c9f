// Helpers for the case/time unit tests: a temporary case directory with a controlDict.
#pragma once

#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <unistd.h>

namespace packFoam
{
namespace test
{

namespace fs = std::filesystem;

class TempCase
{
public:
    explicit TempCase(const std::string& controlDict = "")
    {
        static int counter = 0;
        dir_ = fs::temp_directory_path()
            / ("packFoamCaseTest-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "system");
        if (!controlDict.empty()) writeControlDict(controlDict);
    }
    ~TempCase() { std::error_code ec; fs::remove_all(dir_, ec); }

    const fs::path& dir() const { return dir_; }

    void writeControlDict(const std::string& body) const { write("system/controlDict", body); }

    void write(const std::string& rel, const std::string& text) const
    {
        const fs::path p = dir_ / rel;
        fs::create_directories(p.parent_path());
        std::ofstream(p) << text;
    }
    void mkdir(const std::string& rel) const { fs::create_directories(dir_ / rel); }

    // Every path below the case (relative), for "nothing was written" checks.
    std::set<std::string> tree() const
    {
        std::set<std::string> out;
        for (const auto& e : fs::recursive_directory_iterator(dir_))
            out.insert(fs::relative(e.path(), dir_).string());
        return out;
    }

private:
    fs::path dir_;
};

} // namespace test
} // namespace packFoam
