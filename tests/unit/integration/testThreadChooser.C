// ThreadChooser (threadChooser.H) on made-up wall times: it keeps the faster count, probes the
// other one at its interval, follows a change of the machine's load, never switches on a
// difference below its margin, and `fixed` never probes.
#include "threadChooser.H"

#include <gtest/gtest.h>

using namespace packFoam;

namespace
{

// Runs `calls` calls; the wall time of a call with t threads is time(t, call index).
template<class Time>
std::vector<int> drive(ThreadChooser& c, int calls, Time&& time, int first = 0)
{
    std::vector<int> used;
    for (int k = first; k < first + calls; ++k)
    {
        const int t = c.next();
        used.push_back(t);
        c.record(time(t, k));
    }
    return used;
}

long count(const std::vector<int>& v, int t) { return long(std::count(v.begin(), v.end(), t)); }

} // namespace

TEST(ThreadChooser, KeepsTheFasterCountAndProbesTheOtherRarely)
{
    ThreadChooser c(2);
    // Idle machine: 2 threads take 0.6 of one thread's time.
    const auto idle = [](int t, int) { return t == 2 ? 0.6e-3 : 1e-3; };
    const std::vector<int> used = drive(c, 4000, idle);
    EXPECT_EQ(c.chosen(), 2);
    // All calls at 2 threads but the probes of 1 (probeLength every probeInterval).
    EXPECT_LE(count(used, 1), (4000 / ThreadChooser::probeInterval + 1) * ThreadChooser::probeLength);
    EXPECT_GT(count(used, 1), 0);
}

TEST(ThreadChooser, FollowsTheLoad)
{
    ThreadChooser c(2);
    // Another process takes a core at call 2000: 2 threads then take 1.8 of one's time.
    const auto loadAt = [](int t, int k) { return t == 1 ? 1e-3 : (k < 2000 ? 0.6e-3 : 1.8e-3); };
    drive(c, 2000, loadAt);
    EXPECT_EQ(c.chosen(), 2);
    const std::vector<int> after = drive(c, 2000, loadAt, 2000);
    EXPECT_EQ(c.chosen(), 1);
    // It found out at once (its own calls slowed down), within a few probes.
    long slowCalls = 0;
    for (std::size_t k = 0; k < after.size(); ++k)
        if (after[k] == 2) ++slowCalls;
    EXPECT_LE(slowCalls, 4 * ThreadChooser::probeLength);
    // And back when the other process ends (at the next probe: within the longest interval).
    const auto idleAgain = [](int t, int) { return t == 2 ? 0.6e-3 : 1e-3; };
    drive(c, ThreadChooser::maxProbeInterval + 2 * ThreadChooser::probeLength, idleAgain, 4000);
    EXPECT_EQ(c.chosen(), 2);
}

TEST(ThreadChooser, SmallDifferencesAndNoiseDoNotSwitch)
{
    ThreadChooser c(2);
    // 2 threads 2 % slower (inside the margin), both with +-1.5 % jitter.
    const auto close = [](int t, int k) { return (t == 2 ? 1.02e-3 : 1e-3) * (1 + 0.015 * ((k * 7919) % 3 - 1)); };
    drive(c, 3000, close);
    EXPECT_EQ(c.chosen(), 2);
}

TEST(ThreadChooser, SeesTheSlowCallsOfALoadedMachine)
{
    ThreadChooser c(2);
    // Another process on the second core: 2 threads are fast (0.6) in most calls and 10x slow
    // whenever the second thread waits for that core (3 calls in 8). The median says 2, the
    // run pays the mean: 1 thread.
    const auto loaded = [](int t, int k) { return t == 1 ? 1e-3 : (k % 8 < 3 ? 6e-3 : 0.6e-3); };
    drive(c, 2000, loaded);
    EXPECT_EQ(c.chosen(), 1);
}

TEST(ThreadChooser, FixedAndSingleThreadNeverProbe)
{
    ThreadChooser fixed(2, false), single(1, true);
    const auto slowTwo = [](int t, int) { return t == 2 ? 2e-3 : 1e-3; };
    EXPECT_EQ(count(drive(fixed, 1000, slowTwo), 1), 0);
    EXPECT_EQ(count(drive(single, 1000, slowTwo), 2), 0);
    EXPECT_EQ(fixed.probes(), 0);
}
