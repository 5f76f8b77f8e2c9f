// packFoam: settles polydisperse spheres under gravity with Hertz-Mindlin contacts and
// rolling friction (the model of Ferraz, Physica A; doc/physics.md). Reads the case made
// by initPack, runs velocity Verlet from the start time to endTime, writes restartable time
// directories (lagrangian fields, forces, contact history) and VTK snapshots.
#include "application.H"
#include "argList.H"
#include "box.H"
#include "caseLock.H"
#include "cohesionForces.H"
#include "cloudCheck.H"
#include "initialState.H"
#include "stopSignals.H"
#include "boxMesh.H"
#include "interactionProperties.H"
#include "messageStream.H"
#include "postProcessTimes.H"
#include "solverControls.H"
#include "stateIO.H"
#include "Time.H"
#include "timeStepAdvisor.H"
#include "withContactModel.H"

#include "runDem.H"

#include <cmath>
#include <string>
#include <vector>
#include <fstream>

using namespace packFoam;

int main(int argc, char* argv[])
{
    argList args("packFoam", "DEM settling of polydisperse spheres: Hertz-Mindlin contacts, rolling friction, walls");
    args.addNote("Reads constant/{geometry,g,particleProperties,interactionProperties} and the start time's "
                 "lagrangian/particles; writes time directories and VTK/particles.pvd. With -postProcess, runs the "
                 "function objects (controlDict functions, or the one -func names) over the selected time "
                 "directories instead (postProcessing/<name>/<firstTime>/<name>_postProcess.dat).");
    args.addBoolOption("postProcess", "run the function objects over saved time directories, do not solve");
    args.addOption("func", "NAME", "with -postProcess: only this controlDict functions entry (or function type)");
    return runApplication(args, argc, argv, [](const argList& args) {
        // -time, -latestTime, -noZero and -func select what -postProcess processes; a run
        // starts where controlDict says. Given without -postProcess they were ignored.
        if (!args.found("postProcess"))
        {
            std::string given;
            for (const char* o : {"time", "latestTime", "noZero", "func"})
                if (args.found(o)) given += std::string(given.empty() ? "" : ", ") + "-" + o;
            if (!given.empty())
                throw FatalError(given + " without -postProcess: these select the saved times (and function "
                                 "object) that 'packFoam -postProcess' processes, and do nothing for a run.\n"
                                 "A run starts from system/controlDict's startFrom (latestTime, firstTime or "
                                 "startTime with startTime) and goes to endTime: set those, or add -postProcess "
                                 "to process saved times.");
        }
        // -postProcess processes the selected saved times, not controlDict's start time: Time's
        // "Starting time loop at t = <startFrom's time>" line would name the wrong time, so it is
        // left out there and the times processed are named instead.
        const bool postProcess = args.found("postProcess");
        Time runTime = [&] {
            struct Quiet
            {
                bool on;
                ~Quiet() { if (on) setInfoQuiet(false); }
            } quiet{postProcess};
            if (postProcess) setInfoQuiet(true);
            return Time(args, {"solver", "timeStepCheck"});
        }();
        std::vector<TimeDir> processed;
        if (postProcess)
        {
            processed = selectTimes(args);
            std::string names;
            for (std::size_t i = 0; i < processed.size(); ++i)
                if (processed.size() <= 8 || i < 3 || i + 1 == processed.size())
                    names += (processed.size() > 8 && i + 1 == processed.size() ? " ... " : " ") + processed[i].name;
            Info() << "Create time\n\n"
                   << "-postProcess: processing " << processed.size() << " time(s):"
                   << (names.empty() ? std::string(" none") : names) << " s (selected by "
                   << (args.found("latestTime") ? "-latestTime"
                       : args.found("time")     ? "-time " + args.get("time")
                                                : std::string("default: all times"))
                   << (args.found("noZero") ? ", -noZero" : "") << ")\n" << std::endl;
        }
        const auto& caseDir = args.caseDir();

        // -- The case ------------------------------------------------------------------
        const Box box = Box::read(caseDir);
        const vector gravity = readGravity(caseDir);
        SolverState state = readSolverState(runTime.startTimePath());
        ParticleCloud& cloud = state.cloud;
        if (cloud.empty()) throw FatalError("no particles in " + runTime.startTimePath().string() + "/lagrangian/particles");
        checkCloud(cloud, box, runTime.startTimePath().string());
        const SpeciesRadii radii = speciesRadii(cloud);
        const InteractionProperties interactions =
            InteractionProperties::read(caseDir, cloud.speciesNames(), radii.mean, radii.min);
        std::vector<scalar> rho;
        for (const auto& m : interactions.materials()) rho.push_back(m.rho);
        cloud.setMassFromDensity(rho);
        cloud.check();
        const SolverControls controls = SolverControls::read(runTime.controlDict());
        Info() << "Case: " << cloud.size() << " particles, " << cloud.nSpecies() << " species; " << box.describe()
               << "\n" << interactions.describe();

        // -- After the fact: function objects over saved times ------------------------------
        if (postProcess)
        {
            FunctionObjectList list =
                selectFunctionObjects(runTime.controlDict().findDict("functions"), args.getOrDefault("func", ""));
            const std::vector<TimeDir>& times = processed;
            // Cohesion after the fact: the solver's pass, handed to the function objects (they
            // hold no kernel).
            const CohesionEvaluator cohesion = [&](const ParticleCloud& c, const Box& b, const vector& g, CohesionField& f) {
                evaluateCohesionField(interactions.cohesionModel(), interactions.cohesionTable(), c, b, g, f);
            };
            const int n = postProcessTimes(caseDir, times, list, box, gravity, rho,
                                           interactions.hasCohesion() ? &cohesion : nullptr);
            Info() << "-postProcess: " << list.size() << " function object(s) over " << n << " time(s)\n";
            printEnd();
            return 0;
        }

        // -- The run's span -------------------------------------------------------------
        const std::string controlDictFile = (caseDir / "system" / "controlDict").string();
        if (!std::isfinite(runTime.endTime()))
            runTime.controlDict().fail("endTime", "endTime must be a finite time in s");
        // -- Time step -----------------------------------------------------------------
        const scalar impactSpeed = expectedImpactSpeed(controls, cloud, box, gravity);
        const TimeStepAdvisorSettings advisorSettings = advisorSettingsFor(controls, interactions, gravity);
        const TimeStepAdvice advice =
            adviseTimeStep(interactions, true, impactSpeed, advisorSettings);
        Info() << advice.report() << " (impact speed " << impactSpeed << " m/s)\n";
        chooseDeltaT(runTime, advice, controls);

        if (runTime.endTime() < runTime.startTime() - 0.5 * runTime.deltaT())
            runTime.controlDict().fail("endTime", "endTime " + runTime.timeName(runTime.endTime())
                                                      + " s is before the start time " + runTime.startTimeName()
                                                      + " s: nothing to run. Raise endTime to continue the run.");

        if (!runTime.run())
        {
            warning("the case is at endTime already (start time " + runTime.startTimeName() + " s, endTime "
                    + runTime.timeName(runTime.endTime()) + " s in " + controlDictFile
                    + "): nothing to do, nothing written. Raise endTime to continue the run.");
            printEnd();
            return 0;
        }
        checkInitialOverlaps(cloud, box, controls.guards.maxOverlapRatio, runTime.startTimePath());
        // Function objects (controlDict `functions`; off with -noFunctionObjects), read before
        // anything is written: a bad entry is refused with the case untouched, and -dry-run
        // checks them too.
        FunctionObjectList functions(runTime.functionObjectsEnabled() ? runTime.controlDict().findDict("functions")
                                                                      : nullptr);
        if (runTime.dryRun())
        {
            Info() << "\n-dry-run: case read and checked; nothing written.\nEnd\n";
            return 0;
        }
        // One writing process per case; a stop signal finishes the step and writes it.
        const CaseLock lock(caseDir, "packFoam");
        installStopSignals();
        if (!std::filesystem::exists(caseDir / "constant" / "polyMesh")) writeBoxMesh(caseDir, box.min(), box.max());
        if (!std::filesystem::exists(caseDir / "case.foam")) std::ofstream(caseDir / "case.foam");

        // -- Run with the selected contact models ----------------------------------------
        return withContactModel(interactions, [&](const auto& model, const auto& table) {
            return runDem(model, table, runTime, box, gravity, interactions, controls, advice, state, functions);
        });
    });
}
