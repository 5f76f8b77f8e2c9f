// postFit: statistics and fits of plain tables, the paper's Figs 4-7 analysis.
//
//   postFit average   -files 'seed1/final.dat seed2/final.dat' -x p -y phi      mean, sd, se, n per x
//   postFit linear    -files phiMean.dat -x eps -y phi_mean -sigma phi_se       y = a + b x   (gsl_fit_wlinear)
//   postFit stretched -files phiMean.dat -x eps -y phi_mean -sigma phi_se       y = y0 exp(-B eps^alpha) (Eq 16)
//   postFit amplitude -files phiMean.dat -x eps -y phi_mean [-sigma phi_se]     delta-y hat (Eq 15)
//
// Tables in and out are plain text (postTable.H): `#` comments, a `# col [unit] ...` header.
// Columns are chosen by name; rows of several files are concatenated; -where p=0.7 keeps the
// rows of one value of another column. The result goes to -output FILE (atomically) or to
// stdout. The statistics are packFoamStatistics' (libsrc/statistics); doc/postFit.md.
#include "application.H"
#include "error.H"
#include "postFitData.H"
#include "postOptions.H"
#include "postTable.H"
#include "realizationAverage.H"
#include "relativeAmplitude.H"
#include "stretchedExponentialFit.H"
#include "weightedLinearFit.H"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <set>

using namespace packFoam;

