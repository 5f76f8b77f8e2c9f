// The time loop of packFoam for one contact-model combination (the dispatch in packFoam.C
// instantiates it per combination). Writes go through Time::writeTimeDir (staged, then
// renamed), after a stability check, so nothing half-written or unstable reaches disk.
#pragma once

#include "Time.H"
#include "box.H"
#include "functionObjects.H"
#include "interactionProperties.H"
#include "messageStream.H"
#include "remainingTime.H"
#include "solverControls.H"
#include "solverSetup.H"
#include "stabilityGuard.H"
#include "stopSignals.H"
#include "stateIO.H"
#include "stepper.H"
#include "vtkCloudWriter.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#ifdef PACKFOAM_OPENMP
#include <omp.h>
#endif

namespace packFoam
{

// Particle-particle contacts per particle (the coordination of each particle, for VTK).
inline std::vector<scalar> coordination(const ParticleCloud& c, const NeighbourList& list)
{
    std::vector<scalar> z(c.size(), 0);
    forEachListedPair(c, list, [&](std::size_t i, std::size_t j, std::size_t, const vector&, scalar r2) {
        const scalar s = c.radius()[i] + c.radius()[j];
        if (r2 < s * s) { z[i] += 1; z[j] += 1; }
    });
    return z;
}

inline std::string duration(double s)
{
    char b[64];
    if (s < 120) std::snprintf(b, sizeof b, "%.0f s", s);
    else if (s < 7200) std::snprintf(b, sizeof b, "%.0f min", s / 60);
    else std::snprintf(b, sizeof b, "%.1f h", s / 3600);
    return b;
}

// The advisor's settings for this case: the controls and cohesion.
inline TimeStepAdvisorSettings advisorSettingsFor(const SolverControls& controls, const InteractionProperties& interactions,
                                                  const vector& gravity)
{
    TimeStepAdvisorSettings s = controls.advisor;
    if (interactions.hasCohesion())
    {
        s.cohesion = true;
        s.cohesionModel = interactions.cohesionModel();
        s.cohesionTable = interactions.cohesionTable();
        s.gravity = gravity.norm();
    }
    return s;
}

template<class Model>
int runDem(const Model& model, const typename Model::Table& table, Time& runTime, const Box& box, const vector& gravity,
           const InteractionProperties& interactions, const SolverControls& controls,
           const TimeStepAdvice& /*advice*/, SolverState& state, FunctionObjectList& functions)
{
    ParticleCloud& cloud = state.cloud;
    const auto caseDir = runTime.caseDir();

    StepperSettings st;
    st.skin = controls.skin;
    st.resortInterval = controls.resortInterval;
    st.parallelThreshold = std::size_t(controls.parallelThreshold);
    st.adaptiveThreads = controls.adaptiveThreads;
#ifdef PACKFOAM_OPENMP
    st.nThreads = controls.nThreads > 0 ? controls.nThreads : omp_get_max_threads();
#else
    st.nThreads = 1;
#endif
    std::unique_ptr<CohesionSetup> cohesion;
    if (interactions.hasCohesion())
        cohesion = std::make_unique<CohesionSetup>(CohesionSetup{interactions.cohesionModel(), interactions.cohesionTable()});
    Stepper<Model> stepper(model, table, box, gravity, st, cloud, cohesion.get());
    // Cohesion is a source of energy: the energy-growth guard does not apply.
    GuardSettings guards = controls.guards;
    if (cohesion) guards.energyCheck = false;
    if (!state.history.empty()) stepper.importHistory(state.history, cloud);
    stepper.initialise(cloud, runTime.timeIndex(), runTime.deltaT(), state.forcesKnown);
    Info() << "Neighbour list: skin " << stepper.list().skin() << " m, " << stepper.list().nPairs() << " pairs; "
           << st.nThreads << " thread(s); rotation " << (Stepper<Model>::rotation ? "on" : "off")
           << (stepper.cohesionList() ? "; cohesion list: skin " + [&] { std::ostringstream o; o << stepper.cohesionList()->skin(); return o.str(); }()
                                            + " m, cutoff " + [&] { std::ostringstream o; o << stepper.cohesionList()->rangeFactor(); return o.str(); }()
                                            + " (Ri + Rj), " + std::to_string(stepper.cohesionList()->nPairs()) + " pairs"
                                      : std::string())
           << (state.forcesKnown ? "; restart: forces and " + std::to_string(state.history.size()) + " history records read" : "")
           << "\n\n";

    // VTK series: continue it, forgetting steps after the start (a restart from an earlier
    // time). Such a restart says what happens to the later output, as OpenFOAM users expect:
    // the dropped .pvd steps, and the later time directories, which stay in place and are
    // overwritten as the run reaches them (OpenFOAM does the same).
    VtkCloudSeries vtk(caseDir / "VTK");
    {
        const std::vector<VtkSeriesStep> dropped = vtk.truncateAfter(runTime.value());
        std::vector<std::string> later;
        for (const TimeDir& t : timeDirectories(caseDir))
            if (t.value > runTime.value() && t.name != runTime.startTimeName()) later.push_back(t.name);
        if (!dropped.empty() || !later.empty())
        {
            auto list = [](const std::vector<std::string>& names) {
                std::string s;
                for (std::size_t i = 0; i < names.size(); ++i)
                    if (names.size() <= 8 || i < 3 || i + 3 >= names.size())
                        s += (names.size() > 8 && i + 3 == names.size() ? " ..." : "") + std::string(" ") + names[i];
                return s;
            };
            std::vector<std::string> steps;
            for (const VtkSeriesStep& d : dropped) steps.push_back(runTime.timeName(d.time) + " (" + d.file + ")");
            std::string text = "restart from t = " + runTime.startTimeName() + " s, before the latest output of the case:";
            if (!dropped.empty())
                text += "\n    " + vtk.pvdFile().string() + ": dropped the " + std::to_string(dropped.size())
                        + " later step(s)" + list(steps) + "; their .vtp files stay on disk until this run writes"
                        + " the same indices again";
            if (!later.empty())
                text += "\n    the " + std::to_string(later.size()) + " later time director" + (later.size() == 1 ? "y" : "ies")
                        + list(later) + " are left in place (as OpenFOAM does): each is overwritten when this run "
                        + "writes that time; those it does not reach (endTime " + runTime.timeName(runTime.endTime())
                        + " s, or other write times) stay from the earlier run. Remove them first for a "
                        + "series of this run only";
            warning(text);
        }
    }
    if (!std::filesystem::exists(caseDir / "VTK" / "walls.vtp")) writeBoxVtp(caseDir / "VTK" / "walls.vtp", box.min(), box.max());
    auto writeVtk = [&] {
        const std::vector<scalar> z = coordination(cloud, stepper.list());
        VtkExtraFields extra;
        extra.addVector("force", cloud.force());
        extra.addScalar("coordination", z);
        vtk.write(runTime.value(), cloud, extra);
    };
    if (vtk.steps().empty() || vtk.steps().back().time < runTime.value()) writeVtk();

    // Function objects: read by the caller (packFoam.C) before anything was written.
    auto functionState = [&](bool withStatistics) {
        FunctionObjectState s;
        s.cloud = &cloud;
        s.box = &box;
        s.gravity = gravity;
        s.contactList = &stepper.list();
        s.contactStatistics = withStatistics ? &stepper.lastStatistics() : nullptr;
        s.cohesion = stepper.cohesionField(cloud);
        s.speciesNames = cloud.speciesNames();
        return s;
    };
    if (!functions.empty())
    {
        functions.readState(runTime.startTimePath());
        functions.start(caseDir, runTime.startTimeName(), runTime.value(), functionState(!state.forcesKnown));
        Info() << functions.size() << " function object(s) writing to postProcessing/<name>/" << runTime.startTimeName() << "\n";
    }

    const vector floor = floorPoint(box, gravity);
    // The energy guard's baseline: the uninterrupted run's start, carried by restarts.
    const EnergyState start = readEnergyBaseline(runTime.startTimePath()).value_or(energies(cloud, gravity, floor));
    scalar maxOverlapSinceCheck = 0;
    long maxOverlapParticle = -1;
    const auto t0 = std::chrono::steady_clock::now();
    long steps = 0;
    const double particles = double(cloud.size());
    const label startIndex = runTime.timeIndex();
    // The time left of the progress line: the recent cost per step, grown as the pile forms
    // over the free fall from the top of the box (remainingTime.H).
    const scalar g = gravity.norm();
    const scalar height = g > 0 ? std::abs((box.max() - box.min()).dot(gravity / g)) : 0;
    RemainingTime remaining(g > 0 ? std::sqrt(2 * height / g) : 0);
    remaining.sample(0, runTime.value(), 0);

    // The deltaT that would be safe, for a failure's diagnosis: the advisor at the current
    // speeds, unless the state has already blown up (speeds beyond 10 x the impact speed
    // say nothing about the case), then at the case's impact speed.
    auto safeDt = [&] {
        const scalar vCase = expectedImpactSpeed(controls, cloud, box, gravity);
        scalar vmax = 0;
        for (const vector& U : cloud.U()) vmax = std::isfinite(U.norm()) ? std::max(vmax, U.norm()) : vmax;
        const scalar v = vmax > 10 * vCase ? vCase : std::max(vmax, vCase);
        const TimeStepAdvisorSettings s = advisorSettingsFor(controls, interactions, gravity);
        return adviseTimeStep(interactions.species(), model, table, true, v, s).dtMax;
    };

    while (runTime.loop())
    {
        const scalar dt = runTime.deltaT();
        const ContactStatistics stats = stepper.step(cloud, dt);
        ++steps;
        // Function objects sample only a state that passed the stability check.
        const bool functionsDue = !functions.empty() && functions.due(runTime.timeIndex(), runTime.value(), dt);
        if (stats.maxOverlapRatio > maxOverlapSinceCheck)
        {
            maxOverlapSinceCheck = stats.maxOverlapRatio;
            maxOverlapParticle = stats.maxOverlapParticle;
        }
        const bool report = (runTime.timeIndex() - startIndex) % controls.reportInterval == 0 || runTime.writeTime();
        const bool check = report || runTime.writeTime() || functionsDue || steps % controls.checkInterval == 0;
        EnergyState now;
        if (check)
        {
            now = energies(cloud, gravity, floor);
            checkStability(cloud, guards, maxOverlapSinceCheck, maxOverlapParticle, now, start, dt,
                           safeDt, runTime.value());
        }
        if (functionsDue) functions.execute(runTime.value(), functionState(true));
        // runTimeModifiable: a controlDict edited during the run (stopAt writeNow, endTime,
        // writeInterval) takes effect at the report (one stat of the file when unchanged).
        if (report) runTime.readModifiedControlDict();
        // SIGTERM / SIGINT: finish this step, write it (OpenFOAM's stopAt writeNow), stop.
        if (stopSignalReceived() && !runTime.writeTime()) runTime.writeAndEnd();
        if (functionsDue && functions.stopRequested())
        {
            Info() << "\n" << functions.stopMessage() << "\n\n";
            runTime.writeAndEnd();
        }
        if (report)
        {
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const double rate = wall > 0 ? steps * particles / wall : 0;
            remaining.sample(wall, runTime.value(), steps);
            const double left = remaining.secondsLeft(runTime.endTime(), dt);
            const long total = stats.contacts + stats.wallContacts;
            // The percent of endTime reached (t / endTime; a restart's earlier part counts).
            const double done = runTime.endTime() > 0 ? std::min(100.0, 100.0 * runTime.value() / runTime.endTime()) : 100.0;
            std::printf("Time = %s  (%.1f %%)\n    step %ld  deltaT = %.4g s  contacts %ld (walls %ld, sliding %.1f%%)  "
                        "max overlap/R %.3g  K/Ug %.4g\n    %.3g particle-steps/s (%.3g us per particle-step)  "
                        "time left ~%s\n",
                        // a write time's name (precision raised if needed); otherwise the time at the
                        // case's timePrecision, so reports at odd times do not raise it
                        (runTime.writeTime() ? runTime.timeName() : runTime.timeName(runTime.value())).c_str(),
                        done,
                        long(runTime.timeIndex()), dt, stats.contacts, stats.wallContacts,
                        total ? 100.0 * stats.sliding / total : 0.0, maxOverlapSinceCheck,
                        now.gravitational > 0 ? (now.translational + now.rotational) / now.gravitational : 0.0,
                        rate, rate > 0 ? 1e6 / rate : 0.0, duration(left).c_str());
            printExecutionTime(runTime);
            std::fflush(stdout);
        }
        if (check) maxOverlapSinceCheck = 0;
        if (runTime.writeTime())
        {
            const ContactHistory history = stepper.exportHistory(cloud);
            const std::string name = runTime.timeName();
            const auto format = runTime.writeFormat() == Time::WriteFormat::binary ? WriteFormat::binary : WriteFormat::ascii;
            runTime.writeTimeDir([&](const std::filesystem::path& dir) {
                writeSolverState(dir, name, cloud, history, format);
                writeEnergyBaseline(dir, start);
                functions.writeState(dir);
            });
            writeVtk();
        }
    }
    if (stopSignalReceived())
    {
        std::fflush(stdout);
        std::fprintf(stderr, "\npackFoam: stopped by %s at t = %s s after finishing the step; time %s is written "
                             "and a restart continues from it exactly.\n",
                     stopSignalName(), runTime.timeName().c_str(), runTime.timeName().c_str());
        return 128 + stopSignalNumber();
    }
    printEnd();
    return 0;
}

} // namespace packFoam
