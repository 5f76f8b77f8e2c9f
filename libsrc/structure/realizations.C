#include "realizations.H"
#include "dictionary.H"
#include "error.H"
#include "bulkRegion.H"
#include "cloudCheck.H"
#include "lagrangianIO.H"
#include "postOptions.H"
#include "gravity.H"

#include <limits>
#include <sstream>

namespace packFoam
{

namespace fs = std::filesystem;

void addRealizationOptions(argList& args)
{
    args.addOption("cases", "'DIR ...'", "further cases (realizations) averaged with this one, time by time");
    args.addOption("wallOffset", "LENGTH", "bulk region inset from the walls [m] (overrides the dictionary)");
}

BulkRegionSettings readStructureRegion(const Dictionary& d, const argList& args, scalar defaultWallOffset)
{
    const bool given = d.found("wallOffset");
    const bool quantileGiven = d.found("surfaceQuantile");
    BulkRegionSettings s = readRegionSettings(d);
    if (!given) s.wallOffset = defaultWallOffset;
    // Stray bouncing spheres must not lift the top of the region into the void above the pile
    // (as in the tutorials' function objects).
    if (!quantileGiven) s.surfaceQuantile = 0.95;
    if (args.found("wallOffset"))
        s.wallOffset = scalarOption(args, "wallOffset", 0, false, std::numeric_limits<scalar>::infinity(),
                                    "bulk region inset from the walls [m]");
    return s;
}

Realizations::Realizations(const argList& args, const PostCase& post)
{
    cases_.push_back(post.caseDir());
    times_.push_back(post.times());
    if (!args.found("cases")) return;
    std::istringstream is(args.get("cases"));
    // -time given or not (an empty TimeRanges selects every time, as on the main case).
    const TimeRanges ranges = args.found("time") ? TimeRanges::parse(args.get("time")) : TimeRanges();
    for (std::string word; is >> word;)
    {
        const fs::path dir = fs::absolute(word).lexically_normal();
        std::error_code ec;
        if (!fs::exists(dir, ec))
            throw FatalError("-cases: the case directory " + word + " does not exist");
        if (!fs::is_directory(dir, ec)) throw FatalError("-cases: " + word + " is not a directory (expected a case)");
        if (!fs::is_regular_file(dir / "constant" / "geometry", ec))
            throw FatalError("-cases: " + word + " is not a case: it has no constant/geometry");
        std::vector<TimeDir> t = selectTimes(timeDirectories(dir), ranges, args.found("latestTime"), args.found("noZero"));
        if (t.empty())
            throw FatalError("-cases: " + dir.string() + " has no time directory with particles"
                             + (args.found("time") ? " selected by -time " + args.get("time") : std::string()));
        if (t.size() != times_.front().size())
        {
            throw FatalError("-cases: " + dir.string() + " has " + std::to_string(t.size()) + " selected times, "
                             + post.caseDir().string() + " has " + std::to_string(times_.front().size())
                             + " (realizations are averaged time by time: select the same number of times)");
        }
        cases_.push_back(dir);
        times_.push_back(std::move(t));
    }
    // Every cloud checked before anything is computed or written (the main case's clouds
    // were checked by PostCase).
    for (std::size_t c = 1; c < cases_.size(); ++c)
    {
        const Box box = Box::read(cases_[c]);
        for (const TimeDir& t : times_[c])
            checkCloud(readLagrangianCloud(cases_[c] / t.name), box, (cases_[c] / t.name).string());
    }
}

StructureSample Realizations::load(std::size_t c, std::size_t t, const BulkRegionSettings& settings) const
{
    const fs::path& dir = cases_[c];
    StructureSample s{dir, times_[c][t], readLagrangianCloud(dir / times_[c][t].name), Box::read(dir), {}, 0};
    if (s.cloud.empty()) throw FatalError("no particles in " + (dir / s.time.name).string());
    checkCloud(s.cloud, s.box, (dir / s.time.name).string());
    BulkRegion region(settings);
    region.compute(s.cloud, s.box, settings.fixed ? vector(0, 0, -1) : readGravity(dir));
    s.region = region.region();
    s.surface = region.surfaceHeight();
    if (s.region.empty())
        throw FatalError("the bulk region of " + (dir / s.time.name).string() + " is empty (" + s.region.str()
                         + "): the pile is thinner than twice the wall offset " + std::to_string(settings.wallOffset)
                         + " m; lower wallOffset");
    return s;
}

} // namespace packFoam
