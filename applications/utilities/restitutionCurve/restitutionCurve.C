// restitutionCurve: e(v) of head-on collisions with the case's own contact models (the
// paper's Fig 13 and Eq 8a-8c).
//
// For each species pair (and each species with the wall) and each impact speed, log spaced
// from -vMin to -vMax, it runs one collision through the solver's Stepper (velocity Verlet,
// the models and coefficients of constant/interactionProperties; the library's rig,
// headOnCollision.H) with the time step the solver's advisor gives at that impact speed
// (timeStepAdvisor.H with the controlDict's cRayleigh and stepsPerContact, i.e. `deltaT
// auto`), and writes beside it
//   e_ODE     the GSL integration of the collision ODE (restitution.H), the accurate value
//   e_series  1 + sum_k h_k b^(k/2), b = beta v^(1/5), with the h_k known here (h1..h8:
//             exact C1, C2 and the paper's Eq 8c; restitutionSeries.H)
//   e_C1C2    1 - C1 b + C2 b^2, the two exact terms
// for Hertz; for another normal model (hooke) beside its own e(v) (e_model: the normal
// model's restitution(), analytic for a linear spring-dashpot),
// to postProcessing/restitutionCurve/e_<A>-<B>.dat (e_<A>-wall.dat). Cohesion is not part of
// a head-on contact collision here (the ODE and series have none). doc/restitutionCurve.md.
#include "application.H"
#include "dimensions.H"
#include "error.H"
#include "headOnCollision.H"
#include "interactionProperties.H"
#include "messageStream.H"
#include "postCase.H"
#include "postTable.H"
#include "restitution.H"
#include "restitutionSeries.H"
#include "solverControls.H"
#include "solverSetup.H"
#include "timeStepAdvisor.H"
#include "withContactModel.H"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

using namespace packFoam;

namespace
{

struct Pair
{
    int i = 0, j = 0; // j < 0: the wall
    std::string name;
};

int speciesByName(const std::string& word, const std::vector<std::string>& names, const std::string& option)
{
    for (std::size_t k = 0; k < names.size(); ++k)
        if (names[k] == word) return int(k);
    std::string list;
    for (const auto& n : names) list += " " + n;
    const std::string near = nearestWord(word, names);
    throw FatalError(option + ": no species '" + word + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)")
                     + "; the species are:" + list + " (and wall)");
}

std::vector<Pair> selectPairs(const argList& args, const Dictionary& settings, const std::vector<std::string>& names)
{
    std::vector<Pair> pairs;
    std::vector<std::string> words;
    if (args.found("pairs"))
    {
        std::istringstream is(args.get("pairs"));
        for (std::string w; is >> w;) words.push_back(w);
    }
    else if (settings.found("pairs"))
    {
        words = settings.get<std::vector<std::string>>("pairs");
    }
    if (words.empty())
    {
        for (int i = 0; i < int(names.size()); ++i)
            for (int j = i; j < int(names.size()); ++j) pairs.push_back({i, j, names[i] + "-" + names[j]});
        for (int i = 0; i < int(names.size()); ++i) pairs.push_back({i, -1, names[i] + "-wall"});
        return pairs;
    }
    for (const std::string& w : words)
    {
        const auto dash = w.find('-');
        if (dash == std::string::npos || dash == 0 || dash + 1 == w.size())
            throw FatalError("-pairs '" + w + "': expected A-B or A-wall with species names A, B");
        const std::string a = w.substr(0, dash), b = w.substr(dash + 1);
        const int i = speciesByName(a, names, "-pairs");
        const int j = b == "wall" ? -1 : speciesByName(b, names, "-pairs");
        pairs.push_back({i, j, w});
    }
    return pairs;
}

} // namespace

