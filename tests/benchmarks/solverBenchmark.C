// packFoam's time step on the 5000-sphere scene of tutorials/packFoam/binarySettling
// (p = 0.5, a = 4 um, b = 2 um, soft Y = 1e6 Pa, beta 0.12, mu 0.3, muR 0.002, walled
// 160 x 160 x 200 um box), in two states:
//   dilute  just inserted (time 0: at rest, ~0.14 listed pairs and no contacts per particle)
//   dense   settled (a late time directory of the tutorial: ~4 contacts per particle)
// with 1 and 2 threads. Reported per particle-step (us), split into
//   neighbour    the rebuild test (needsRebuild), list rebuilds and the periodic re-sort
//   force        computeContactForces: gravity, pairs, walls (the contact pass)
//   integration  the two half kicks and the drift of velocity Verlet
// and memory per particle (bytes): cloud arrays, neighbour list (with its pair history and
// build bookkeeping), wall history, threaded-path scratch.
//
// Benchmarks (all built from the library: Stepper, NeighbourList, computeContactForces,
// kick/drift; the model combination is the one the case selects, as packFoam dispatches):
//   step/<scene>/threads:<t>   Stepper<Model>::step, as packFoam runs it: one iteration is
//                              one step; each repetition restarts from the stored state and
//                              runs PACKFOAM_BENCH_STEPS steps (default 2000).
//   split/<scene>/threads:<t>  the same step written out phase by phase with a clock around
//                              each phase (counters neighbour_us, force_us, integration_us,
//                              total_us per particle-step; builds; contacts and pairs per particle;
//                              memory counters bytes_*).
//   build/<scene>/threads:<t>  one NeighbourList::build (us per particle per build).
//   force/<scene>/threads:<t>  one contact pass on the frozen state (us per particle).
//
// Inputs (environment variables, or the same names as --case= --dilute= --dense= arguments):
//   PACKFOAM_BENCH_CASE    case directory for constant/ and system/controlDict
//                          (default: the tutorial in the source tree)
//   PACKFOAM_BENCH_DILUTE  time directory of the dilute state (default <case>/0 if present,
//                          else the tutorial's insertion done here: 2500 + 2500 spheres,
//                          seed 2026, largest first, as initPack does)
//   PACKFOAM_BENCH_DENSE   time directory of the settled state; dense benchmarks are
//                          skipped (a line says so) when absent
//   PACKFOAM_BENCH_STEPS   steps per repetition of step/ and split/ (default 2000)
// dt is the advisor's (deltaT auto, as in the tutorial's log); skin and resortInterval are
// the case's (system/controlDict solver{}).
//
// Run (quote medians; note the load):
//   PACKFOAM_BENCH_DENSE=/tmp/full/0.015 build-bench/tests/benchmarks/solverBenchmark
//       --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Cohesion scenes: the same dilute and dense states with the lennardJonesGap
// attraction (Eq 9, doc/cohesion.md) switched on, set in code on top of the case's
// interactionProperties (the case's own cohesion entry, if any, is not used): every species
// pair gets `bondNumber` Bo (default 1: eps = Bo m_min |g| sigma / 2.3964 per pair, from its
// own radii and lighter mass, as InteractionProperties does), walls off, cutoffTreatment plain,
// the default cohesion skin (0.1 x dmin), updateMode impulse. dt is the contact-only advisor's
// (the same for cohesion on and off, so the costs per step compare). Configurations
// cutoff c (rc/(Ri+Rj)) and update interval k, each at 1 and 2 threads:
//   cohStep/<scene>/cutoff:<c>/k:<k>/threads:<t>   Stepper<Model>::step with a CohesionSetup,
//                              as packFoam runs it (counter us_per_pstep; compare step/).
//   cohSplit/<scene>/cutoff:<c>/k:<k>/threads:<t>  the cohesion step of stepper.H written out
//                              phase by phase: neighbour_us (contact list), cohlist_us (the
//                              cohesion list's rebuild test and rebuilds), force_us (contact
//                              pass), cohesion_us (the cohesion pass at evaluation steps and
//                              adding k F_LJ), integration_us, total_us per particle-step;
//                              builds, cohbuilds, cohpairs_pp (listed), cohactive_pp (pairs in
//                              the gap range), bytes_cohlist (offset, partner, shift, reverse
//                              list, positions at build) and bytes_cohfield (net force and
//                              the per-pair strengths and owners of the cohesion workspace) per particle.
//   cohBuild/<scene>/cutoff:<c>/threads:<t>  one cohesion-list build (us per particle per build).
//   cohForce/<scene>/cutoff:<c>/threads:<t>  one cohesion pass on the frozen state (us per particle),
//                              as the dynamics run it (strengths kept from the list build, no |F| sums).
//   cohSample/<scene>/cutoff:<c>/threads:<t> the same with the per-pair |F| sums a sample asks for.
//   cohStep/ and cohSplit/ report the process CPU time (all threads) in the CPU column, the
//   other benchmarks that of the main thread (Google Benchmark's default).
// Inputs:
//   PACKFOAM_BENCH_COHESION  (or --cohesion=) the configurations, "c:k" separated by commas
//                            (default "3:1,3:10,2:1,2:10,1.5:1,1.5:10"); "none": no cohesion scenes
//   PACKFOAM_BENCH_BOND      (or --bond=) the bond number (default 1)
//   PACKFOAM_BENCH_COHSKIN   (or --cohskin=) the cohesion list skin [m] (default: LennardJonesGap::defaultSkin)
//   PACKFOAM_BENCH_FORCES    (or --forces=) a file prefix: before benchmarking, write
//                            <prefix><scene>.dat, the forces at step 0 of every particle with the
//                            first configuration (contact + gravity, cohesion, total; by origId),
//                            for the check against LAMMPS (peers/checkCohesionForces.py)
// Run the cohesion scenes only (quote medians; note the load):
//   PACKFOAM_BENCH_CASE=/tmp/bench/case PACKFOAM_BENCH_DENSE=/tmp/bench/case/0.015
//   build-cohbench/tests/benchmarks/solverBenchmark --steps=1000 --benchmark_filter='^(step|coh)'
//       --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include "box.H"
#include "contactForces.H"
#include "withContactModel.H"
#include "dictionary.H"
#include "error.H"
#include "fileOps.H"
#include "interactionProperties.H"
#include "neighbourList.H"
#include "random.H"
#include "randomSequentialAddition.H"
#include "solverControls.H"
#include "solverSetup.H"
#include "stateIO.H"
#include "stepper.H"
#include "timeStepAdvisor.H"
#include "velocityVerlet.H"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef PACKFOAM_OPENMP
#include <omp.h>
#endif

