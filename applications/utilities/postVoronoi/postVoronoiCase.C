#include "postVoronoiCase.H"

#include "dictionary.H"
#include "error.H"
#include "bulkRegion.H"
#include "messageStream.H"
#include "postOptions.H"
#include "postTable.H"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace packFoam
{

namespace
{
const std::vector<std::string> regionKeys = {"wallOffset", "topOffset", "surfaceQuantile", "region"};
}

const Dictionary* packingDensityEntry(const Dictionary& controlDict)
{
    const Dictionary* functions = controlDict.findDict("functions");
    if (!functions) return nullptr;
    for (const std::string& key : functions->keys())
    {
        const Dictionary* f = functions->findDict(key);
        if (f && f->found("type") && f->get<std::string>("type") == "packingDensity") return f;
    }
    return nullptr;
}

PostVoronoiSettings readPostVoronoiDict(const Dictionary& d, const Dictionary* regionDefaults)
{
    PostVoronoiSettings s;
    bool given = false;
    for (const std::string& k : regionKeys) given = given || d.found(k);
    const bool own = given || !regionDefaults;
    s.bulk = readRegionSettings(own ? d : *regionDefaults);
    s.regionFrom = given ? d.name() : (own ? std::string("the defaults (wallOffset 5 um, surfaceQuantile 1)")
                                           : regionDefaults->name());
    s.histogram.nBins = int(integerEntry(d, "nBins", 50, 1, 1000000, "number of histogram bins"));
    if (d.found("phiRange"))
    {
        const auto range = d.get<std::vector<scalar>>("phiRange");
        if (range.size() != 2 || !(range[1] > range[0]))
            d.fail("phiRange", "phiRange must be two numbers (phiMin phiMax) with phiMax > phiMin, e.g. (0 1)");
        s.histogram.phiMin = range[0];
        s.histogram.phiMax = range[1];
    }
    if (d.found("imageDistance"))
    {
        s.laguerre.imageDistance = d.getDimensioned<scalar>("imageDistance", dimLength);
        if (!(s.laguerre.imageDistance > 0) || !std::isfinite(s.laguerre.imageDistance))
            d.fail("imageDistance", "imageDistance must be a finite length > 0 (leave it out for the automatic choice)");
    }
    s.laguerre.maxIterations = int(integerEntry(d, "maxIterations", 30, 1, 1000, "rounds of certification"));
    s.writeFields = d.getOrDefault<bool>("writeFields", true);
    s.overlapThreshold = d.getOrDefault<scalar>("overlapThreshold", s.overlapThreshold);
    if (!(s.overlapThreshold >= 0 && s.overlapThreshold <= 1))
        d.fail("overlapThreshold", "overlapThreshold (overlap / smaller diameter above which a pair is reported) must "
                                   "lie in [0, 1], e.g. 0.05");
    return s;
}

namespace
{

std::string speciesName(const ParticleCloud& c, std::size_t t)
{
    return t < c.speciesNames().size() ? c.speciesNames()[t] : "type" + std::to_string(t);
}

std::string fmt(const char* f, double v)
{
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

} // namespace

PostVoronoiResult postVoronoiTime(const PostCase& post, const TimeDir& t, const PostVoronoiSettings& s,
                                  const vector& gravity, std::ostream& log)
{
    const Box& box = post.box();
    const ParticleCloud cloud = post.readCloud(t);
    PostVoronoiResult r;
    r.nParticles = cloud.size();

    const auto start = std::chrono::steady_clock::now();
    LaguerreTessellation tess(s.laguerre);
    tess.compute(cloud, box);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.volume = tess.cellVolume();
    r.localPhi = localSolidFraction(cloud.radius(), r.volume);
    r.totalVolume = tess.totalVolume();
    r.iterations = tess.nIterations();
    r.images = tess.nImages();
    for (std::size_t k = 0; k < tess.hidden().size(); ++k)
    {
        r.hiddenIds.push_back(cloud.origId()[tess.hidden()[k]]);
        const std::int64_t by = tess.hiddenBy()[k];
        r.hiddenByIds.push_back(by >= 0 ? cloud.origId()[std::size_t(by)] : -1);
    }

    r.overlaps = findOverlaps(cloud.position(), cloud.radius(), box, s.overlapThreshold);

    BulkRegion bulk(s.bulk);
    bulk.compute(cloud, box, gravity);
    r.region = bulk.region();
    std::vector<bool> hidden(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) hidden[i] = tess.isHidden(i);
    r.stats = LocalPhiStatistics(s.histogram);
    r.stats.compute(cloud, r.volume, hidden, r.region);

    // -- Report ---------------------------------------------------------------------------
    log << "Time = " << t.name << ": " << cloud.size() << " spheres, Laguerre cells in "
        << fmt("%.3g", r.seconds) << " s (" << r.images << " images, " << r.iterations << " round"
        << (r.iterations > 1 ? "s" : "") << "), sum of cells / box volume = "
        << fmt("%.12g", r.totalVolume / box.volume()) << "\n";
    log << "    " << r.overlaps.size() << (r.overlaps.size() == 1 ? " pair" : " pairs") << " overlapping by more than " << fmt("%g", 100 * s.overlapThreshold)
        << " % of the smaller diameter, " << r.hiddenIds.size() << " hidden spheres\n";
    log << "    bulk region " << r.region.str() << ": " << r.stats.all().n << " spheres, global phi "
        << fmt("%.5g", r.stats.all().globalPhi) << ", local phi " << fmt("%.5g", r.stats.all().mean) << " +- "
        << fmt("%.3g", r.stats.all().std) << "\n";
    for (std::size_t k = 0; k < r.stats.nSpecies(); ++k)
    {
        const LocalPhiGroup& g = r.stats.species(k);
        log << "    " << speciesName(cloud, k) << ": " << g.n << " spheres, global phi " << fmt("%.5g", g.globalPhi)
            << ", local phi " << fmt("%.5g", g.mean) << " +- " << fmt("%.3g", g.std) << "\n";
    }
    if (!r.hiddenIds.empty())
    {
        std::ostringstream ids;
        for (std::size_t k = 0; k < r.hiddenIds.size() && k < 20; ++k)
            ids << " " << r.hiddenIds[k] << " (in " << r.hiddenByIds[k] << ")";
        if (r.hiddenIds.size() > 20) ids << " ...";
        warning("time " + t.name + ": " + std::to_string(r.hiddenIds.size())
                + " hidden spheres (empty Laguerre cells: a sphere overlapping another deeply, which a valid packing"
                  " does not have); origId (in the origId covering its centre):" + ids.str());
    }
    if (!r.overlaps.empty())
    {
        std::ostringstream ids;
        for (std::size_t k = 0; k < r.overlaps.size() && k < 20; ++k)
            ids << " " << cloud.origId()[r.overlaps[k].i] << "-" << cloud.origId()[r.overlaps[k].j] << " ("
                << fmt("%.3g", 100 * r.overlaps[k].ratio) << " %)";
        if (r.overlaps.size() > 20) ids << " ...";
        warning("time " + t.name + ": " + std::to_string(r.overlaps.size()) + " pair"
                + (r.overlaps.size() > 1 ? "s" : "") + " of spheres overlapping by more than "
                + fmt("%g", 100 * s.overlapThreshold)
                + " % of the smaller diameter (overlapThreshold; a valid packing overlaps by well under 1 %); origId-origId "
                  "(overlap / smaller diameter):" + ids.str() + " (overlaps.dat)");
    }
    if (post.dryRun()) return r;

    // -- Files ----------------------------------------------------------------------------
    if (s.writeFields)
    {
        post.writeParticleScalar(t, "voronoiVolume", r.volume, cloud.origId());
        post.writeParticleScalar(t, "localPhi", r.localPhi, cloud.origId());
    }
    const std::filesystem::path dir = post.outputDir(t);
    std::ostringstream head;
    head << "postVoronoi: Laguerre (radical) cells, weights R^2, clipped by the walls; time " << t.name << "\n"
         << "local phi = V_sphere / V_cell; globalPhi = sum V_sphere / sum V_cell over the spheres with the centre in "
            "the bulk region\n"
         << "bulk region " << r.region.str() << "\n"
         << "sum of all cells " << fmt("%.12g", r.totalVolume) << " m^3, box " << fmt("%.12g", box.volume())
         << " m^3; hidden spheres " << r.hiddenIds.size() << " (hidden.dat)\n"
         << "typeId -1: all species;";
    for (std::size_t k = 0; k < r.stats.nSpecies(); ++k) head << " " << k << ": " << speciesName(cloud, k);
    std::vector<std::vector<double>> rows;
    const auto row = [&](double type, const LocalPhiGroup& g) {
        rows.push_back({type, double(g.n), double(g.hidden), g.mean, g.std, g.min, g.max, g.globalPhi, g.sphereVolume,
                        g.cellVolume});
    };
    for (std::size_t k = 0; k < r.stats.nSpecies(); ++k) row(double(k), r.stats.species(k));
    row(-1, r.stats.all());
    writeTable(dir / "summary.dat",
               {"typeId [-]", "n [-]", "hidden [-]", "meanLocalPhi [-]", "stdLocalPhi [-]", "minLocalPhi [-]",
                "maxLocalPhi [-]", "globalPhi [-]", "sphereVolume [m^3]", "cellVolume [m^3]"},
               rows, head.str());

    std::vector<std::string> columns = {"phiLow [-]", "phiHigh [-]", "phiMid [-]"};
    for (std::size_t k = 0; k <= r.stats.nSpecies(); ++k)
    {
        const std::string name = k < r.stats.nSpecies() ? speciesName(cloud, k) : "all";
        columns.push_back("count_" + name + " [-]");
        columns.push_back("pdf_" + name + " [-]");
    }
    const std::vector<scalar> edges = r.stats.binEdges();
    rows.clear();
    for (std::size_t b = 0; b + 1 < edges.size(); ++b)
    {
        std::vector<double> v = {edges[b], edges[b + 1], 0.5 * (edges[b] + edges[b + 1])};
        for (std::size_t k = 0; k <= r.stats.nSpecies(); ++k)
        {
            const LocalPhiGroup& g = k < r.stats.nSpecies() ? r.stats.species(k) : r.stats.all();
            v.push_back(double(g.counts[b]));
            v.push_back(g.pdf[b]);
        }
        rows.push_back(v);
    }
    std::ostringstream hh;
    hh << "postVoronoi: histogram of local phi = V_sphere / V_cell over the bulk region " << r.region.str()
       << ", time " << t.name << "\n"
       << "pdf = count / (n bin width), n including the " << r.stats.all().below << " below and "
       << r.stats.all().above << " above the range (all species)";
    writeTable(dir / "histogram.dat", columns, rows, hh.str());

    rows.clear();
    for (std::size_t k = 0; k < r.hiddenIds.size(); ++k) rows.push_back({double(r.hiddenIds[k]), double(r.hiddenByIds[k])});
    writeTable(dir / "hidden.dat", {"origId [-]", "coveredByOrigId [-]"}, rows,
               "postVoronoi: hidden spheres (empty Laguerre cell: deep overlap), time " + t.name
                   + "\ncoveredByOrigId: the sphere of least power distance at the hidden centre (-1: none found)");

    rows.clear();
    for (const SphereOverlap& o : r.overlaps)
        rows.push_back({double(cloud.origId()[o.i]), double(cloud.origId()[o.j]), o.delta, o.ratio,
                        2 * cloud.radius()[o.i], 2 * cloud.radius()[o.j]});
    writeTable(dir / "overlaps.dat", {"origId_i [-]", "origId_j [-]", "delta [m]", "ratio [-]", "d_i [m]", "d_j [m]"},
               rows,
               "postVoronoi: pairs of spheres overlapping by more than overlapThreshold = " + fmt("%g", s.overlapThreshold)
                   + " of the smaller diameter, time " + t.name
                   + "\ndelta = R_i + R_j - |x_j - x_i| (minimum image), ratio = delta / min(d_i, d_j), deepest first");
    return r;
}

} // namespace packFoam
