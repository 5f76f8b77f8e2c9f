#include "sizeDistribution.H"

#include "dictionary.H"
#include "random.H"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace packFoam
{

namespace
{

constexpr scalar fractionTolerance = 1e-6;

const SelectionTable<SizeDistribution>& selectionTable()
{
    static const SelectionTable<SizeDistribution> table = [] {
        SelectionTable<SizeDistribution> t("sizeDistribution");
        t.add("monodisperse", DiscreteSizeDistribution::monodisperse);
        t.add("binary", DiscreteSizeDistribution::binary);
        t.add("discrete", DiscreteSizeDistribution::discrete);
        t.add("uniform", ContinuousSizeDistribution::uniform);
        t.add("normal", ContinuousSizeDistribution::normal);
        t.add("logNormal", ContinuousSizeDistribution::logNormal);
        return t;
    }();
    return table;
}

scalar positiveRadius(const Dictionary& d, const std::string& key)
{
    const scalar r = d.getDimensioned<scalar>(key, dimLength);
    if (!(r > 0) || !std::isfinite(r))
    {
        d.fail(key, "a radius must be positive and finite (found " + std::to_string(r) + " m)");
    }
    return r;
}

bool volumeFractions(const Dictionary& d)
{
    if (!d.found("fractions"))
    {
        d.failDict("keyword fractions is undefined: state `fractions number;` or "
                   "`fractions volume;` (what the fractions weight)");
    }
    return d.getWord("fractions", {"number", "volume"}) == "volume";
}

DiscreteSizeDistribution::Sampling readSampling(const Dictionary& d)
{
    return d.getWordOrDefault("sampling", {"exact", "random"}, "exact") == "random"
               ? DiscreteSizeDistribution::Sampling::random
               : DiscreteSizeDistribution::Sampling::exact;
}

// Volume fractions -> number fractions: n_i ~ phi_i / R_i^3.
void toNumberFractions(std::vector<Species>& s)
{
    scalar sum = 0;
    for (auto& x : s) { x.numberFraction /= x.radius * x.radius * x.radius; sum += x.numberFraction; }
    for (auto& x : s) x.numberFraction /= sum;
}

std::string fmt(scalar v)
{
    std::ostringstream os;
    os.precision(6);
    os << v;
    return os.str();
}

} // namespace

// -- SizeDistribution ----------------------------------------------------------------------

std::unique_ptr<SizeDistribution> SizeDistribution::New(const Dictionary& dict)
{
    return selectionTable().select(dict);
}

std::vector<std::string> SizeDistribution::typeNames() { return selectionTable().names(); }

std::vector<std::string> SizeDistribution::speciesNames() const
{
    std::vector<std::string> n;
    for (const auto& s : species_) n.push_back(s.name);
    return n;
}

scalar SizeDistribution::minRadius() const
{
    scalar r = 1e300;
    for (const auto& s : species_) if (s.numberFraction > 0) r = std::min(r, s.rMin);
    return r;
}

scalar SizeDistribution::maxRadius() const
{
    scalar r = 0;
    for (const auto& s : species_) if (s.numberFraction > 0) r = std::max(r, s.rMax);
    return r;
}

// -- Discrete ------------------------------------------------------------------------------

DiscreteSizeDistribution::DiscreteSizeDistribution(std::string type, std::vector<Species> species,
                                                   Sampling sampling)
    : type_(std::move(type)), sampling_(sampling)
{
    species_ = std::move(species);
}

std::vector<label> DiscreteSizeDistribution::exactCounts(label n, const std::vector<scalar>& f)
{
    std::vector<label> count(f.size());
    std::vector<std::pair<scalar, std::size_t>> remainder;
    label total = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        const scalar x = scalar(n) * f[i];
        count[i] = label(std::floor(x));
        total += count[i];
        remainder.push_back({x - std::floor(x), i});
    }
    std::stable_sort(remainder.begin(), remainder.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    for (std::size_t k = 0; total < n && k < remainder.size(); ++k, ++total)
    {
        ++count[remainder[k].second];
    }
    return count;
}

RadiusSample DiscreteSizeDistribution::sample(label n, Random& rng) const
{
    RadiusSample s;
    s.radius.reserve(std::size_t(n));
    s.typeId.reserve(std::size_t(n));
    std::vector<scalar> f;
    for (const auto& sp : species_) f.push_back(sp.numberFraction);
    if (sampling_ == Sampling::exact)
    {
        const std::vector<label> count = exactCounts(n, f);
        for (std::size_t i = 0; i < count.size(); ++i)
            for (label k = 0; k < count[i]; ++k) s.typeId.push_back(std::int32_t(i));
        // Fisher-Yates: the species order is random, the counts are exact.
        for (std::size_t i = s.typeId.size(); i > 1; --i)
        {
            std::swap(s.typeId[i - 1], s.typeId[std::size_t(rng.integer(i))]);
        }
    }
    else
    {
        std::vector<scalar> cdf(f.size());
        std::partial_sum(f.begin(), f.end(), cdf.begin());
        for (label k = 0; k < n; ++k)
        {
            const scalar u = rng.uniform01() * cdf.back();
            std::size_t i = std::size_t(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin());
            i = std::min(i, f.size() - 1);
            while (f[i] <= 0 && i > 0) --i; // never a zero-fraction species
            s.typeId.push_back(std::int32_t(i));
        }
    }
    for (auto t : s.typeId) s.radius.push_back(species_[std::size_t(t)].radius);
    return s;
}

scalar DiscreteSizeDistribution::meanParticleVolume() const
{
    scalar v = 0;
    for (const auto& s : species_) v += s.numberFraction * 4.0 / 3.0 * pi * std::pow(s.radius, 3);
    return v;
}

std::string DiscreteSizeDistribution::describe() const
{
    std::ostringstream os;
    os << type_ << " (sampling " << (sampling_ == Sampling::exact ? "exact" : "random") << "):";
    for (const auto& s : species_)
    {
        os << " " << s.name << " R = " << fmt(s.radius * 1e6) << " um, number fraction "
           << fmt(s.numberFraction) << ";";
    }
    return os.str();
}

std::unique_ptr<SizeDistribution> DiscreteSizeDistribution::monodisperse(const Dictionary& d)
{
    Species s;
    s.name = d.getOrDefault<std::string>("name", "particles");
    s.radius = s.rMin = s.rMax = positiveRadius(d, "radius");
    s.numberFraction = 1;
    return std::make_unique<DiscreteSizeDistribution>("monodisperse", std::vector<Species>{s},
                                                      Sampling::exact);
}

std::unique_ptr<SizeDistribution> DiscreteSizeDistribution::binary(const Dictionary& d)
{
    const scalar a = positiveRadius(d, "a");
    scalar b = 0;
    if (d.found("b") && d.found("lambda"))
    {
        d.fail("lambda", "give either b or lambda = b/a, not both");
    }
    if (d.found("lambda"))
    {
        const scalar lambda = d.get<scalar>("lambda");
        if (!(lambda > 0 && lambda <= 1))
            d.fail("lambda", "lambda = b/a must lie in (0, 1] (found " + fmt(lambda) + ")");
        b = lambda * a;
    }
    else if (d.found("b"))
    {
        b = positiveRadius(d, "b");
        if (b > a)
            d.fail("b", "b is the small radius: b = " + fmt(b) + " m exceeds a = " + fmt(a)
                            + " m (swap them, or use p for the other species)");
    }
    else
    {
        d.failDict("keyword b is undefined: give the small radius b or lambda = b/a");
    }
    const bool volume = volumeFractions(d);
    const scalar p = d.get<scalar>("p");
    if (!(p >= 0 && p <= 1))
        d.fail("p", "p (fraction of the small species) must lie in [0, 1] (found " + fmt(p) + ")");
    std::vector<Species> s(2);
    s[0].name = "large";
    s[0].radius = s[0].rMin = s[0].rMax = a;
    s[0].numberFraction = 1 - p;
    s[1].name = "small";
    s[1].radius = s[1].rMin = s[1].rMax = b;
    s[1].numberFraction = p;
    if (volume) toNumberFractions(s);
    return std::make_unique<DiscreteSizeDistribution>("binary", s, readSampling(d));
}

std::unique_ptr<SizeDistribution> DiscreteSizeDistribution::discrete(const Dictionary& d)
{
    const bool volume = volumeFractions(d);
    const Dictionary& sd = d.subDict("species");
    std::vector<Species> s;
    scalar sum = 0;
    for (const std::string& key : sd.keys())
    {
        if (!sd.isDict(key)) sd.fail(key, "expected a species sub-dictionary { radius R; fraction f; }");
        const Dictionary& e = sd.subDict(key);
        Species x;
        x.name = key;
        x.radius = x.rMin = x.rMax = positiveRadius(e, "radius");
        x.numberFraction = e.get<scalar>("fraction");
        if (!(x.numberFraction >= 0 && x.numberFraction <= 1))
            e.fail("fraction", "a fraction must lie in [0, 1] (found " + fmt(x.numberFraction) + ")");
        sum += x.numberFraction;
        s.push_back(x);
    }
    if (s.empty()) d.fail("species", "no species given");
    if (std::abs(sum - 1) > fractionTolerance)
    {
        d.fail("species", "the species fractions sum to " + fmt(sum) + ", not 1 (tolerance "
                              + fmt(fractionTolerance) + ")");
    }
    if (volume) toNumberFractions(s);
    return std::make_unique<DiscreteSizeDistribution>("discrete", s, readSampling(d));
}

// -- Continuous ----------------------------------------------------------------------------

ContinuousSizeDistribution::ContinuousSizeDistribution(Kind kind, scalar p1, scalar p2, scalar rMin,
                                                       scalar rMax, bool volumeWeighted, int nBins)
    : kind_(kind), p1_(p1), p2_(p2), rMin_(rMin), rMax_(rMax), volumeWeighted_(volumeWeighted),
      nBins_(std::max(1, nBins))
{
    const scalar w = (rMax_ - rMin_) / nBins_;
    for (int i = 0; i < nBins_; ++i)
    {
        Species s;
        s.name = nBins_ == 1 ? std::string("particles") : "bin" + std::to_string(i);
        s.rMin = rMin_ + i * w;
        s.rMax = i == nBins_ - 1 ? rMax_ : rMin_ + (i + 1) * w;
        s.radius = 0.5 * (s.rMin + s.rMax);
        species_.push_back(s);
    }
    normalise();
}

std::string ContinuousSizeDistribution::type() const
{
    switch (kind_)
    {
        case Kind::uniform: return "uniform";
        case Kind::normal: return "normal";
        default: return "logNormal";
    }
}

scalar ContinuousSizeDistribution::basePdf(scalar r) const
{
    if (r < rMin_ || r > rMax_) return 0;
    switch (kind_)
    {
        case Kind::uniform: return 1.0;
        case Kind::normal: { const scalar z = (r - p1_) / p2_; return std::exp(-0.5 * z * z); }
        default: { const scalar z = std::log(r / p1_) / p2_; return std::exp(-0.5 * z * z) / r; }
    }
}

scalar ContinuousSizeDistribution::numberPdf(scalar r) const
{
    const scalar f = basePdf(r);
    return (volumeWeighted_ ? f / (r * r * r) : f) / norm_;
}

void ContinuousSizeDistribution::normalise()
{
    // Simpson on [rMin, rMax]: norm and the number bin fractions and mean volume.
    const int n = 4000;
    const scalar h = (rMax_ - rMin_) / n;
    auto g = [&](scalar r) { const scalar f = basePdf(r); return volumeWeighted_ ? f / (r * r * r) : f; };
    scalar z = 0, v = 0;
    std::vector<scalar> bin(species_.size(), 0.0);
    for (int i = 0; i <= n; ++i)
    {
        const scalar r = rMin_ + i * h;
        const scalar w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        const scalar gi = g(r) * w;
        z += gi;
        v += gi * 4.0 / 3.0 * pi * r * r * r;
        bin[std::size_t(binOf(r))] += gi;
    }
    norm_ = z * h / 3;
    meanVolume_ = v / z;
    for (std::size_t i = 0; i < species_.size(); ++i) species_[i].numberFraction = bin[i] / z;
}

int ContinuousSizeDistribution::binOf(scalar r) const
{
    const int i = int(std::floor((r - rMin_) / (rMax_ - rMin_) * nBins_));
    return std::clamp(i, 0, nBins_ - 1);
}

scalar ContinuousSizeDistribution::drawBase(Random& rng) const
{
    switch (kind_)
    {
        case Kind::uniform: return rng.uniform(rMin_, rMax_);
        case Kind::normal: return p1_ + p2_ * rng.gaussian();
        default: return p1_ * std::exp(p2_ * rng.gaussian());
    }
}

RadiusSample ContinuousSizeDistribution::sample(label n, Random& rng) const
{
    RadiusSample s;
    s.radius.reserve(std::size_t(n));
    s.typeId.reserve(std::size_t(n));
    const long maxRejections = 10000000;
    for (label k = 0; k < n; ++k)
    {
        long tries = 0;
        scalar r;
        while (true)
        {
            r = drawBase(rng);
            bool accept = r >= rMin_ && r <= rMax_;
            if (accept && volumeWeighted_)
            {
                const scalar q = rMin_ / r;
                accept = rng.uniform01() < q * q * q;
            }
            if (accept) break;
            if (++tries > maxRejections)
            {
                throw FatalError(type() + " size distribution: no radius in [" + fmt(rMin_) + ", "
                                 + fmt(rMax_) + "] m after " + std::to_string(maxRejections)
                                 + " draws; the truncation lies far in a tail: widen min/max");
            }
        }
        s.radius.push_back(r);
        s.typeId.push_back(std::int32_t(binOf(r)));
    }
    return s;
}

scalar ContinuousSizeDistribution::meanParticleVolume() const { return meanVolume_; }

std::string ContinuousSizeDistribution::describe() const
{
    std::ostringstream os;
    os << type() << " (" << (volumeWeighted_ ? "volume" : "number") << "-weighted) ";
    if (kind_ == Kind::normal) os << "mean " << fmt(p1_ * 1e6) << " um, sigma " << fmt(p2_ * 1e6) << " um, ";
    if (kind_ == Kind::logNormal) os << "median " << fmt(p1_ * 1e6) << " um, sigma(ln r) " << fmt(p2_) << ", ";
    os << "radii in [" << fmt(rMin_ * 1e6) << ", " << fmt(rMax_ * 1e6) << "] um, " << nBins_
       << " output bin(s)";
    return os.str();
}

namespace
{

void checkRange(const Dictionary& d, scalar rMin, scalar rMax)
{
    if (!(rMax > rMin)) d.fail("max", "max (" + fmt(rMax) + " m) must exceed min (" + fmt(rMin) + " m)");
}

int readBins(const Dictionary& d)
{
    const label n = d.getOrDefault<label>("nBins", 1);
    if (n < 1 || n > 1000) d.fail("nBins", "nBins must lie in [1, 1000]");
    return int(n);
}

} // namespace

std::unique_ptr<SizeDistribution> ContinuousSizeDistribution::uniform(const Dictionary& d)
{
    const bool volume = volumeFractions(d);
    const scalar lo = positiveRadius(d, "min");
    const scalar hi = positiveRadius(d, "max");
    checkRange(d, lo, hi);
    return std::make_unique<ContinuousSizeDistribution>(Kind::uniform, lo, hi, lo, hi, volume,
                                                        readBins(d));
}

std::unique_ptr<SizeDistribution> ContinuousSizeDistribution::normal(const Dictionary& d)
{
    const bool volume = volumeFractions(d);
    const scalar mean = positiveRadius(d, "mean");
    const scalar sigma = positiveRadius(d, "sigma");
    if (!d.found("min") && mean - 3 * sigma <= 0)
        d.fail("sigma", "mean - 3 sigma <= 0: give a positive truncation `min`");
    const scalar lo = d.found("min") ? positiveRadius(d, "min") : mean - 3 * sigma;
    const scalar hi = d.found("max") ? positiveRadius(d, "max") : mean + 3 * sigma;
    checkRange(d, lo, hi);
    return std::make_unique<ContinuousSizeDistribution>(Kind::normal, mean, sigma, lo, hi, volume,
                                                        readBins(d));
}

std::unique_ptr<SizeDistribution> ContinuousSizeDistribution::logNormal(const Dictionary& d)
{
    const bool volume = volumeFractions(d);
    const scalar median = positiveRadius(d, "median");
    const scalar sigma = d.get<scalar>("sigma");
    if (!(sigma > 0)) d.fail("sigma", "sigma (of ln r, dimensionless) must be positive");
    const scalar lo = d.found("min") ? positiveRadius(d, "min") : median * std::exp(-3 * sigma);
    const scalar hi = d.found("max") ? positiveRadius(d, "max") : median * std::exp(3 * sigma);
    checkRange(d, lo, hi);
    return std::make_unique<ContinuousSizeDistribution>(Kind::logNormal, median, sigma, lo, hi,
                                                        volume, readBins(d));
}

} // namespace packFoam
