// The thread count of one force pass, chosen from its own measured wall time.
//
// The contact and cohesion passes give the same bits for any thread count (contactForces.H,
// cohesionForces.H), so the count changes only the speed, and the stepper may change it at
// any step. Two threads on two cores are faster than one on an idle machine, and slower when
// another process holds one of the cores (a thread that waits for the descheduled one at
// the end of the pass). So each pass keeps the faster of its two candidates, 1 and the
// configured count, measured as the run goes:
//   - it runs `probeLength` calls with each candidate first, then keeps the one whose
//     mean wall time was lower;
//   - every `probeInterval` calls it runs `probeLength` calls with the other candidate and
//     compares their mean with the mean of the kept one's last `probeLength` calls; it
//     switches when the other is faster by more than `margin`. A probe that loses doubles
//     the interval (up to maxProbeInterval); a switch resets it; and when the kept count's
//     own mean grows by `slowDown` over its value at the last probe (the machine got busy),
//     the next probe comes at once.
// The mean, not the median: on a loaded machine two threads are fast in most calls and very
// slow in the few where the other core's process holds the second thread; the run pays the
// mean (measured: with one busy process, keeping two threads on their median made the
// cohesive tutorial step 1.75x slower than one thread).
// The cost: the probes, at most probeLength / probeInterval of the calls (2 % with the
// defaults, falling to 0.1 % while the kept count keeps winning) at the slower count. `fixed` (solver { threadPolicy fixed; }) always uses the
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
    static constexpr int maxProbeInterval = 16 * probeInterval;
    static constexpr double margin = 0.05;
    static constexpr double slowDown = 1.5;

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
                const double keptMean = kept_.empty() ? 0 : mean(kept_);
                if (!kept_.empty() && mean(probe_) < (1 - margin) * keptMean)
                {
                    chosen_ = other();
                    interval_ = probeInterval;
                }
                else if (!kept_.empty())
                    interval_ = std::min(interval_ * 2, maxProbeInterval); // a lost probe: wait longer
                // The kept count's speed as the probe found it (its own calls next, if it
                // was switched): a later slow-down by `slowDown` triggers a probe at once.
                reference_ = chosen_ == other() ? 0 : keptMean;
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
        if (int(kept_.size()) == probeLength)
        {
            if (reference_ == 0) reference_ = mean(kept_);
            else if (mean(kept_) > slowDown * reference_) // the machine changed: look again now
            {
                interval_ = probeInterval;
                sinceProbe_ = std::max(sinceProbe_, interval_);
            }
        }
    }

    int chosen() const { return chosen_; }
    long probes() const { return probes_; }

private:
    // The first probe comes after probeLength calls (the kept count's first median);
    // later ones every probeInterval calls.
    bool probing() const
    {
        const int wait = probes_ == 0 ? probeLength : interval_;
        return sinceProbe_ >= wait;
    }
    int other() const { return chosen_ == 1 ? max_ : 1; }
    static double mean(const std::vector<double>& v)
    {
        double s = 0;
        for (double x : v) s += x;
        return s / double(v.size());
    }

    int max_;
    bool adaptive_;
    int chosen_;
    int sinceProbe_ = 0;
    int interval_ = probeInterval;
    double reference_ = 0; // the kept count's mean at the last probe (0: not yet known)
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
