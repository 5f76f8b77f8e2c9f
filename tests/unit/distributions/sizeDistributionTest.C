// Size distributions: the sampled counts and radii follow the requested distribution
// (chi-square and Kolmogorov-Smirnov with fixed seeds; the critical values are the 0.1%
// points, so a correct sampler fails one check in a thousand seeds, never with these),
// seeds reproduce, and every bad input is a FatalIOError at its file and line.
#include "dictionary.H"
#include "error.H"
#include "random.H"
#include "sizeDistribution.H"

#include <gsl/gsl_cdf.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

using namespace packFoam;

namespace
{

const scalar um = 1e-6;

std::unique_ptr<SizeDistribution> make(const std::string& text)
{
    const Dictionary d = Dictionary::parse(text, "system/initPackDict");
    return SizeDistribution::New(d.subDict("distribution"));
}

// Kolmogorov-Smirnov statistic sqrt(n) D of a sample against a cdf.
double ksStatistic(std::vector<scalar> x, const std::function<double(double)>& cdf)
{
    std::sort(x.begin(), x.end());
    const double n = double(x.size());
    double D = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        const double F = cdf(x[i]);
        D = std::max({D, std::abs(F - i / n), std::abs((i + 1) / n - F)});
    }
    return std::sqrt(n) * D;
}
const double ks001 = 1.949; // P(sqrt(n) D > 1.949) = 0.001 (Kolmogorov distribution)

double chiSquare(const std::vector<std::int32_t>& typeId, const std::vector<double>& p)
{
    std::vector<double> count(p.size(), 0);
    for (auto t : typeId) count[std::size_t(t)] += 1;
    double chi2 = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const double e = p[i] * typeId.size();
        chi2 += (count[i] - e) * (count[i] - e) / e;
    }
    return chi2;
}

// Expect a FatalIOError at `line` naming `keyword` and the file.
void expectIOError(const std::string& text, int line, const std::string& keyword)
{
    try
    {
        make(text);
        ADD_FAILURE() << "no error for\n" << text;
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.line(), line) << e.what();
        EXPECT_NE(std::string(e.what()).find("system/initPackDict"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(keyword), std::string::npos) << e.what();
    }
}

} // namespace

// Fact: binary with exact sampling gives N(1-p) large and Np small, radii a and b
// (the paper's p = 0.7: 1500 of 4 um, 3500 of 2 um), species large (0) and small (1).
TEST(SizeDistribution, BinaryExactCounts)
{
    auto d = make("distribution { type binary; binaryCoeffs { a 4 [um]; b 2 [um]; p 0.7; fractions number; } }");
    Random rng(1, Random::radii);
    const RadiusSample s = d->sample(5000, rng);
    EXPECT_EQ(std::count(s.typeId.begin(), s.typeId.end(), 0), 1500);
    EXPECT_EQ(std::count(s.typeId.begin(), s.typeId.end(), 1), 3500);
    for (std::size_t i = 0; i < s.radius.size(); ++i)
        EXPECT_DOUBLE_EQ(s.radius[i], s.typeId[i] == 0 ? 4 * um : 2 * um);
    EXPECT_EQ(d->speciesNames(), (std::vector<std::string>{"large", "small"}));
    // Shuffled: the first 100 are not all of one species.
    EXPECT_GT(std::count(s.typeId.begin(), s.typeId.begin() + 100, 0), 5);
}

// Fact: lambda = b/a is the same distribution as b; volume fractions convert to number
// fractions n ~ phi / R^3 (a = 2b, equal volumes: 8/9 of the particles are small).
TEST(SizeDistribution, BinaryLambdaAndVolumeFractions)
{
    auto d = make("distribution { type binary; binaryCoeffs { a 6 [um]; lambda 0.3333333333333333; p 0.7; fractions number; } }");
    EXPECT_NEAR(d->species()[1].radius, 2 * um, 1e-18);
    auto v = make("distribution { type binary; binaryCoeffs { a 4 [um]; b 2 [um]; p 0.5; fractions volume; } }");
    EXPECT_NEAR(v->species()[1].numberFraction, 8.0 / 9.0, 1e-14);
}

// Fact: random sampling gives multinomial counts: chi-square (2 dof) below 13.82 (0.1%),
// N = 20000, three species.
TEST(SizeDistribution, DiscreteRandomChiSquare)
{
    auto d = make("distribution\n{\n type discrete;\n discreteCoeffs\n {\n  fractions number;\n"
                  "  sampling random;\n  species\n  {\n   big { radius 5 [um]; fraction 0.2; }\n"
                  "   mid { radius 3 [um]; fraction 0.3; }\n   tiny { radius 1 [um]; fraction 0.5; }\n  }\n }\n}\n");
    Random rng(77, Random::radii);
    const RadiusSample s = d->sample(20000, rng);
    EXPECT_LT(chiSquare(s.typeId, {0.2, 0.3, 0.5}), 13.82);
    EXPECT_EQ(d->speciesNames(), (std::vector<std::string>{"big", "mid", "tiny"}));
}