namespace
{

const std::vector<std::string> actions{"average", "linear", "stretched", "amplitude"};

std::string withUnit(const std::string& name, const std::string& unit) { return unit.empty() ? name : name + " " + unit; }

std::string bare(const std::string& unit) { return unit.size() > 2 ? unit.substr(1, unit.size() - 2) : "-"; }

std::string sourceLine(const FitData& d)
{
    std::string s = "x = " + d.xName + ", y = " + d.yName;
    if (!d.sigmaName.empty()) s += ", sigma = " + d.sigmaName;
    s += "; from";
    for (const auto& f : d.files) s += " " + f;
    return s;
}

struct Result
{
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
    std::string comment;
    std::string summary; // one line for the terminal
};

Result average(const FitData& d)
{
    if (!d.group.empty())
    {
        // A realization must not give two values for one x.
        std::set<std::pair<double, double>> seen;
        for (std::size_t i = 0; i < d.x.size(); ++i)
            if (!seen.insert({d.group[i], d.x[i]}).second)
                throw FatalError("average: realization " + d.groupName + " = " + std::to_string(d.group[i])
                                 + " has two rows at " + d.xName + " = " + std::to_string(d.x[i])
                                 + " (each realization gives one value per x)");
    }
    Result r;
    r.columns = {withUnit(d.xName, d.xUnit), withUnit(d.yName + "_mean", d.yUnit), withUnit(d.yName + "_sd", d.yUnit),
                 withUnit(d.yName + "_se", d.yUnit), "n [-]"};
    for (const auto& s : averageOverRealizations(d.x, d.y))
        r.rows.push_back({s.x, s.mean, s.standardDeviation, s.standardError, double(s.n)});
    r.comment = "postFit average: mean, sample standard deviation (n - 1) and standard error sd/sqrt(n) of "
                + d.yName + " over the realizations at each " + d.xName + " (nan for n = 1)\n" + sourceLine(d);
    r.summary = std::to_string(r.rows.size()) + " x values from " + std::to_string(d.x.size()) + " rows";
    return r;
}

Result linear(const FitData& d)
{
    const LinearFit f = weightedLinearFit(d.x, d.y, d.sigma);
    Result r;
    const std::string bUnit = "[" + bare(d.yUnit) + "/" + bare(d.xUnit) + "]";
    r.columns = {withUnit("a", d.yUnit), withUnit("a_err", d.yUnit), "b " + bUnit, "b_err " + bUnit,
                 "cov_ab", withUnit("a_errScaled", d.yUnit), "b_errScaled " + bUnit, "chi2 [-]", "nu [-]",
                 "chi2_nu [-]", "Q [-]", "n [-]"};
    r.rows = {{f.a, f.sigmaA, f.b, f.sigmaB, f.covAB, f.sigmaAScaled, f.sigmaBScaled, f.fit.chi2, double(f.fit.nu),
               f.fit.chi2PerDof, f.fit.Q, double(f.n)}};
    r.comment = "postFit linear: y = a + b x, gsl_fit_wlinear with weights 1/sigma^2"
                + std::string(d.sigma.empty() ? " (no -sigma: sigma = 1, use the *Scaled errors)" : "")
                + "\nerrors *_err from the sigmas (covariance not scaled); *_errScaled = *_err sqrt(chi2_nu); "
                  "Q = gsl_cdf_chisq_Q(chi2, nu)\n"
                + sourceLine(d);
    char b[256];
    std::snprintf(b, sizeof b, "a = %.6g +- %.2g, b = %.6g +- %.2g, chi2_nu = %.3g, Q = %.3g", f.a, f.sigmaA, f.b,
                  f.sigmaB, f.fit.chi2PerDof, f.fit.Q);
    r.summary = b;
    return r;
}

Result stretched(const FitData& d, const argList& args)
{
    if (d.sigma.empty()) throw FatalError("stretched: the Eq 16 fit needs -sigma COLUMN (weights 1/sigma^2)");
    StretchedExponentialStart start;
    const scalar inf = std::numeric_limits<scalar>::infinity();
    if (args.found("y0")) start.y0 = scalarOption(args, "y0", -inf, true, inf, "start value of y0");
    if (args.found("B")) start.B = scalarOption(args, "B", -inf, true, inf, "start value of B");
    if (args.found("alpha")) start.alpha = scalarOption(args, "alpha", -inf, true, inf, "start value of alpha");
    const StretchedExponentialFit f = fitStretchedExponential(d.x, d.y, d.sigma, start);
    Result r;
    r.columns = {withUnit("y0", d.yUnit), withUnit("y0_err", d.yUnit), "B", "B_err", "alpha [-]", "alpha_err [-]",
                 withUnit("y0_errScaled", d.yUnit), "B_errScaled", "alpha_errScaled [-]", "chi2 [-]", "nu [-]",
                 "chi2_nu [-]", "Q [-]", "n [-]"};
    r.rows = {{f.y0, f.sigmaY0, f.B, f.sigmaB, f.alpha, f.sigmaAlpha, f.sigmaY0Scaled, f.sigmaBScaled,
               f.sigmaAlphaScaled, f.fit.chi2, double(f.fit.nu), f.fit.chi2PerDof, f.fit.Q, double(f.n)}};
    r.comment = "postFit stretched: y = y0 exp(-B x^alpha) (the paper's Eq 16), gsl_multifit_nlinear trust region "
                "(Levenberg-Marquardt, More scaling), weights 1/sigma^2; "
                + f.convergence + " after " + std::to_string(f.iterations) + " iterations"
                + "\nB in [" + bare(d.xUnit) + "^-alpha]; errors *_err from the covariance (J^T W J)^-1, not scaled "
                  "(Numerical Recipes' convention with known sigmas); *_errScaled = *_err sqrt(chi2_nu); "
                  "Q = gsl_cdf_chisq_Q(chi2, nu)\n"
                + sourceLine(d);
    char b[320];
    std::snprintf(b, sizeof b, "y0 = %.6g +- %.2g, B = %.4g +- %.2g, alpha = %.4g +- %.2g, chi2_nu = %.3g, Q = %.3g",
                  f.y0, f.sigmaY0, f.B, f.sigmaB, f.alpha, f.sigmaAlpha, f.fit.chi2PerDof, f.fit.Q);
    r.summary = b;
    return r;
}

Result amplitude(const FitData& d)
{
    const RelativeAmplitude a = relativeAmplitude(d.x, d.y, d.sigma);
    Result r;
    r.columns = {withUnit("yMax", d.yUnit), withUnit(d.xName + "AtMax", d.xUnit), withUnit("yMin", d.yUnit),
                 withUnit(d.xName + "AtMin", d.xUnit), "deltaYHat [%]", "deltaYHat_err [%]", "n [-]"};
    r.rows = {{a.yMax, a.xAtMax, a.yMin, a.xAtMin, a.deltaYHat, a.sigmaDeltaYHat, double(d.y.size())}};
    r.comment = "postFit amplitude: delta-y hat = (y_max - y_min) / y_max x 100% (the paper's Eq 15) over the "
                "selected rows; its error from the sigmas of the two extremes (nan without -sigma)\n"
                + sourceLine(d);
    char b[160];
    std::snprintf(b, sizeof b, "delta-y hat = %.4g %% (y_max %.6g at %s = %g, y_min %.6g at %g)", a.deltaYHat, a.yMax,
                  d.xName.c_str(), a.xAtMax, a.yMin, a.xAtMin);
    r.summary = b;
    return r;
}

} // namespace

