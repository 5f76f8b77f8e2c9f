// The time loop of packFoam for one contact-model combination (the dispatch in packFoam.C
// instantiates it per combination). Writes go through Time::writeTimeDir (staged, then
// renamed), after a stability check, so nothing half-written or unstable reaches disk.
#pragma once

#include "Time.H"
#include "box.H"
#include "interactionProperties.H"
#include "messageStream.H"
#include "solverControls.H"
#include "solverSetup.H"
#include "stabilityGuard.H"
#include "stateIO.H"
#include "stepper.H"
#include "vtkCloudWriter.H"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#ifdef PACKFOAM_OPENMP
#include <omp.h>
#endif

namespace packFoam
{

// Particle-particle contacts per particle (the coordination of each particle, for VTK).
inline std::vector<scalar> coordination(const ParticleCloud& c, const NeighbourList& list)
{
    std::vector<scalar> z(c.size(), 0);
    for (std::size_t i = 0; i < c.size(); ++i)
        for (int k = list.offset()[i]; k < list.offset()[i + 1]; ++k)
        {
            const std::size_t j = std::size_t(list.partner()[std::size_t(k)]);
            vector d = c.position()[i] - c.position()[j];
            if (list.hasShift()) d -= list.shift()[std::size_t(k)];
            const scalar s = c.radius()[i] + c.radius()[j];
            if (d.squaredNorm() < s * s) { z[i] += 1; z[j] += 1; }
        }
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

template<class Model>
int runDem(const Model& model, Time& runTime, const Box& box, const vector& gravity,
           const InteractionProperties& interactions, const SolverControls& controls,
           const TimeStepAdvice& /*advice*/, SolverState& state)
{
    ParticleCloud& cloud = state.cloud;
    const auto caseDir = runTime.caseDir();

    StepperSettings st;
    st.skin = controls.skin;
    st.resortInterval = controls.resortInterval;
#ifdef PACKFOAM_OPENMP
    st.nThreads = controls.nThreads > 0 ? controls.nThreads : omp_get_max_threads();
#else
    st.nThreads = 1;
#endif
    Stepper<Model> stepper(model, interactions.coefficients(), box, gravity, st, cloud);
    if (!state.history.empty()) stepper.importHistory(state.history, cloud);
    stepper.initialise(cloud, runTime.timeIndex(), runTime.deltaT(), state.forcesKnown);
    Info() << "Neighbour list: skin " << stepper.list().skin() << " m, " << stepper.list().nPairs() << " pairs; "
           << st.nThreads << " thread(s); rotation " << (Stepper<Model>::rotation ? "on" : "off")
           << (state.forcesKnown ? "; restart: forces and " + std::to_string(state.history.size()) + " history records read" : "")
           << "\n\n";

    // VTK series: continue it, forgetting steps after the start (a restart).
    VtkCloudSeries vtk(caseDir / "VTK");
    vtk.truncateAfter(runTime.value());
    if (!std::filesystem::exists(caseDir / "VTK" / "walls.vtp")) writeBoxVtp(caseDir / "VTK" / "walls.vtp", box.min(), box.max());
    auto writeVtk = [&] {
        const std::vector<scalar> z = coordination(cloud, stepper.list());
        VtkExtraFields extra;
        extra.addVector("force", cloud.force());
        extra.addScalar("coordination", z);
        vtk.write(runTime.value(), cloud, extra);
    };
    if (vtk.steps().empty() || vtk.steps().back().time < runTime.value()) writeVtk();

    const vector floor = floorPoint(box, gravity);
    const EnergyState start = energies(cloud, gravity, floor);
    scalar maxOverlapSinceCheck = 0;
    long maxOverlapParticle = -1;
    const auto t0 = std::chrono::steady_clock::now();
    long steps = 0;
    const double particles = double(cloud.size());
    const label startIndex = runTime.timeIndex();

    auto safeDt = [&] {
        scalar vmax = 0;
        for (const vector& U : cloud.U()) vmax = std::isfinite(U.norm()) ? std::max(vmax, U.norm()) : vmax;
        TimeStepAdvisorSettings s = controls.advisor;
        s.viscousRolling = interactions.viscousRolling();
        return adviseTimeStep(interactions.species(), interactions.coefficients(), true,
                              std::max(vmax, expectedImpactSpeed(controls, cloud, box, gravity)), s)
            .dtMax;
    };

    while (runTime.loop())
    {
        const scalar dt = runTime.deltaT();
        const ContactStatistics stats = stepper.step(cloud, dt);
        ++steps;
        if (stats.maxOverlapRatio > maxOverlapSinceCheck)
        {
            maxOverlapSinceCheck = stats.maxOverlapRatio;
            maxOverlapParticle = stats.maxOverlapParticle;
        }
        const bool report = (runTime.timeIndex() - startIndex) % controls.reportInterval == 0 || runTime.writeTime();
        const bool check = report || runTime.writeTime() || steps % controls.checkInterval == 0;
        EnergyState now;
        if (check)
        {
            now = energies(cloud, gravity, floor);
            checkStability(cloud, controls.guards, maxOverlapSinceCheck, maxOverlapParticle, now, start, dt,
                           safeDt, runTime.value());
        }
        if (report)
        {
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            const double rate = wall > 0 ? steps * particles / wall : 0;
            const double left = rate > 0 ? (runTime.endTime() - runTime.value()) / dt * particles / rate : 0;
            const long total = stats.contacts + stats.wallContacts;
            std::printf("Time = %s\n    step %ld  deltaT %.4g s  contacts %ld (walls %ld, sliding %.1f%%)  "
                        "max overlap/R %.3g  K/Ug %.4g\n    %.3g particle-steps/s (%.3g us per particle-step)  "
                        "time left ~%s\n",
                        runTime.timeName().c_str(), long(runTime.timeIndex()), dt, stats.contacts, stats.wallContacts,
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
            });
            writeVtk();
        }
    }
    printEnd();
    return 0;
}

} // namespace packFoam
