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
// Cohesion (optional, a CohesionSetup): its own neighbour list (rangeFactor = cutoff, its own
// skin), rebuilt at every re-sort and whenever a particle moved more than half its skin; the
// pass (cohesionForces.H) runs after the contact pass at steps whose index (from t = 0) is a
// multiple of the update interval k. k = 1: F += F_LJ every step. k > 1, `impulse` (r-RESPA):
// F += k F_LJ at the evaluation steps only, so the two half kicks around each evaluation give
// the impulse k dt F_LJ; `held`: the last evaluated F_LJ is added every step.
// Timer (phaseTimer.H): told as each phase of a step begins; NoPhaseTimer (the default) costs
// nothing, PhaseClock times the phases (the solver benchmark's split/ and cohSplit/).
#pragma once

#include "cellGrid.H"
#include "cohesionForces.H"
#include "contactForces.H"
#include "phaseTimer.H"
#include "threadChooser.H"
#include "velocityVerlet.H"

#include <algorithm>
#include <memory>

namespace packFoam
{

struct StepperSettings
{
    scalar skin = 0;          // [m]; 0: 0.1 x the smallest diameter
    label resortInterval = 1000;
    int nThreads = 1;
    std::size_t parallelThreshold = 2048; // fewer particles: the force passes run serially
    // Each force pass picks 1 or nThreads from its measured wall time (threadChooser.H);
    // false: always nThreads (packFoam's `solver { threadPolicy fixed; }`).
    bool adaptiveThreads = false;
};

// The cohesion model and its per-pair strengths (InteractionProperties::cohesion...()).
struct CohesionSetup
{
    LennardJonesGap model;
    CohesionTable table;
};

template<class Model, class Timer = NoPhaseTimer>
class Stepper
{
public:
    using Table = typename Model::Table;

    Stepper(Model model, Table coeffs, const Box& box, const vector& gravity, StepperSettings settings,
            const ParticleCloud& cloud, const CohesionSetup* cohesion = nullptr)
    : model_(model), coeffs_(std::move(coeffs)), box_(box), gravity_(gravity), settings_(settings),
      list_(chooseSkin(settings, cloud), 1.0, Model::needsHistory), walls_(box),
      contactThreads_(settings.nThreads, settings.adaptiveThreads),
      cohesionThreads_(settings.nThreads, settings.adaptiveThreads)
    {
        walls_.resize(cloud.size());
        if (cohesion)
        {
            cohesion_ = std::make_unique<CohesionSetup>(*cohesion);
            const scalar skin = cohesion->model.skin > 0 ? cohesion->model.skin
                                                         : cohesion->model.defaultSkin(smallestRadius(cloud));
            cohesionList_ = std::make_unique<NeighbourList>(skin, cohesion->model.cutoff, false);
        }
    }

    static constexpr bool rotation = Model::hasTorque;

    // Build the list and, unless forces are already known (a restart read them), compute
    // the forces at the initial state.
    ContactStatistics initialise(ParticleCloud& c, label stepIndex, scalar dt, bool forcesKnown)
    {
        stepIndex_ = stepIndex;
        if (box_.anyPeriodic()) wrap(c);
        list_.build(c, box_);
        if (cohesion_)
        {
            cohesionList_->build(c, box_);
            lastCohesion_ = computeCohesionForces(cohesion_->model, cohesion_->table, c, *cohesionList_, box_, gravity_,
                                                  threads(c), field_, cohesionWorkspace_, false);
        }
        if (forcesKnown) return ContactStatistics();
        // Forces at t0 with v(t0): the history is not advanced by this evaluation.
        std::vector<vector> saved = list_.deltaT();
        WallContacts savedWalls = walls_;
        last_ = computeContactForces(model_, coeffs_, c, list_, walls_, box_, gravity_, dt, threads(c), scratch_);
        list_.deltaT() = saved;
        walls_ = savedWalls;
        if (cohesion_) addCohesion(c, stepIndex_ % cohesion_->model.updateInterval == 0);
        return last_;
    }

    ContactStatistics step(ParticleCloud& c, scalar dt)
    {
        timer_.enter(StepPhase::integration);
        kick(c, 0.5 * dt, rotation);
        drift(c, dt);
        ++stepIndex_;
        timer_.enter(StepPhase::neighbourList);
        const bool resortNow = settings_.resortInterval > 0 && stepIndex_ % settings_.resortInterval == 0;
        if (resortNow || (box_.anyPeriodic() && strayed(c)))
        {
            resort(c);
            list_.build(c, box_);
            timer_.enter(StepPhase::cohesionList);
            if (cohesion_) cohesionList_->build(c, box_);
        }
        else
        {
            if (list_.needsRebuild(c.position())) list_.build(c, box_);
            timer_.enter(StepPhase::cohesionList);
            if (cohesion_ && cohesionList_->needsRebuild(c.position())) cohesionList_->build(c, box_);
        }
        timer_.enter(StepPhase::contactForces);
        last_ = timedPass(contactThreads_, c, [&](int threads) {
            return computeContactForces(model_, coeffs_, c, list_, walls_, box_, gravity_, dt, threads, scratch_);
        });
        if (cohesion_)
        {
            timer_.enter(StepPhase::cohesionForces);
            const bool evaluate = stepIndex_ % cohesion_->model.updateInterval == 0;
            if (evaluate)
                lastCohesion_ = timedPass(cohesionThreads_, c, [&](int threads) {
                    return computeCohesionForces(cohesion_->model, cohesion_->table, c, *cohesionList_, box_, gravity_,
                                                 threads, field_, cohesionWorkspace_, false);
                });
            addCohesion(c, evaluate);
        }
        timer_.enter(StepPhase::integration);
        kick(c, 0.5 * dt, rotation);
        timer_.leave();
        return last_;
    }