using namespace packFoam;
namespace fs = std::filesystem;

namespace
{

struct Setup
{
    fs::path caseDir;
    std::optional<Box> box;
    vector gravity = vector::Zero();
    std::optional<InteractionProperties> interactions;
    SolverControls controls;
    scalar dt = 0;
    long steps = 2000;
};

struct Scene
{
    std::string name;
    std::string source;
    SolverState state; // mass and inertia set
};

Setup setup;
std::vector<std::unique_ptr<Scene>> scenes;

void setThreads(int n)
{
#ifdef PACKFOAM_OPENMP
    omp_set_num_threads(n);
#else
    (void)n;
#endif
}

// The tutorial's insertion, in process (used when no dilute time directory is given).
SolverState insertTutorialScene(const Box& box)
{
    const std::size_t N = 5000;
    std::vector<scalar> r(N, 4e-6);
    std::vector<std::int32_t> type(N, 0);
    for (std::size_t i = 0; i < N / 2; ++i) { r[i] = 2e-6; type[i] = 1; }
    const RandomSequentialAddition rsa(box, box.bounds(), InsertionSettings{});
    Random rng(2026, Random::positions);
    const InsertionResult res = rsa.insert(r, rng);
    SolverState s;
    s.cloud.speciesNames() = {"large", "small"};
    for (std::size_t i = 0; i < N; ++i) s.cloud.addParticle(res.position[i], r[i], type[i], label(i));
    return s;
}

void prepare(SolverState& s)
{
    std::vector<scalar> rho;
    for (const auto& m : setup.interactions->materials()) rho.push_back(m.rho);
    s.cloud.setMassFromDensity(rho);
    s.cloud.check();
}

// f(model, table) with the case's contact models (withContactModel.H).
template<class F>
auto withModel(F&& f)
{
    return withContactModel(*setup.interactions, f);
}

StepperSettings stepperSettings(int threads)
{
    StepperSettings st;
    st.skin = setup.controls.skin;
    st.resortInterval = setup.controls.resortInterval;
    st.nThreads = threads;
    return st;
}

double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b)
{
    return std::chrono::duration<double>(b - a).count();
}

template<class T>
double bytes(const std::vector<T>& v)
{
    return double(v.capacity() * sizeof(T));
}