// Fact: binary random sampling, chi-square (1 dof) below 10.83 (0.1%).
TEST(SizeDistribution, BinaryRandomChiSquare)
{
    auto d = make("distribution { type binary; binaryCoeffs { a 4 [um]; b 2 [um]; p 0.2; fractions number; sampling random; } }");
    Random rng(5, Random::radii);
    EXPECT_LT(chiSquare(d->sample(20000, rng).typeId, {0.8, 0.2}), 10.83);
}

// Fact: continuous radii follow the truncated cdf (KS, N = 20000, 0.1% point), the cdf
// computed here from GSL's distribution functions, not from the sampler.
TEST(SizeDistribution, ContinuousKolmogorovSmirnov)
{
    {
        auto d = make("distribution { type uniform; uniformCoeffs { min 1 [um]; max 3 [um]; fractions number; nBins 4; } }");
        Random rng(1, Random::radii);
        const RadiusSample s = d->sample(20000, rng);
        EXPECT_LT(ksStatistic(s.radius, [](double r) { return (r - 1e-6) / 2e-6; }), ks001);
        EXPECT_LT(chiSquare(s.typeId, {0.25, 0.25, 0.25, 0.25}), 16.27);
    }
    {
        auto d = make("distribution { type normal; normalCoeffs { mean 3 [um]; sigma 0.5 [um]; min 2 [um]; max 3.5 [um]; fractions number; } }");
        Random rng(2, Random::radii);
        const double F0 = gsl_cdf_gaussian_P(-1.0e-6, 0.5e-6), F1 = gsl_cdf_gaussian_P(0.5e-6, 0.5e-6);
        auto cdf = [&](double r) { return (gsl_cdf_gaussian_P(r - 3e-6, 0.5e-6) - F0) / (F1 - F0); };
        EXPECT_LT(ksStatistic(d->sample(20000, rng).radius, cdf), ks001);
    }
    {
        auto d = make("distribution { type logNormal; logNormalCoeffs { median 2 [um]; sigma 0.3; fractions number; } }");
        Random rng(3, Random::radii);
        const double z = 3.0, F0 = gsl_cdf_ugaussian_P(-z), F1 = gsl_cdf_ugaussian_P(z);
        auto cdf = [&](double r) { return (gsl_cdf_ugaussian_P(std::log(r / 2e-6) / 0.3) - F0) / (F1 - F0); };
        EXPECT_LT(ksStatistic(d->sample(20000, rng).radius, cdf), ks001);
    }
    {
        // Volume-weighted uniform on [1, 2] um: number pdf ~ r^-3, cdf (1 - (a/r)^2) / (1 - (a/b)^2).
        auto d = make("distribution { type uniform; uniformCoeffs { min 1 [um]; max 2 [um]; fractions volume; } }");
        Random rng(4, Random::radii);
        auto cdf = [](double r) { return (1 - std::pow(1e-6 / r, 2)) / (1 - 0.25); };
        EXPECT_LT(ksStatistic(d->sample(20000, rng).radius, cdf), ks001);
    }
}

// Fact: one seed reproduces the radii exactly; another seed gives another sample.
TEST(SizeDistribution, SeedReproduces)
{
    auto d = make("distribution { type logNormal; logNormalCoeffs { median 2 [um]; sigma 0.3; fractions number; } }");
    Random a(10, Random::radii), b(10, Random::radii), c(11, Random::radii);
    const auto sa = d->sample(500, a), sb = d->sample(500, b), sc = d->sample(500, c);
    EXPECT_EQ(sa.radius, sb.radius);
    EXPECT_NE(sa.radius, sc.radius);
}

// Fact: each bad input is a FatalIOError at the line of the offending entry.
TEST(SizeDistribution, BadInputErrorsNameTheLine)
{
    const std::string head = "distribution\n{\n    type binary;\n    binaryCoeffs\n    {\n";
    // negative radius (line 6)
    expectIOError(head + "        a -4 [um];\n        b 2 [um];\n        p 0.5;\n        fractions number;\n    }\n}\n", 6, "a");
    // zero radius (line 7)
    expectIOError(head + "        a 4 [um];\n        b 0;\n        p 0.5;\n        fractions number;\n    }\n}\n", 7, "b");
    // p outside [0, 1] (line 8)
    expectIOError(head + "        a 4 [um];\n        b 2 [um];\n        p 1.5;\n        fractions number;\n    }\n}\n", 8, "p");
    // missing key p: reported at the Coeffs dictionary
    expectIOError(head + "        a 4 [um];\n        b 2 [um];\n        fractions number;\n    }\n}\n", 4, "p");
    // fractions not stated
    expectIOError(head + "        a 4 [um];\n        b 2 [um];\n        p 0.5;\n    }\n}\n", 4, "fractions");
    // unknown type (line 3) lists the valid ones
    expectIOError("distribution\n{\n    type bimodal;\n}\n", 3, "binary");
    // discrete fractions summing to 0.9 (the species entry, line 7)
    expectIOError("distribution\n{\n    type discrete;\n    discreteCoeffs\n    {\n        fractions number;\n"
                  "        species\n        {\n            s1 { radius 1 [um]; fraction 0.5; }\n"
                  "            s2 { radius 2 [um]; fraction 0.4; }\n        }\n    }\n}\n", 7, "species");
    // monodisperse zero radius (line 3)
    expectIOError("distribution\n{\n    type monodisperse; monodisperseCoeffs { radius 0 [um]; }\n}\n", 3, "radius");
}
