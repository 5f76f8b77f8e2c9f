// One DEM time step, velocity Verlet (velocityVerlet.H) around the contact pass
// (contactForces.H), with the neighbour-list upkeep:
//   - the list is rebuilt when some particle moved more than half the skin;
//   - every `resortInterval` steps (counted from t = 0, so a restarted run re-sorts at the
//     same steps as an uninterrupted one), particles are sorted cell by cell for cache
//     locality and wrapped into the box on periodic axes; also when one has strayed more
//     than half a skin outside. Both rules depend only on the state, never on when the list
//     happened to be built, which keeps restarts bitwise exact.
// Templated on the contact model: a scene pays only for the sub-models it turns on, and
// rotation is integrated only if a sub-model makes a torque.
#pragma once

#include "cellGrid.H"
#include "contactForces.H"
#include "velocityVerlet.H"

#include <algorithm>

namespace packFoam
{

struct StepperSettings
{
    scalar skin = 0;          // [m]; 0: 0.1 x the smallest diameter
    label resortInterval = 1000;
    int nThreads = 1;
};

template<class Model>
class Stepper
{
public:
    Stepper(Model model, CoefficientTable coeffs, const Box& box, const vector& gravity,
            StepperSettings settings, const ParticleCloud& cloud)
    : model_(model), coeffs_(std::move(coeffs)), box_(box), gravity_(gravity), settings_(settings),
      list_(chooseSkin(settings, cloud), 1.0, !std::is_same<decltype(model.tangential), NoTangential>::value),
      walls_(box)
    {
        walls_.resize(cloud.size());
    }

    static constexpr bool rotation = Model::hasTorque;

    // Build the list and, unless forces are already known (a restart read them), compute
    // the forces at the initial state.
    ContactStatistics initialise(ParticleCloud& c, label stepIndex, scalar dt, bool forcesKnown)
    {
        stepIndex_ = stepIndex;
        if (box_.anyPeriodic()) wrap(c);
        list_.build(c, box_);
        if (forcesKnown) return ContactStatistics();
        // Forces at t0 with v(t0): the history is not advanced by this evaluation.
        std::vector<vector> saved = list_.deltaT();
        WallContacts savedWalls = walls_;
        last_ = computeContactForces(model_, coeffs_, c, list_, walls_, box_, gravity_, dt, settings_.nThreads, scratch_);
        list_.deltaT() = saved;
        walls_ = savedWalls;
        return last_;
    }

    ContactStatistics step(ParticleCloud& c, scalar dt)
    {
        kick(c, 0.5 * dt, rotation);
        drift(c, dt);
        ++stepIndex_;
        const bool resortNow = settings_.resortInterval > 0 && stepIndex_ % settings_.resortInterval == 0;
        if (resortNow || (box_.anyPeriodic() && strayed(c)))
        {
            resort(c);
            list_.build(c, box_);
        }
        else if (list_.needsRebuild(c.position()))
        {
            list_.build(c, box_);
        }
        last_ = computeContactForces(model_, coeffs_, c, list_, walls_, box_, gravity_, dt, settings_.nThreads, scratch_);
        kick(c, 0.5 * dt, rotation);
        return last_;
    }

    NeighbourList& list() { return list_; }
    WallContacts& walls() { return walls_; }
    const ContactStatistics& lastStatistics() const { return last_; }
    label stepIndex() const { return stepIndex_; }
    const CoefficientTable& coefficients() const { return coeffs_; }

    ContactHistory exportHistory(const ParticleCloud& c) const
    {
        ContactHistory h = list_.exportHistory(c);
        const ContactHistory w = walls_.exportHistory(c);
        h.insert(h.end(), w.begin(), w.end());
        return h;
    }
    void importHistory(const ContactHistory& h, const ParticleCloud& c)
    {
        list_.importHistory(h);
        walls_.importHistory(h, c);
    }

private:
    static scalar chooseSkin(const StepperSettings& s, const ParticleCloud& c)
    {
        if (s.skin > 0) return s.skin;
        scalar rmin = 0;
        for (scalar r : c.radius()) rmin = rmin == 0 ? r : std::min(rmin, r);
        return 0.2 * rmin; // 0.1 x the smallest diameter
    }

    bool strayed(const ParticleCloud& c) const
    {
        const scalar tol = 0.5 * list_.skin();
        for (const vector& x : c.position())
            for (int a = 0; a < 3; ++a)
                if (box_.periodic(a) && (x[a] < box_.min()[a] - tol || x[a] > box_.max()[a] + tol)) return true;
        return false;
    }

    void wrap(ParticleCloud& c)
    {
        for (vector& x : c.position()) x = box_.wrap(x);
    }

    void resort(ParticleCloud& c)
    {
        if (box_.anyPeriodic()) wrap(c);
        scalar rmax = 0;
        for (scalar r : c.radius()) rmax = std::max(rmax, r);
        const std::vector<std::size_t> order = spatialOrder(c.position(), box_, 2 * rmax + list_.skin());
        c.permute(order);
        walls_.permute(order);
    }

    Model model_;
    CoefficientTable coeffs_;
    Box box_;
    vector gravity_;
    StepperSettings settings_;
    NeighbourList list_;
    WallContacts walls_;
    PairResults scratch_;
    ContactStatistics last_;
    label stepIndex_ = 0;
};

} // namespace packFoam