int main(int argc, char* argv[])
{
    argList args("restitutionCurve", "Restitution e(v) of head-on collisions with the case's contact models, "
                                     "beside the collision ODE and the Schwager-Poeschel series");
    args.removeOption("noFunctionObjects");
    args.addOption("pairs", "'A-B A-wall ...'", "species pairs to collide (default: every pair and every species-wall)");
    args.addOption("vMin", "SPEED", "smallest impact speed [m/s] (default 1e-3)");
    args.addOption("vMax", "SPEED", "largest impact speed [m/s] (default 1)");
    args.addOption("n", "N", "number of speeds, log spaced (default 31)");
    args.addNote("Species radii are the mean radius of each species in the first selected time directory "
                 "(-time, -latestTime); masses from constant/particleProperties. Output: "
                 "postProcessing/restitutionCurve/e_<A>-<B>.dat with v, b = beta v^(1/5), e_DEM, e_ODE, e_series, "
                 "e_C1C2, e_DEM/e_ODE - 1, the time step and the steps in contact. See doc/restitutionCurve.md.");
    return runApplication(args, argc, argv, [](const argList& args) {
        const PostCase post(args, "restitutionCurve");
        const TimeDir& t = post.times().front();
        const ParticleCloud cloud = post.readCloud(t);
        if (cloud.empty()) throw FatalError("no particles in time " + t.name + ": the species radii come from them");
        const SpeciesRadii radii = speciesRadii(cloud);
        const InteractionProperties interactions =
            InteractionProperties::read(post.caseDir(), cloud.speciesNames(), radii.mean, radii.min);
        const SolverControls controls =
            SolverControls::read(Dictionary::readFile(post.caseDir() / "system" / "controlDict"));
        TimeStepAdvisorSettings advisor = controls.advisor;

        // system/restitutionCurveDict (optional): pairs (A-B A-wall); vMin 1e-3 [m/s]; vMax 1 [m/s]; n 31;
        // the command line overrides it.
        const Dictionary& settings = post.settings();
        const scalar vMin = args.found("vMin") ? args.getScalar("vMin")
                                               : settings.getDimensionedOrDefault<scalar>("vMin", dimVelocity, 1e-3);
        const scalar vMax = args.found("vMax") ? args.getScalar("vMax")
                                               : settings.getDimensionedOrDefault<scalar>("vMax", dimVelocity, 1.0);
        const long n = args.found("n") ? args.getLabel("n") : settings.getOrDefault<label>("n", 31);
        if (!(vMin > 0) || !(vMax >= vMin)) throw FatalError("-vMin and -vMax must satisfy 0 < vMin <= vMax");
        if (n < 1 || (n == 1 && vMax != vMin)) throw FatalError("-n must be >= 2 (or 1 with vMin = vMax)");

        HeadOnSpecies species;
        species.names = cloud.speciesNames();
        for (const auto& m : interactions.materials()) species.rho.push_back(m.rho);
        const std::vector<Pair> pairs = selectPairs(args, settings, species.names);
        settings.warnUnread();
        Info() << "Time " << t.name << ": " << species.names.size() << " species; " << pairs.size()
               << " pair(s), " << n << " speeds from " << vMin << " to " << vMax << " m/s\n";

        withContactModel(interactions, [&](const auto& model, const auto& table) {
            using Model = std::decay_t<decltype(model)>;
            // Hertz: beside the collision ODE and the series in b = beta v^(1/5); any other
            // normal model: beside its own e(v) (NormalModel::restitution, subModel.H).
            constexpr bool hertz = std::is_same<typename Model::NormalModel, HertzViscoelastic>::value;
            for (const Pair& p : pairs)
            {
                const bool wall = p.j < 0;
                const scalar Ri = radii.mean[std::size_t(p.i)], Rj = wall ? 0 : radii.mean[std::size_t(p.j)];
                const scalar mi = species.rho[std::size_t(p.i)] * 4.0 / 3.0 * pi * Ri * Ri * Ri;
                const scalar mj = wall ? 0 : species.rho[std::size_t(p.j)] * 4.0 / 3.0 * pi * Rj * Rj * Rj;
                const scalar Reff = wall ? Ri : Ri * Rj / (Ri + Rj), meff = wall ? mi : mi * mj / (mi + mj);
                const auto& c = wall ? table.withWall(p.i) : table.between(p.i, p.j);
                scalar beta = 0;
                if constexpr (hertz) beta = restitutionBeta(c.normal.gammaN, c.normal.E, Reff, meff);
                const bool noAttraction = model.normal.noAttraction;
                std::vector<std::vector<double>> rows;
                scalar worst = 0;
                for (long k = 0; k < n; ++k)
                {
                    const scalar v = n == 1 ? vMin : vMin * std::pow(vMax / vMin, scalar(k) / scalar(n - 1));
                    const scalar dt = adviseTimeStep(interactions.species(), model, table, true, v, advisor).dtMax;
                    const HeadOnResult r = headOnCollision(model, table, species, p.i, Ri, p.j, Rj, v, dt);
                    if constexpr (hertz)
                    {
                        const scalar b = beta * std::pow(v, 0.2);
                        const scalar eOde = restitution(b, noAttraction);
                        const scalar eSeries = restitutionSeries(b);
                        const scalar eTwo = 1 - restitutionC1() * b + restitutionC2() * b * b;
                        const scalar rel = r.e / eOde - 1;
                        worst = std::max(worst, std::abs(rel));
                        rows.push_back({v, b, r.e, eOde, eSeries, eTwo, rel, dt, double(r.contactSteps)});
                    }
                    else
                    {
                        const scalar eModel = model.normal.restitution(c.normal, Reff, meff, v);
                        const scalar rel = r.e / eModel - 1;
                        worst = std::max(worst, std::abs(rel));
                        rows.push_back({v, r.e, eModel, rel, dt, double(r.contactSteps)});
                    }
                }
                char head[640];
                if constexpr (hertz)
                    std::snprintf(head, sizeof head,
                                  "restitutionCurve %s: head-on collisions (Eq 8a) with the case's contact models, velocity "
                                  "Verlet, dt = the advisor's at each impact speed (cRayleigh %g, stepsPerContact %g)\n"
                                  "R_eff %.6g m, m_eff %.6g kg, E %.6g Pa, gammaN %.6g s, noAttraction %s, "
                                  "beta = 3/2 gammaN k^(2/5) = %.6g s^(1/5) m^(-1/5)\n"
                                  "e_ODE: GSL rk8pd collision ODE (restitution.H); e_series: 1 + sum h_k b^(k/2), k <= %d "
                                  "(h2 = -C1, h4 = C2 exact, h5..h8 the paper's Eq 8c; h9..h20 not available); "
                                  "e_C1C2 = 1 - C1 b + C2 b^2, C1 = %.8f, C2 = %.8f",
                                  p.name.c_str(), advisor.cRayleigh, advisor.stepsPerContact, Reff, meff, c.normal.E,
                                  c.normal.gammaN, noAttraction ? "yes" : "no", beta, restitutionSeriesKnownOrder(),
                                  restitutionC1(), restitutionC2());
                else
                    std::snprintf(head, sizeof head,
                                  "restitutionCurve %s: head-on collisions (Eq 8a) with the case's contact models, velocity "
                                  "Verlet, dt = the advisor's at each impact speed (cRayleigh %g, stepsPerContact %g)\n"
                                  "R_eff %.6g m, m_eff %.6g kg, normal %s: %s, noAttraction %s\n"
                                  "e_model: the normal model's own e(v) of an isolated head-on impact",
                                  p.name.c_str(), advisor.cRayleigh, advisor.stepsPerContact, Reff, meff,
                                  Model::NormalModel::typeName, model.normal.describe(c.normal).c_str(),
                                  noAttraction ? "yes" : "no");
                const auto file = post.caseDir() / "postProcessing" / "restitutionCurve" / ("e_" + p.name + ".dat");
                if (!post.dryRun())
                {
                    if constexpr (hertz)
                        writeTable(file, {"v [m/s]", "b [-]", "e_DEM [-]", "e_ODE [-]", "e_series [-]", "e_C1C2 [-]",
                                          "e_DEM/e_ODE-1 [-]", "deltaT [s]", "contactSteps [-]"},
                                   rows, head);
                    else
                        writeTable(file, {"v [m/s]", "e_DEM [-]", "e_model [-]", "e_DEM/e_model-1 [-]", "deltaT [s]",
                                          "contactSteps [-]"},
                                   rows, head);
                }
                Info() << "  " << p.name << ": ";
                if constexpr (hertz) Info() << "beta " << beta << " s^(1/5) m^(-1/5), ";
                Info() << "e from " << rows.front()[hertz ? 2 : 1] << " to " << rows.back()[hertz ? 2 : 1] << "; max |e_DEM/"
                       << (hertz ? "e_ODE" : "e_model") << " - 1| " << worst
                       << (post.dryRun() ? " (-dry-run: not written)" : "; " + file.string()) << "\n";
            }
            return 0;
        });
        Info() << "End\n";
        return 0;
    });
}