    NeighbourList& list() { return list_; }
    const PairResults& scratch() const { return scratch_; }
    Timer& timer() { return timer_; }
    WallContacts& walls() { return walls_; }
    const ContactStatistics& lastStatistics() const { return last_; }
    label stepIndex() const { return stepIndex_; }
    const Table& coefficients() const { return coeffs_; }
    bool hasCohesion() const { return bool(cohesion_); }
    // The cohesion list (nullptr without cohesion).
    const NeighbourList* cohesionList() const { return cohesionList_.get(); }
    // The cohesion field a sample sees (nullptr without cohesion): per-particle net F_LJ and
    // sum of |F_pair|, evaluated now, at the current positions (one pass with the magnitudes
    // the dynamics do not need). With k = 1 its net force is bitwise the one the step used.
    const CohesionField* cohesionField(const ParticleCloud& c)
    {
        if (!cohesion_) return nullptr;
        if (cohesionList_->needsRebuild(c.position())) cohesionList_->build(c, box_);
        computeCohesionForces(cohesion_->model, cohesion_->table, c, *cohesionList_, box_, gravity_, threads(c),
                              sampleField_, cohesionWorkspace_, true);
        return &sampleField_;
    }
    // The field the dynamics use (the last evaluation; no magnitudes).
    const CohesionField* dynamicsCohesionField() const { return cohesion_ ? &field_ : nullptr; }
    const CohesionWorkspace* cohesionWorkspace() const { return cohesion_ ? &cohesionWorkspace_ : nullptr; }
    // The thread counts the passes use now (threadChooser.H).
    int contactThreads() const { return contactThreads_.chosen(); }
    int cohesionThreads() const { return cohesionThreads_.chosen(); }
    const CohesionStatistics& lastCohesionStatistics() const { return lastCohesion_; }
    const CohesionSetup* cohesion() const { return cohesion_.get(); }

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
    // Threads for the force passes: one below parallelThreshold particles, where fork/join
    // costs more than it saves. Results do not depend on the thread count (contactForces.H).
    int threads(const ParticleCloud& c) const { return c.size() < settings_.parallelThreshold ? 1 : settings_.nThreads; }
    // A pass run with its chooser's count (threadChooser.H), or on one thread below the threshold.
    template<class Pass>
    auto timedPass(ThreadChooser& chooser, const ParticleCloud& c, Pass&& pass)
    {
        if (c.size() < settings_.parallelThreshold || settings_.nThreads <= 1) return pass(1);
        return timedCall(chooser, pass);
    }

    static scalar chooseSkin(const StepperSettings& s, const ParticleCloud& c)
    {
        if (s.skin > 0) return s.skin;
        return 0.2 * smallestRadius(c); // 0.1 x the smallest diameter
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
        if (cohesion_ && field_.force.size() == order.size())
        {
            // The held field follows its particles.
            std::vector<vector> f(order.size());
            for (std::size_t k = 0; k < order.size(); ++k) f[k] = field_.force[order[k]];
            field_.force.swap(f);
        }
    }

    // Adds the cohesion field to the forces just computed (see the header comment).
    void addCohesion(ParticleCloud& c, bool evaluated)
    {
        const int k = cohesion_->model.updateInterval;
        auto& F = c.force();
        if (k == 1 || cohesion_->model.updateMode == LennardJonesGap::UpdateMode::held)
        {
            for (std::size_t p = 0; p < F.size(); ++p) F[p] += field_.force[p];
        }
        else if (evaluated)
        {
            const scalar kk = scalar(k);
            for (std::size_t p = 0; p < F.size(); ++p) F[p] += kk * field_.force[p];
        }
    }

    Model model_;
    Table coeffs_;
    Box box_;
    vector gravity_;
    StepperSettings settings_;
    NeighbourList list_;
    WallContacts walls_;
    PairResults scratch_;
    ContactStatistics last_;
    label stepIndex_ = 0;
    std::unique_ptr<CohesionSetup> cohesion_;
    std::unique_ptr<NeighbourList> cohesionList_;
    CohesionField field_;
    CohesionField sampleField_;
    CohesionWorkspace cohesionWorkspace_;
    CohesionStatistics lastCohesion_;
    ThreadChooser contactThreads_, cohesionThreads_;
    Timer timer_;
};

} // namespace packFoam