// step/: Stepper<Model>::step as packFoam runs it.
void stepBenchmark(benchmark::State& bs, const Scene* scene, int threads)
{
    setThreads(threads);
    withModel([&](auto model, const auto& coeffs) {
        using Model = decltype(model);
        ParticleCloud c = scene->state.cloud;
        Stepper<Model> stepper(model, coeffs, *setup.box, setup.gravity,
                               stepperSettings(threads), c);
        if (!scene->state.history.empty()) stepper.importHistory(scene->state.history, c);
        stepper.initialise(c, 0, setup.dt, scene->state.forcesKnown);
        const long builds0 = stepper.list().nBuilds();
        long contacts = 0;
        const auto t0 = std::chrono::steady_clock::now();
        for (auto _ : bs) contacts += stepper.step(c, setup.dt).contacts;
        const double wall = seconds(t0, std::chrono::steady_clock::now());
        const double n = double(c.size());
        bs.counters["us_per_pstep"] = wall / (double(bs.iterations()) * n) * 1e6;
        bs.counters["builds"] = double(stepper.list().nBuilds() - builds0);
        bs.counters["contacts_pp"] = double(contacts) / double(bs.iterations()) / n;
        return 0;
    });
}

// split/: Stepper<Model>::step as packFoam runs it, with the stepper's phase clock
// (phaseTimer.H) around each phase.
void splitBenchmark(benchmark::State& bs, const Scene* scene, int threads)
{
    setThreads(threads);
    withModel([&](auto model, const auto& coeffs) {
        using Model = decltype(model);
        ParticleCloud c = scene->state.cloud;
        Stepper<Model, PhaseClock> stepper(model, coeffs, *setup.box, setup.gravity, stepperSettings(threads), c);
        if (!scene->state.history.empty()) stepper.importHistory(scene->state.history, c);
        stepper.initialise(c, 0, setup.dt, scene->state.forcesKnown);
        const NeighbourList& list = stepper.list();
        const PairResults& scratch = stepper.scratch();
        const long builds0 = list.nBuilds();
        long contacts = 0;
        for (auto _ : bs) contacts += stepper.step(c, setup.dt).contacts;
        const PhaseClock& clock = stepper.timer();
        const double n = double(c.size());
        const double ps = double(bs.iterations()) * n;
        bs.counters["neighbour_us"] = clock.seconds(StepPhase::neighbourList) / ps * 1e6;
        bs.counters["force_us"] = clock.seconds(StepPhase::contactForces) / ps * 1e6;
        bs.counters["integration_us"] = clock.seconds(StepPhase::integration) / ps * 1e6;
        bs.counters["total_us"] = clock.total() / ps * 1e6;
        bs.counters["builds"] = double(list.nBuilds() - builds0);
        bs.counters["contacts_pp"] = double(contacts) / double(bs.iterations()) / n;
        bs.counters["pairs_pp"] = double(list.nPairs()) / n;

        // Memory per particle. The list's private build bookkeeping (positionAtBuild: one
        // vector per particle; origIdAtBuild: two int64 per pair) and the wall history (six
        // vectors per particle, WallContacts) are counted from their sizes.
        const double cloudB = bytes(c.position()) + bytes(c.U()) + bytes(c.omega()) + bytes(c.force()) +
                              bytes(c.torque()) + bytes(c.radius()) + bytes(c.mass()) + bytes(c.inertia()) +
                              bytes(c.typeId()) + bytes(c.origId());
        const double m = double(list.nPairs());
        const double listB = bytes(list.offset()) + bytes(list.partner()) + bytes(list.shift()) +
                             bytes(list.reverseOffset()) + bytes(list.reversePair()) + n * sizeof(vector) +
                             2 * m * sizeof(label);
        const double historyB = bytes(list.deltaT()) + 6 * n * sizeof(vector) + n; // + WallContacts::held
        // The contact pass's scratch (PairResults): the compacted contacts and wall contacts,
        // 1/|omega|, and in the threaded pass the per-contact results and the wall bookkeeping.
        const double scratchB = bytes(scratch.pair) + bytes(scratch.first) + bytes(scratch.second) +
                                bytes(scratch.separation) + bytes(scratch.distance2) + bytes(scratch.contactOf) +
                                bytes(scratch.force) + bytes(scratch.torqueI) + bytes(scratch.torqueJ) +
                                bytes(scratch.wallParticle) + bytes(scratch.wallFace) + bytes(scratch.wallForce) +
                                bytes(scratch.wallTorque) + bytes(scratch.wallFirst) + bytes(scratch.wallCount) +
                                bytes(scratch.wallTouch) + bytes(scratch.inverseSpin);
        bs.counters["bytes_cloud"] = cloudB / n;
        bs.counters["bytes_list"] = listB / n;
        bs.counters["bytes_history"] = historyB / n;
        bs.counters["bytes_scratch"] = scratchB / n;
        bs.counters["bytes_total"] = (cloudB + listB + historyB + scratchB) / n;
        return 0;
    });
}

