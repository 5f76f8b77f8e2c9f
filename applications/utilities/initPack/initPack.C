// initPack: the initial packing of a case. Random sequential addition of polydisperse
// spheres into the box of constant/geometry, as system/initPackDict says; writes time 0
// (lagrangian fields, cloudProperties), the one-cell constant/polyMesh, case.foam and the
// VTK/particles_0.vtp snapshot so ParaView shows it; minimal system/fvSchemes, fvSolution
// and (if the case has none) controlDict where absent, so OpenFOAM's tools open the case.
// See doc/initPack.md.
#include "application.H"
#include "boxMesh.H"
#include "dictionary.H"
#include "fileOps.H"
#include "foamListIO.H"
#include "initPackCase.H"
#include "lagrangianIO.H"
#include "messageStream.H"
#include "TimeDirWriter.H"
#include "caseLock.H"

#include <optional>
#include "timeNames.H"
#include "vtkCloudWriter.H"

#include <filesystem>
#include <fstream>
#include <vector>

using namespace packFoam;
namespace fs = std::filesystem;

namespace
{

// A controlDict for a case that has none, so that OpenFOAM's tools (foamListTimes,
// foamToVTK, ParaView's reader) open it: plain SI numbers, nothing OpenFOAM cannot read.
// packFoam runs with it too; endTime 0 until the user sets one.
std::string minimalControlDict()
{
    std::string out = foamListHeader("dictionary", "system", "controlDict", WriteFormat::ascii);
    out += "\n"
           "// Written by initPack because the case had no controlDict (doc/initPack.md). Set endTime\n"
           "// (s) before running packFoam; doc/case.md lists the keys.\n\n"
           "application     packFoam;\n\n"
           "startFrom       latestTime;\n"
           "startTime       0;\n"
           "stopAt          endTime;\n"
           "endTime         0;\n\n"
           "adjustTimeStep  yes;            // packFoam takes its time-step advisor's step\n"
           "deltaT          1e-09;          // the initial step (what OpenFOAM's tools read)\n\n"
           "writeControl    adjustableRunTime;\n"
           "writeInterval   0.001;\n"
           "writeFormat     ascii;\n"
           "writePrecision  6;\n"
           "timePrecision   6;";
    return out + foamFileFooter();
}

} // namespace

int main(int argc, char* argv[])
{
    argList args("initPack", "Random non-overlapping insertion of spheres: writes time 0 of a case");
    args.noTimeOptions();
    args.removeOption("noFunctionObjects");
    args.addBoolOption("overwrite", "replace an existing time 0");
    args.addOption("seed", "N", "use seed N instead of system/initPackDict's seed");
    args.addNote("Reads system/initPackDict and constant/geometry; see doc/initPack.md.");

    return runApplication(args, argc, argv, [](const argList& args) {
        const fs::path caseDir = args.caseDir();
        const bool dryRun = args.dryRun();

        // One writing process per case (dry runs write nothing and take no lock); staging
        // folders of killed runs removed, as packFoam does.
        std::optional<CaseLock> lock;
        if (!dryRun) lock.emplace(caseDir, "initPack");
        TimeDirWriter::cleanStale(caseDir, dryRun);
        // Fail before any work if time 0 exists and -overwrite was not given.
        TimeDirWriter writer(caseDir, "0", args.found("overwrite"), dryRun);

        const Dictionary geometryDict = Dictionary::readFile(caseDir / "constant" / "geometry");
        const Box box = Box::fromDict(geometryDict);
        const Dictionary dict = Dictionary::readFile(caseDir / "system" / "initPackDict");
        InitPackSettings settings = readInitPackDict(dict, box);
        if (args.found("seed"))
        {
            const long seed = args.getLabel("seed");
            if (seed < 0) throw FatalError("-seed must be a non-negative integer");
            settings.seed = std::uint64_t(seed);
        }

        // Format of the written fields: controlDict's writeFormat / writePrecision if any.
        LagrangianWriteOptions options;
        options.timeName = "0";
        if (fs::exists(caseDir / "system" / "controlDict"))
        {
            const Dictionary control = Dictionary::readFile(caseDir / "system" / "controlDict");
            options.format = writeFormatFromWord(
                control.getWordOrDefault("writeFormat", {"ascii", "binary"}, "ascii"));
            options.precision = int(control.getOrDefault<label>("writePrecision", 6));
        }
        geometryDict.warnUnread();
        dict.warnUnread();

        InitPackReport report;
        const ParticleCloud cloud = makePacking(settings, box, report);
        printReport(Info(), settings, box, cloud, report);

        writeLagrangianCloud(writer.path(), cloud, options);
        writer.commit();
        if (dryRun)
        {
            Info() << "Dry run: nothing written\n";
            return 0;
        }
        Info() << "Wrote " << (caseDir / "0" / "lagrangian" / cloud.name()).string() << "\n";
        std::string later;
        for (const TimeDir& t : timeDirectories(caseDir))
            if (t.value > 0) later += " " + t.name;
        if (!later.empty())
        {
            warning("time directories after 0 remain from an earlier run:" + later
                    + "\nthey do not follow from the new time 0: remove them before running the solver");
        }
        if (settings.writeMesh)
        {
            writeBoxMesh(caseDir, box.min(), box.max());
            if (!fs::exists(caseDir / "case.foam")) std::ofstream(caseDir / "case.foam").flush();
            Info() << "Wrote constant/polyMesh (one cell) and case.foam\n";
            // What OpenFOAM's tools need besides the mesh, where the case has none of its own.
            std::vector<std::string> stubs = writeFvStubs(caseDir);
            if (!fs::exists(caseDir / "system" / "controlDict"))
            {
                writeFileAtomic(caseDir / "system" / "controlDict", minimalControlDict());
                stubs.push_back("system/controlDict");
            }
            for (const std::string& f : stubs)
                Info() << "Wrote " << f << " (minimal, for OpenFOAM's tools)\n";
        }
        if (settings.writeVTK)
        {
            VtkCloudSeries series(caseDir / "VTK", cloud.name());
            const fs::path vtp = series.write(0.0, cloud);
            Info() << "Wrote " << vtp.string() << " and " << series.pvdFile().string() << "\n";
        }
        Info() << "End\n";
        return 0;
    });
}
