// kill -9 at random moments while time directories are written: no partial time
// directory is ever visible, and a restart removes the hidden leftovers.
#include "testCase.H"

#include "TimeDirWriter.H"
#include "timeNames.H"

#include <gtest/gtest.h>

#include <chrono>
#include <fcntl.h>
#include <csignal>
#include <fstream>
#include <iterator>
#include <random>
#include <sys/wait.h>
#include <thread>

using namespace packFoam;
using packFoam::test::TemporaryCase;
namespace fs = std::filesystem;

namespace
{
constexpr int nFiles = 5;
constexpr std::size_t fileSize = 48 * 1024 + 17;

// Every visible time directory holds all files, each complete and its own.
void expectComplete(const fs::path& caseDir, int round)
{
    for (const auto& e : fs::directory_iterator(caseDir))
    {
        const std::string n = e.path().filename().string();
        if (n == "system" || n[0] == '.') continue;
        scalar v;
        EXPECT_TRUE(parseTimeName(n, v)) << "round " << round << ": unexpected entry " << n;
    }
    for (const TimeDir& t : timeDirectories(caseDir))
    {
        const fs::path dir = caseDir / t.name;
        int count = 0;
        for (const auto& e : fs::directory_iterator(dir)) { (void)e; ++count; }
        EXPECT_EQ(count, nFiles) << "round " << round << ": " << dir;
        for (int k = 0; k < nFiles; ++k)
        {
            const fs::path f = dir / ("f" + std::to_string(k));
            ASSERT_TRUE(fs::exists(f)) << "round " << round << ": missing " << f;
            EXPECT_EQ(fs::file_size(f), fileSize) << "round " << round << ": " << f;
            std::ifstream is(f, std::ios::binary);
            const std::string text((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
            EXPECT_EQ(text.rfind("name " + t.name + " file " + std::to_string(k) + " ", 0), 0u)
                << "round " << round << ": " << f << " belongs elsewhere";
            EXPECT_EQ(text.substr(text.size() - 4), "END\n") << "round " << round << ": " << f;
        }
    }
}

int hiddenEntries(const fs::path& caseDir)
{
    int n = 0;
    for (const auto& e : fs::directory_iterator(caseDir))
        if (e.path().filename().string()[0] == '.') ++n;
    return n;
}
} // namespace

// Fact: SIGKILL at 10 random moments (fixed seed) of a writing loop never leaves a partial time directory
// visible, and the next start-up (cleanStale) leaves no staging directory behind.
TEST(KillTest, NoPartialTimeDirectorySurvivesKill9)
{
    TemporaryCase c("kill");
    c.mkdir("system");
    std::mt19937 rng(20261213);
    std::uniform_int_distribution<int> delayMs(5, 200);
    int roundsWithStaging = 0;
    int roundsWithTimes = 0;
    std::string history;
    for (int round = 0; round < 10; ++round)
    {
        const pid_t pid = ::fork();
        ASSERT_GE(pid, 0);
        const fs::path helperLog = c.path().string() + ".helper.log";
        const fs::path ready = c.path().string() + ".ready";
        if (pid == 0)
        {
            const int fd = ::open(helperLog.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
            if (fd >= 0) { ::dup2(fd, 1); ::dup2(fd, 2); ::close(fd); }
            const std::string size = std::to_string(fileSize), n = std::to_string(nFiles);
            ::execl(TIMEDIR_KILL_HELPER, TIMEDIR_KILL_HELPER, c.path().c_str(), n.c_str(), size.c_str(),
                    ready.c_str(), static_cast<char*>(nullptr));
            ::_exit(127);
        }
        // Wait until the helper's writing loop runs (at most 20 s), then kill it at a
        // random moment within it.
        for (int i = 0; i < 20000 && !fs::exists(ready); ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        EXPECT_TRUE(fs::exists(ready)) << "round " << round << ": the helper did not start";
        fs::remove(ready);
        std::this_thread::sleep_for(std::chrono::milliseconds(delayMs(rng)));
        ASSERT_EQ(::kill(pid, SIGKILL), 0);
        int status = 0;
        ASSERT_EQ(::waitpid(pid, &status, 0), pid);
        ASSERT_TRUE(WIFSIGNALED(status)) << "helper exited by itself, status " << status;

        expectComplete(c.path(), round);
        history += " round " + std::to_string(round) + ": signal " + std::to_string(WTERMSIG(status))
            + ", hidden " + std::to_string(hiddenEntries(c.path())) + ", times "
            + std::to_string(timeDirectories(c.path()).size()) + ";";
        if (hiddenEntries(c.path()) > 0) ++roundsWithStaging;
        if (!timeDirectories(c.path()).empty()) ++roundsWithTimes;

        // Restart: stale staging directories of the dead writer are removed.
        testing::internal::CaptureStderr();
        TimeDirWriter::cleanStale(c.path());
        testing::internal::GetCapturedStderr();
        EXPECT_EQ(hiddenEntries(c.path()), 0) << "round " << round;
        expectComplete(c.path(), round);
    }
    // The kills did land mid-write, and directories were written.
    std::ifstream logIs(c.path().string() + ".helper.log");
    const std::string helperOut((std::istreambuf_iterator<char>(logIs)), std::istreambuf_iterator<char>());
    EXPECT_GT(roundsWithStaging, 0) << history << "\nhelper output: " << helperOut;
    fs::remove(c.path().string() + ".helper.log");
    EXPECT_GT(roundsWithTimes, 0);
}