// build/: one neighbour-list build on the stored state (history carried as in a rebuild).
void buildBenchmark(benchmark::State& bs, const Scene* scene, int threads)
{
    setThreads(threads);
    const ParticleCloud& c = scene->state.cloud;
    const scalar rmin = smallestRadius(c);
    const scalar skin = setup.controls.skin > 0 ? setup.controls.skin : 0.2 * rmin;
    NeighbourList list(skin, 1.0, true);
    if (!scene->state.history.empty()) list.importHistory(scene->state.history);
    list.build(c, *setup.box);
    const auto t0 = std::chrono::steady_clock::now();
    for (auto _ : bs) list.build(c, *setup.box);
    const double wall = seconds(t0, std::chrono::steady_clock::now());
    bs.counters["us_per_particle"] = wall / (double(bs.iterations()) * double(c.size())) * 1e6;
    bs.counters["pairs_pp"] = double(list.nPairs()) / double(c.size());
}

// force/: one contact pass on the frozen state (the history evolves as if the state were held).
void forceBenchmark(benchmark::State& bs, const Scene* scene, int threads)
{
    setThreads(threads);
    withModel([&](auto model, const auto& coeffs) {
        ParticleCloud c = scene->state.cloud;
        const Box& box = *setup.box;
        const scalar rmin = smallestRadius(c);
        NeighbourList list(setup.controls.skin > 0 ? setup.controls.skin : 0.2 * rmin, 1.0,
                           !std::is_same<decltype(model.tangential), NoTangential>::value);
        WallContacts walls(box);
        walls.resize(c.size());
        if (!scene->state.history.empty())
        {
            list.importHistory(scene->state.history);
            walls.importHistory(scene->state.history, c);
        }
        list.build(c, box);
        PairResults scratch;
        const auto t0 = std::chrono::steady_clock::now();
        for (auto _ : bs)
        {
            const ContactStatistics s = computeContactForces(model, coeffs, c, list, walls,
                                                             box, setup.gravity, setup.dt, threads, scratch);
            benchmark::DoNotOptimize(s.contacts);
        }
        const double wall = seconds(t0, std::chrono::steady_clock::now());
        bs.counters["us_per_particle"] = wall / (double(bs.iterations()) * double(c.size())) * 1e6;
        return 0;
    });
}

// ---- Cohesion scenes (header comment: cohStep/, cohSplit/, cohBuild/, cohForce/) ----

struct CohesionConfig
{
    scalar cutoff = 3; // rc / (Ri + Rj)
    int k = 1;         // updateInterval
};

scalar bondNumber = 1;
scalar cohesionSkinOption = 0; // --cohskin= [m]

// The Eq 9 setup of the benchmark: every species pair (and species-wall, unused: walls off)
// at bondNumber Bo, the given cutoff and update interval, impulse mode, default skin.
CohesionSetup cohesionSetup(const CohesionConfig& cfg)
{
    CohesionSetup cs;
    cs.model.cutoff = cfg.cutoff;
    cs.model.updateInterval = cfg.k;
    cs.model.updateMode = LennardJonesGap::UpdateMode::impulse;
    cs.model.walls = false;
    cs.model.skin = cohesionSkinOption; // 0: the default (LennardJonesGap::defaultSkin)
    const int nTypes = int(setup.interactions->materials().size());
    CohesionCoefficients cc;
    cc.byBondNumber = true;
    cc.bondNumber = bondNumber;
    cs.table.nTypes = nTypes;
    cs.table.pair.assign(std::size_t(nTypes * nTypes), cc);
    cs.table.wall.assign(std::size_t(nTypes), cc);
    return cs;
}

// The cohesion list's skin as the Stepper chooses it (skin 0: LennardJonesGap::defaultSkin).
scalar cohesionSkin(const CohesionSetup& cs, const ParticleCloud& c)
{
    return cs.model.skin > 0 ? cs.model.skin : cs.model.defaultSkin(smallestRadius(c));
}

// cohStep/: Stepper<Model>::step with cohesion, as packFoam runs it.
void cohesionStepBenchmark(benchmark::State& bs, const Scene* scene, CohesionConfig cfg, int threads)
{
    setThreads(threads);
    const CohesionSetup cs = cohesionSetup(cfg);
    withModel([&](auto model, const auto& coeffs) {
        using Model = decltype(model);
        ParticleCloud c = scene->state.cloud;
        Stepper<Model> stepper(model, coeffs, *setup.box, setup.gravity,
                               stepperSettings(threads), c, &cs);
        if (!scene->state.history.empty()) stepper.importHistory(scene->state.history, c);
        stepper.initialise(c, 0, setup.dt, scene->state.forcesKnown);
        const long builds0 = stepper.list().nBuilds();
        const long cohBuilds0 = stepper.cohesionList()->nBuilds();
        long contacts = 0;
        const auto t0 = std::chrono::steady_clock::now();
        for (auto _ : bs) contacts += stepper.step(c, setup.dt).contacts;
        const double wall = seconds(t0, std::chrono::steady_clock::now());
        const double n = double(c.size());
        bs.counters["us_per_pstep"] = wall / (double(bs.iterations()) * n) * 1e6;
        bs.counters["builds"] = double(stepper.list().nBuilds() - builds0);
        bs.counters["cohbuilds"] = double(stepper.cohesionList()->nBuilds() - cohBuilds0);
        bs.counters["contacts_pp"] = double(contacts) / double(bs.iterations()) / n;
        bs.counters["cohpairs_pp"] = double(stepper.cohesionList()->nPairs()) / n;
        bs.counters["cohactive_pp"] = double(stepper.lastCohesionStatistics().activePairs) / n;
        return 0;
    });
}

