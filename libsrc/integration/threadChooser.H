// The thread count of one force pass, chosen from its own measured wall time.
//
// The contact and cohesion passes give the same bits for any thread count (contactForces.H,
// cohesionForces.H), so the count changes only the speed, and the stepper may change it at
// any step. Two threads on two cores are faster than one on an idle machine, and slower when
// another process holds one of the cores (a thread that waits for the descheduled one at
// the end of the pass). So each pass keeps the faster of its two candidates, 1 and the
// configured count, measured as the run goes:
//   - it runs `probeLength` calls with each candidate first, then keeps the one whose
//     median wall time was lower;
//   - every `probeInterval` calls it runs `probeLength` calls with the other candidate and
//     compares their median with the median of the kept one's last `probeLength` calls;
//     it switches when the other is faster by more than `margin`.
// The cost: the probes, at most probeLength / probeInterval of the calls (2 % with the
// defaults) at the slower count. `fixed` (solver { threadPolicy fixed; }) always uses the
// configured count. The threads' wait policy is left to the OpenMP runtime (OMP_WAIT_POLICY).
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

namespace packFoam
{

class ThreadChooser
{
public:
    static constexpr int probeLength = 8;
    static constexpr int probeInterval = 400;
    static constexpr double margin = 0.05;

    ThreadChooser(int maxThreads = 1, bool adaptive = true)
    : max_(std::max(1, maxThreads)), adaptive_(adaptive && maxThreads > 1), chosen_(max_)
    {}

    // The count for the coming call; time it and hand the wall time to record().
    int next() const
    {
        if (!adaptive_) return max_;
        return probing() ? other() : chosen_;
    }
    void record(double seconds)
    {
        if (!adaptive_) return;
        if (probing())
        {
            probe_.push_back(seconds);
            if (int(probe_.size()) == probeLength)
            {
                // The first probe (no history of the kept count yet) measures `chosen_`'s
                // partner against chosen_'s first calls below.
                if (!kept_.empty() && median(probe_) < (1 - margin) * median(kept_)) chosen_ = other();
                probe_.clear();
                kept_.clear();
                sinceProbe_ = 0;
                ++probes_;
            }
            return;
        }
        kept_.push_back(seconds);
        if (int(kept_.size()) > probeLength) kept_.erase(kept_.begin());
        ++sinceProbe_;
    }

    int chosen() const { return chosen_; }
    long probes() const { return probes_; }

private:
    // The first probe comes after probeLength calls (the kept count's first median);
    // later ones every probeInterval calls.
    bool probing() const
    {
        const int wait = probes_ == 0 ? probeLength : probeInterval;
        return sinceProbe_ >= wait;
    }
    int other() const { return chosen_ == 1 ? max_ : 1; }
    static double median(std::vector<double> v)
    {
        std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
        return v[v.size() / 2];
    }

    int max_;
    bool adaptive_;
    int chosen_;
    int sinceProbe_ = 0;
    long probes_ = 0;
    std::vector<double> kept_;  // the kept count's last calls
    std::vector<double> probe_; // the running probe's calls
};

// Times one call for a chooser.
template<class F>
auto timedCall(ThreadChooser& chooser, F&& call)
{
    const int threads = chooser.next();
    const auto t0 = std::chrono::steady_clock::now();
    auto result = call(threads);
    chooser.record(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return result;
}

} // namespace packFoam
