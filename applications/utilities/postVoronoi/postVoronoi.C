// postVoronoi: the Laguerre (radical, power) cells of the spheres of each selected time, with
// CGAL's regular triangulation (weights R^2), clipped by the walls (mirror images) and closed
// across periodic sides (periodic images). Writes per sphere the cell volume and the local solid
// fraction V_sphere / V_cell (lagrangian fields voronoiVolume, localPhi, also into the VTK
// snapshot), and per time the local-phi summary and histograms per species in the bulk region
// and the hidden spheres (a packing check). Settings: system/postVoronoiDict. See doc/postVoronoi.md.
#include "application.H"
#include "dictionary.H"
#include "messageStream.H"
#include "postCase.H"
#include "postOptions.H"
#include "postVoronoiCase.H"
#include "gravity.H"

#include <filesystem>
#include <optional>

using namespace packFoam;
namespace fs = std::filesystem;

int main(int argc, char* argv[])
{
    argList args("postVoronoi", "Laguerre (radical) cells: per-sphere cell volume and local phi, their statistics");
    args.removeOption("noFunctionObjects");
    args.addOption("overlapThreshold", "RATIO",
                   "report pairs overlapping by more than RATIO of the smaller diameter (default 0.05, or "
                   "overlapThreshold in system/postVoronoiDict)");
    args.addNote("Reads system/postVoronoiDict (optional: wallOffset, topOffset, surfaceQuantile, region, nBins,\n"
                 "phiRange, imageDistance, maxIterations, writeFields, overlapThreshold), constant/geometry and constant/g.\n"
                 "Writes <time>/lagrangian/particles/{voronoiVolume,localPhi} (and into VTK/particles_<n>.vtp) and\n"
                 "postProcessing/postVoronoi/<time>/{summary.dat,histogram.dat,hidden.dat,overlaps.dat}. See doc/postVoronoi.md.");

    return runApplication(args, argc, argv, [](const argList& args) {
        PostCase post(args, "postVoronoi");
        // The bulk region defaults to that of the phi series (controlDict's packingDensity).
        std::optional<Dictionary> controlDict;
        const fs::path controlFile = post.caseDir() / "system" / "controlDict";
        if (fs::exists(controlFile)) controlDict = Dictionary::readFile(controlFile);
        const Dictionary* phiEntry = controlDict ? packingDensityEntry(*controlDict) : nullptr;
        PostVoronoiSettings settings = readPostVoronoiDict(post.settings(), phiEntry);
        if (args.found("overlapThreshold"))
            settings.overlapThreshold = scalarOption(args, "overlapThreshold", 0, false, 1,
                                                     "overlap / smaller diameter above which a pair is reported");
        post.settings().warnUnread();
        Info() << "Bulk region settings from " << settings.regionFrom << "\n";

        vector gravity(0, 0, -9.81);
        if (fs::exists(post.caseDir() / "constant" / "g")) gravity = readGravity(post.caseDir());
        else warning("no constant/g: the bulk region takes gravity along -z to find the pile surface");

        for (const TimeDir& t : post.times())
        {
            postVoronoiTime(post, t, settings, gravity, Info());
        }
        if (post.dryRun()) Info() << "Dry run: nothing written\n";
        Info() << "End\n";
        return 0;
    });
}