// cohSplit/: Stepper<Model>::step with cohesion, with the stepper's phase clock
// (phaseTimer.H) around each phase.
void cohesionSplitBenchmark(benchmark::State& bs, const Scene* scene, CohesionConfig cfg, int threads)
{
    setThreads(threads);
    const CohesionSetup cs = cohesionSetup(cfg);
    withModel([&](auto model, const auto& coeffs) {
        using Model = decltype(model);
        ParticleCloud c = scene->state.cloud;
        Stepper<Model, PhaseClock> stepper(model, coeffs, *setup.box, setup.gravity, stepperSettings(threads), c, &cs);
        if (!scene->state.history.empty()) stepper.importHistory(scene->state.history, c);
        stepper.initialise(c, 0, setup.dt, scene->state.forcesKnown);
        const NeighbourList& list = stepper.list();
        const NeighbourList& cohList = *stepper.cohesionList();
        const CohesionField& field = *stepper.dynamicsCohesionField();
        const long builds0 = list.nBuilds(), cohBuilds0 = cohList.nBuilds();
        long contacts = 0;
        for (auto _ : bs) contacts += stepper.step(c, setup.dt).contacts;
        const PhaseClock& clock = stepper.timer();
        const double n = double(c.size());
        const double ps = double(bs.iterations()) * n;
        bs.counters["neighbour_us"] = clock.seconds(StepPhase::neighbourList) / ps * 1e6;
        bs.counters["cohlist_us"] = clock.seconds(StepPhase::cohesionList) / ps * 1e6;
        bs.counters["force_us"] = clock.seconds(StepPhase::contactForces) / ps * 1e6;
        bs.counters["cohesion_us"] = clock.seconds(StepPhase::cohesionForces) / ps * 1e6;
        bs.counters["integration_us"] = clock.seconds(StepPhase::integration) / ps * 1e6;
        bs.counters["total_us"] = clock.total() / ps * 1e6;
        bs.counters["builds"] = double(list.nBuilds() - builds0);
        bs.counters["cohbuilds"] = double(cohList.nBuilds() - cohBuilds0);
        bs.counters["contacts_pp"] = double(contacts) / double(bs.iterations()) / n;
        bs.counters["cohpairs_pp"] = double(cohList.nPairs()) / n;
        bs.counters["cohactive_pp"] = double(stepper.lastCohesionStatistics().activePairs) / n;
        // Memory per particle of the cohesion list (no history: no deltaT, no origIds at
        // build; its private positions at build, one vector per particle, counted by size)
        // and of the cohesion field (the per-pair scratch is used by the threaded path only).
        const double listB = bytes(cohList.offset()) + bytes(cohList.partner()) + bytes(cohList.shift()) +
                             bytes(cohList.reverseOffset()) + bytes(cohList.reversePair()) + n * sizeof(vector);
        const double fieldB =
            bytes(field.force) + bytes(field.magnitude) + bytes(stepper.cohesionWorkspace()->strength) +
            bytes(stepper.cohesionWorkspace()->owner);
        bs.counters["bytes_cohlist"] = listB / n;
        bs.counters["bytes_cohfield"] = fieldB / n;
        return 0;
    });
}

// cohBuild/: one cohesion-list build on the stored state.
void cohesionBuildBenchmark(benchmark::State& bs, const Scene* scene, CohesionConfig cfg, int threads)
{
    setThreads(threads);
    const CohesionSetup cs = cohesionSetup(cfg);
    const ParticleCloud& c = scene->state.cloud;
    NeighbourList list(cohesionSkin(cs, c), cs.model.cutoff, false);
    list.build(c, *setup.box);
    const auto t0 = std::chrono::steady_clock::now();
    for (auto _ : bs) list.build(c, *setup.box);
    const double wall = seconds(t0, std::chrono::steady_clock::now());
    bs.counters["us_per_particle"] = wall / (double(bs.iterations()) * double(c.size())) * 1e6;
    bs.counters["cohpairs_pp"] = double(list.nPairs()) / double(c.size());
}