int main(int argc, char* argv[])
{
    argList args("postFit", "Averages over realizations, weighted linear and Eq 16 fits, and Eq 15's delta-y hat "
                            "of plain tables");
    args.noTimeOptions();
    args.removeOption("noFunctionObjects");
    args.noBanner();
    args.addArgument("ACTION", "average | linear | stretched | amplitude");
    args.addOption("files", "'F1 F2 ...'", "input tables (rows concatenated in this order)");
    args.addOption("x", "COLUMN", "the x column (e.g. eps, p, Time)");
    args.addOption("y", "COLUMN", "the y column (e.g. phi, z, phi_mean)");
    args.addOption("sigma", "COLUMN", "the standard errors of y (weights 1/sigma^2; needed by stretched)");
    args.addOption("group", "COLUMN", "average: the realization column (e.g. seed); checks one row per realization and x");
    args.addOption("where", "COLUMN=VALUE", "use only the rows where COLUMN equals VALUE (e.g. p=0.7)");
    args.addOption("y0", "VALUE", "stretched: start value of y0 (default: y at the smallest x)");
    args.addOption("B", "VALUE", "stretched: start value of B (default: from a line through ln(-ln(y/y0)))");
    args.addOption("alpha", "VALUE", "stretched: start value of alpha (default: as B)");
    args.addOption("output", "FILE", "write the result table to FILE (atomically) instead of stdout");
    args.addNote("average: per x value, mean, sample standard deviation, standard error, n (columns <y>_mean, "
                 "<y>_sd, <y>_se, n).\n"
                 "linear: a, b, their errors (from sigma, unscaled, and scaled by sqrt(chi2_nu)), chi2, nu, chi2_nu, Q.\n"
                 "stretched: y0, B, alpha, their errors (same two conventions), chi2, nu, chi2_nu, Q = "
                 "gsl_cdf_chisq_Q(chi2, nu).\n"
                 "amplitude: delta-y hat = (y_max - y_min)/y_max x 100% over the selected rows.\n"
                 "-dry-run reads and fits but writes no file.\n"
                 "-case DIR: relative -files and -output are in DIR (as every utility reads and writes "
                 "the case's files); absolute ones are used as they are. Without -case they are relative "
                 "to the current directory. See doc/postFit.md.");
    return runApplication(args, argc, argv, [](const argList& args) {
        const std::string action = args.argument(0);
        bool known = false;
        for (const auto& a : actions) known = known || a == action;
        if (!known)
        {
            const std::string near = nearestWord(action, actions);
            throw FatalError("unknown ACTION '" + action + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)")
                             + "; valid: average linear stretched amplitude");
        }
        if (!args.found("x") || !args.found("y")) throw FatalError(action + " needs -x COLUMN and -y COLUMN");
        // -case DIR: relative paths are the case's (DIR as spelled, so the output's comment
        // and messages name the path the user would write).
        auto inCase = [&args](const std::string& f) {
            const std::filesystem::path p(f);
            return args.found("case") && p.is_relative() ? (std::filesystem::path(args.get("case")) / p).string() : f;
        };
        FitDataRequest req;
        req.files = splitWords(args.getOrDefault("files", ""));
        for (std::string& f : req.files) f = inCase(f);
        const std::string output = args.found("output") ? inCase(args.get("output")) : std::string();
        req.x = args.get("x");
        req.y = args.get("y");
        req.sigma = args.getOrDefault("sigma", "");
        req.group = args.getOrDefault("group", "");
        if (args.found("where")) parseWhere(args.get("where"), req.whereColumn, req.whereValue);
        if (args.found("output")) checkOutputIsNotAnInput(output, req.files);
        const FitData data = loadFitData(req);

        const Result r = action == "average"  ? average(data)
                         : action == "linear" ? linear(data)
                         : action == "stretched" ? stretched(data, args)
                                                 : amplitude(data);
        if (args.found("output"))
        {
            if (!args.dryRun()) writeTable(output, r.columns, r.rows, r.comment);
            std::cout << "postFit " << action << ": " << r.summary
                      << (args.dryRun() ? " (-dry-run: nothing written)" : "; written to " + output) << "\n";
        }
        else
        {
            std::cout << formatTable(r.columns, r.rows, r.comment);
        }
        return 0;
    });
}
