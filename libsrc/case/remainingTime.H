// RemainingTime: the wall-clock time a gravity-settling run has left, for packFoam's progress
// line (doc/case.md, "Log lines"). The cost of a step grows as the pile forms (more listed
// pairs and contacts per particle: 4.5 times the loose cloud's by 1.5 fall times in the
// binarySettling tutorial), so the current speed alone underestimated the time left by up to
// a half. The estimate models the cost per step as
//
//     c(t) = cLoose (1 + k max(0, min(s, sEnd) - s0)),  s = t / tFall,
//
// tFall = sqrt(2 H / |g|) the free fall from the top of the box (H its height along g): the
// cloud's cost until s0 = 0.4 fall times, then a linear growth by k per fall time, assumed to
// end at sEnd = 2 (the pile formed; measured up to 1.5 only). cLoose is the measured cost of
// the run's steps before s0 (or, for a run that starts later, the recent cost divided by the
// model's factor); k is 2.5 until the growth shows (0.15 fall times past s0), then the
// measured growth of the recent cost over cLoose. The recent cost is that of the reports over
// the last fifth of the run's steps (at least five report intervals). The time left is (1/dt) times the integral of c from now
// to endTime, at the current dt. Without gravity the cost stays as measured. k = 2.5 and s0
// were fitted on the tutorial itself; the measured errors are in doc/case.md.
#pragma once

#include <algorithm>
#include <cmath>
#include <deque>

namespace packFoam
{

class RemainingTime
{
public:
    static constexpr double growthPrior = 2.5; // k before the run shows its own
    static constexpr double growthStart = 0.4; // s0, in fall times
    static constexpr double growthEnd = 2.0;   // sEnd, in fall times
    static constexpr double learnAfter = 0.15; // fall times of growth before k is measured

    // fallTime: sqrt(2 H / |g|); <= 0 or infinite: no growth is modelled.
    explicit RemainingTime(double fallTime) : fallTime_(fallTime > 0 && std::isfinite(fallTime) ? fallTime : 0) {}

    // The model's factor c / cLoose at time t for growth k.
    double factor(double t, double k) const
    {
        if (fallTime_ <= 0) return 1;
        const double s = std::min(t / fallTime_, growthEnd);
        return 1 + k * std::max(0.0, s - growthStart);
    }

    // A progress report: wall-clock seconds since the run's start and simulated time t after
    // `steps` steps of this run (the first call: the start, 0 steps).
    void sample(double wall, double t, long steps)
    {
        // The loose cloud's cost: whole report intervals before s0, the first one (the
        // start-up's list building) left out.
        if (!samples_.empty() && samples_.back().steps > 0 && steps > samples_.back().steps && fallTime_ > 0
            && t < growthStart * fallTime_)
        {
            looseWall_ += wall - samples_.back().wall;
            looseSteps_ += steps - samples_.back().steps;
        }
        samples_.push_back({wall, t, steps});
        // The recent cost: the reports of the last fifth of the run's steps, and at least the
        // last five intervals (a burst of load on the machine does not swing the estimate).
        while (samples_.size() > 6 && (steps - samples_[1].steps) * 5 > steps) samples_.pop_front();
    }

    // Wall-clock seconds left to reach endTime at step dt; 0 while unknown (no interval yet).
    double secondsLeft(double endTime, double dt) const
    {
        if (samples_.size() < 2 || !(dt > 0)) return 0;
        const Sample& a = samples_.front();
        const Sample& b = samples_.back();
        if (b.steps <= a.steps || !(b.wall > a.wall)) return 0;
        const double cost = (b.wall - a.wall) / double(b.steps - a.steps); // s per step, recently
        const double tMid = 0.5 * (a.t + b.t);
        double k = growthPrior;
        if (looseSteps_ > 0 && looseWall_ > 0 && fallTime_ > 0)
        {
            const double grown = std::min(tMid / fallTime_, growthEnd) - growthStart;
            if (grown > learnAfter) k = std::clamp((cost / (looseWall_ / looseSteps_) - 1) / grown, 0.0, 10.0);
        }
        const double loose = cost / factor(tMid, k);
        // The integral of c over (t, endTime): a midpoint sum (the factor is piecewise linear).
        const double span = endTime - b.t;
        if (!(span > 0)) return 0;
        const int n = 64;
        double sum = 0;
        for (int i = 0; i < n; ++i) sum += factor(b.t + (i + 0.5) * span / n, k);
        return loose * sum / n * span / dt;
    }

private:
    struct Sample
    {
        double wall, t;
        long steps;
    };
    double fallTime_;
    std::deque<Sample> samples_;
    double looseWall_ = 0;
    long looseSteps_ = 0;
};

} // namespace packFoam