// cohForce/: one cohesion pass on the frozen state.
void cohesionForceBenchmark(benchmark::State& bs, const Scene* scene, CohesionConfig cfg, int threads, bool magnitudes)
{
    setThreads(threads);
    const CohesionSetup cs = cohesionSetup(cfg);
    const ParticleCloud& c = scene->state.cloud;
    const int passThreads = c.size() < StepperSettings().parallelThreshold ? 1 : threads;
    NeighbourList list(cohesionSkin(cs, c), cs.model.cutoff, false);
    list.build(c, *setup.box);
    CohesionField field;
    CohesionWorkspace ws; // the per-pair strengths, computed once per list build as in a run
    long active = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (auto _ : bs)
    {
        active = computeCohesionForces(cs.model, cs.table, c, list, *setup.box, setup.gravity, passThreads, field, ws,
                                       magnitudes)
                     .activePairs;
        benchmark::DoNotOptimize(field.force.data());
    }
    const double wall = seconds(t0, std::chrono::steady_clock::now());
    bs.counters["us_per_particle"] = wall / (double(bs.iterations()) * double(c.size())) * 1e6;
    bs.counters["cohactive_pp"] = double(active) / double(c.size());
    // Pairs across the threads' range boundaries (evaluated by both threads: cohesionForces.H).
    bs.counters["boundary_pp"] = double(ws.boundaryPairs) / double(c.size());
}

// --forces=: the forces at step 0 (contact pass with gravity and walls, the cohesion pass,
// their sum: what Stepper::initialise leaves with k = 1), one row per particle by origId.
void writeInitialForces(const std::string& file, const Scene& scene, const CohesionConfig& cfg)
{
    const CohesionSetup cs = cohesionSetup(cfg);
    withModel([&](auto model, const auto& coeffs) {
        ParticleCloud c = scene.state.cloud;
        const Box& box = *setup.box;
        const scalar rmin = smallestRadius(c);
        NeighbourList list(setup.controls.skin > 0 ? setup.controls.skin : 0.2 * rmin, 1.0,
                           !std::is_same<decltype(model.tangential), NoTangential>::value);
        WallContacts walls(box);
        walls.resize(c.size());
        if (!scene.state.history.empty())
        {
            list.importHistory(scene.state.history);
            walls.importHistory(scene.state.history, c);
        }
        list.build(c, box);
        PairResults scratch;
        computeContactForces(model, coeffs, c, list, walls, box, setup.gravity, setup.dt,
                             1, scratch);
        NeighbourList cohList(cohesionSkin(cs, c), cs.model.cutoff, false);
        cohList.build(c, box);
        CohesionField field;
        computeCohesionForces(cs.model, cs.table, c, cohList, box, setup.gravity, 1, field);
        std::string text = "# forces at step 0 of " + scene.source + ", cohesion cutoff " +
                           std::to_string(cfg.cutoff) + ", bondNumber " + std::to_string(bondNumber) +
                           "\n# origId  m [kg]  Fcontact_x Fcontact_y Fcontact_z [N] (with gravity)  Fcoh_x Fcoh_y Fcoh_z [N]"
                           "  F_x F_y F_z [N] (total)\n";
        std::vector<std::size_t> byId(c.size());
        for (std::size_t p = 0; p < c.size(); ++p) byId[p] = p;
        std::sort(byId.begin(), byId.end(), [&](std::size_t a, std::size_t b) { return c.origId()[a] < c.origId()[b]; });
        char line[512];
        for (std::size_t p : byId)
        {
            const vector& f = c.force()[p];
            const vector& h = field.force[p];
            const vector t = f + h;
            std::snprintf(line, sizeof line, "%ld %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
                          long(c.origId()[p]), c.mass()[p], f[0], f[1], f[2], h[0], h[1], h[2], t[0], t[1], t[2]);
            text += line;
        }
        writeFileAtomic(file, text);
        return 0;
    });
}

std::vector<CohesionConfig> parseCohesionConfigs(const std::string& spec)
{
    std::vector<CohesionConfig> out;
    if (spec == "none") return out;
    const std::string s = spec.empty() ? "3:1,3:10,2:1,2:10,1.5:1,1.5:10" : spec;
    std::size_t pos = 0;
    while (pos <= s.size())
    {
        const std::size_t end = std::min(s.find(',', pos), s.size());
        const std::string item = s.substr(pos, end - pos);
        const std::size_t colon = item.find(':');
        CohesionConfig cfg;
        try
        {
            const std::string c = item.substr(0, colon);
            std::size_t used = 0;
            cfg.cutoff = std::stod(c, &used);
            if (used != c.size()) throw std::invalid_argument(c);
            if (colon != std::string::npos)
            {
                const std::string k = item.substr(colon + 1);
                cfg.k = std::stoi(k, &used);
                if (used != k.size()) throw std::invalid_argument(k);
            }
        }
        catch (const std::exception&)
        {
            throw FatalError("cohesion configuration '" + item + "' in '" + s +
                             "' (--cohesion= or PACKFOAM_BENCH_COHESION): expected cutoff:updateInterval, "
                             "e.g. 3:1,2:10, or none");
        }
        if (cfg.cutoff <= 1 || cfg.k < 1)
            throw FatalError("cohesion configuration '" + item + "' (--cohesion= or PACKFOAM_BENCH_COHESION): "
                             "cutoff must exceed 1 and updateInterval be at least 1");
        out.push_back(cfg);
        pos = end + 1;
    }
    return out;
}

