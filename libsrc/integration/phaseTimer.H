// Where a time step spends its time: the Stepper's optional phase hook (stepper.H). A Stepper
// announces each phase as it enters it (enter) and the end of the step (leave); the default
// NoPhaseTimer does nothing and compiles away, PhaseClock adds the wall-clock time of each
// phase (the solver benchmark's split/ and cohSplit/ counters).
#pragma once

#include "primitives.H"

#include <chrono>

namespace packFoam
{

enum class StepPhase : int
{
    integration,    // the kicks and the drift (velocityVerlet.H)
    neighbourList,  // re-sort, contact list rebuild
    cohesionList,   // cohesion list rebuild
    contactForces,  // the contact pass (contactForces.H)
    cohesionForces, // the cohesion pass (cohesionForces.H) and adding its field
    count
};

struct NoPhaseTimer
{
    PACKFOAM_INLINE void enter(StepPhase) {}
    PACKFOAM_INLINE void leave() {}
};

class PhaseClock
{
public:
    void enter(StepPhase p)
    {
        const auto now = clock::now();
        if (current_ >= 0) seconds_[current_] += std::chrono::duration<double>(now - since_).count();
        since_ = now;
        current_ = int(p);
    }
    void leave()
    {
        enter(StepPhase::integration);
        current_ = -1;
    }
    double seconds(StepPhase p) const { return seconds_[int(p)]; }
    double total() const
    {
        double t = 0;
        for (double s : seconds_) t += s;
        return t;
    }

private:
    using clock = std::chrono::steady_clock;
    double seconds_[int(StepPhase::count)] = {};
    clock::time_point since_;
    int current_ = -1;
};

} // namespace packFoam