std::string cutoffName(scalar c)
{
    char b[32];
    std::snprintf(b, sizeof b, "%g", c);
    return b;
}

std::string option(int& argc, char** argv, const std::string& flag, const char* env)
{
    std::string value;
    if (const char* e = std::getenv(env)) value = e;
    const std::string prefix = "--" + flag + "=";
    int out = 1;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        if (a.rfind(prefix, 0) == 0) value = a.substr(prefix.size());
        else argv[out++] = argv[i];
    }
    argc = out;
    return value;
}

} // namespace

int main(int argc, char** argv)
{
    std::string caseDir = option(argc, argv, "case", "PACKFOAM_BENCH_CASE");
    std::string dilute = option(argc, argv, "dilute", "PACKFOAM_BENCH_DILUTE");
    std::string dense = option(argc, argv, "dense", "PACKFOAM_BENCH_DENSE");
    const std::string steps = option(argc, argv, "steps", "PACKFOAM_BENCH_STEPS");
    const std::string cohesionSpec = option(argc, argv, "cohesion", "PACKFOAM_BENCH_COHESION");
    const std::string bond = option(argc, argv, "bond", "PACKFOAM_BENCH_BOND");
    const std::string cohSkin = option(argc, argv, "cohskin", "PACKFOAM_BENCH_COHSKIN");
    if (!cohSkin.empty()) cohesionSkinOption = std::stod(cohSkin);
    const std::string forcesPrefix = option(argc, argv, "forces", "PACKFOAM_BENCH_FORCES");
    if (caseDir.empty()) caseDir = std::string(PACKFOAM_SOURCE_DIR) + "/tutorials/packFoam/binarySettling";
    if (!steps.empty()) setup.steps = std::stol(steps);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

    std::vector<CohesionConfig> cohesionConfigs;
    try
    {
        cohesionConfigs = parseCohesionConfigs(cohesionSpec);
        if (!bond.empty())
        {
            std::size_t used = 0;
            try { bondNumber = std::stod(bond, &used); }
            catch (const std::exception&) { used = 0; }
            if (used != bond.size() || !(bondNumber > 0))
                throw FatalError("bond number '" + bond + "' (--bond= or PACKFOAM_BENCH_BOND): expected a number > 0");
        }
        setup.caseDir = caseDir;
        setup.box = Box::read(setup.caseDir);
        setup.gravity = readGravity(setup.caseDir);
        setup.controls = SolverControls::read(Dictionary::readFile(setup.caseDir / "system" / "controlDict"));

        // Dilute: a time directory, the case's 0, or the tutorial's insertion done here.
        auto diluteScene = std::make_unique<Scene>();
        diluteScene->name = "dilute";
        if (dilute.empty() && fs::exists(setup.caseDir / "0" / "lagrangian")) dilute = (setup.caseDir / "0").string();
        if (!dilute.empty())
        {
            diluteScene->state = readSolverState(dilute);
            diluteScene->source = dilute;
        }
        else
        {
            diluteScene->state = insertTutorialScene(*setup.box);
            diluteScene->source = "in-process insertion (seed 2026, largest first)";
        }
        const SpeciesRadii radii = speciesRadii(diluteScene->state.cloud);
        setup.interactions.emplace(InteractionProperties::read(setup.caseDir, diluteScene->state.cloud.speciesNames(),
                                                               radii.mean, radii.min));
        prepare(diluteScene->state);
        const scalar impact = expectedImpactSpeed(setup.controls, diluteScene->state.cloud, *setup.box, setup.gravity);
        TimeStepAdvisorSettings as = setup.controls.advisor;
        setup.dt = adviseTimeStep(*setup.interactions, true, impact, as)
                       .dtMax;
        scenes.push_back(std::move(diluteScene));

        if (!dense.empty() && fs::exists(fs::path(dense) / "lagrangian"))
        {
            auto d = std::make_unique<Scene>();
            d->name = "dense";
            d->source = dense;
            d->state = readSolverState(dense);
            prepare(d->state);
            scenes.push_back(std::move(d));
        }
        else
        {
            std::printf("solverBenchmark: no dense state (set PACKFOAM_BENCH_DENSE or --dense= to a settled time "
                        "directory): dense benchmarks skipped\n");
        }
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "solverBenchmark: %s\n", e.what());
        return 1;
    }

    std::printf("solverBenchmark: case %s, dt %.6g s (advisor), skin %s, resortInterval %ld, %ld steps per repetition\n",
                setup.caseDir.c_str(), setup.dt,
                setup.controls.skin > 0 ? std::to_string(setup.controls.skin).c_str() : "0.1 x dmin",
                long(setup.controls.resortInterval), setup.steps);
    for (const auto& s : scenes)
        std::printf("  scene %s: %zu particles from %s%s\n", s->name.c_str(), s->state.cloud.size(), s->source.c_str(),
                    s->state.forcesKnown ? " (forces and history read)" : "");

    if (!cohesionConfigs.empty())
    {
        std::printf("  cohesion scenes: lennardJonesGap, bondNumber %g, walls off, plain cutoff, default skin, "
                    "impulse; (cutoff:k)", bondNumber);
        for (const auto& cfg : cohesionConfigs) std::printf(" %g:%d", cfg.cutoff, cfg.k);
        std::printf("\n");
    }
    if (!forcesPrefix.empty() && !cohesionConfigs.empty())
    {
        try
        {
            for (const auto& s : scenes)
            {
                const std::string file = forcesPrefix + s->name + ".dat";
                writeInitialForces(file, *s, cohesionConfigs.front());
                std::printf("  forces at step 0 of %s (cutoff %g) written to %s\n", s->name.c_str(),
                            cohesionConfigs.front().cutoff, file.c_str());
            }
        }
        catch (const std::exception& e)
        {
            std::fprintf(stderr, "solverBenchmark: %s\n", e.what());
            return 1;
        }
    }

    for (const auto& s : scenes)
        for (int threads : {1, 2})
        {
            const std::string tag = s->name + "/threads:" + std::to_string(threads);
            const Scene* sp = s.get();
            benchmark::RegisterBenchmark(("step/" + tag).c_str(), stepBenchmark, sp, threads)
                ->Iterations(setup.steps)->Unit(benchmark::kMicrosecond)->UseRealTime();
            benchmark::RegisterBenchmark(("split/" + tag).c_str(), splitBenchmark, sp, threads)
                ->Iterations(setup.steps)->Unit(benchmark::kMicrosecond)->UseRealTime();
            benchmark::RegisterBenchmark(("build/" + tag).c_str(), buildBenchmark, sp, threads)
                ->Unit(benchmark::kMicrosecond)->UseRealTime();
            benchmark::RegisterBenchmark(("force/" + tag).c_str(), forceBenchmark, sp, threads)
                ->Unit(benchmark::kMicrosecond)->UseRealTime();
            // Cohesion scenes: the list build and the frozen pass once per cutoff.
            std::vector<scalar> cutoffsDone;
            for (const CohesionConfig& cfg : cohesionConfigs)
            {
                const std::string c = "cutoff:" + cutoffName(cfg.cutoff);
                const std::string ctag = s->name + "/" + c + "/k:" + std::to_string(cfg.k) + "/threads:" +
                                         std::to_string(threads);
                benchmark::RegisterBenchmark(("cohStep/" + ctag).c_str(), cohesionStepBenchmark, sp, cfg, threads)
                    ->Iterations(setup.steps)->Unit(benchmark::kMicrosecond)->UseRealTime()->MeasureProcessCPUTime();
                benchmark::RegisterBenchmark(("cohSplit/" + ctag).c_str(), cohesionSplitBenchmark, sp, cfg, threads)
                    ->Iterations(setup.steps)->Unit(benchmark::kMicrosecond)->UseRealTime()->MeasureProcessCPUTime();
                if (std::find(cutoffsDone.begin(), cutoffsDone.end(), cfg.cutoff) != cutoffsDone.end()) continue;
                cutoffsDone.push_back(cfg.cutoff);
                const std::string btag = s->name + "/" + c + "/threads:" + std::to_string(threads);
                benchmark::RegisterBenchmark(("cohBuild/" + btag).c_str(), cohesionBuildBenchmark, sp, cfg, threads)
                    ->Unit(benchmark::kMicrosecond)->UseRealTime();
                benchmark::RegisterBenchmark(("cohForce/" + btag).c_str(), cohesionForceBenchmark, sp, cfg, threads,
                                             false)
                    ->Unit(benchmark::kMicrosecond)->UseRealTime();
                benchmark::RegisterBenchmark(("cohSample/" + btag).c_str(), cohesionForceBenchmark, sp, cfg, threads,
                                             true)
                    ->Unit(benchmark::kMicrosecond)->UseRealTime();
            }
        }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
