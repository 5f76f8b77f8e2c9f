// Particle size distributions for initPack, selected at run time by `type` with a
// `<type>Coeffs` sub-dictionary (OpenFOAM's New()):
//
//   binary        radii a (large) and b (small) or lambda = b/a; p = fraction of the small
//                 species (the paper's population density p = f(b)/(f(a)+f(b)), Eq. 10);
//                 species `large` (typeId 0) and `small` (typeId 1)
//   monodisperse  one radius
//   discrete      any number of species { name { radius R; fraction f; } ... }
//   uniform, normal, logNormal
//                 continuous radii truncated to [min, max]; binned into nBins species
//                 (equal widths in r) only for output (typeId)
//
// `fractions number|volume` must be stated: whether the given fractions (or the continuous
// pdf) weight particle numbers or solid volume. Volume fractions phi_i become number
// fractions n_i = (phi_i / R_i^3) / sum_j (phi_j / R_j^3); a volume-weighted pdf f_V(r)
// is sampled as the number pdf f_N(r) ~ f_V(r) / r^3 by rejection (accept (min/r)^3).
//
// Discrete species are drawn with `sampling exact` (default: counts by largest remainder
// of N n_i, the paper's fixed p, in random order) or `sampling random` (each radius an
// independent draw; counts multinomial). All draws come from one Random stream in order,
// so the radii do not depend on the thread count.
//
// Errors (FatalIOError with file, line, keyword): radii <= 0, fractions outside [0, 1] or
// not summing to 1 (tolerance 1e-6), unknown type (lists the valid ones), missing keys.
// Units: radii in metres (the dictionary may say `2 [um]`).
#pragma once

#include "primitives.H"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace packFoam
{

class Dictionary;
class Random;

// One species: a name, its radius range ([radius, radius] when discrete) and its
// expected number fraction.
struct Species
{
    std::string name;
    scalar radius = 0;        // representative radius [m] (the radius when discrete)
    scalar rMin = 0, rMax = 0;
    scalar numberFraction = 0;
};

// A sample: radius [m] and species index per particle.
struct RadiusSample
{
    std::vector<scalar> radius;
    std::vector<std::int32_t> typeId;
};

class SizeDistribution
{
public:
    virtual ~SizeDistribution() = default;

    // Select from the `distribution` dictionary (reads `type`, then `<type>Coeffs`, or the
    // dictionary itself when there is no Coeffs sub-dictionary).
    static std::unique_ptr<SizeDistribution> New(const Dictionary& dict);
    static std::vector<std::string> typeNames();

    virtual std::string type() const = 0;
    // Draw n radii from rng (sequential draws only).
    virtual RadiusSample sample(label n, Random& rng) const = 0;

    const std::vector<Species>& species() const { return species_; }
    std::vector<std::string> speciesNames() const;
    scalar minRadius() const;
    scalar maxRadius() const;
    // Expected number-weighted mean of 4/3 pi r^3 [m^3] (for predicting the solid fraction).
    virtual scalar meanParticleVolume() const = 0;
    // One line for the log.
    virtual std::string describe() const = 0;

protected:
    std::vector<Species> species_;
};

// Species with fixed radii (monodisperse, binary, discrete).
class DiscreteSizeDistribution : public SizeDistribution
{
public:
    enum class Sampling { exact, random };

    // species_ with their number fractions; `type` for the log.
    DiscreteSizeDistribution(std::string type, std::vector<Species> species, Sampling sampling);

    std::string type() const override { return type_; }
    RadiusSample sample(label n, Random& rng) const override;
    scalar meanParticleVolume() const override;
    std::string describe() const override;
    Sampling sampling() const { return sampling_; }

    // Counts by largest remainder of n * fraction (ties to the lower index).
    static std::vector<label> exactCounts(label n, const std::vector<scalar>& fractions);

    // Dictionary constructors (the Coeffs dictionary).
    static std::unique_ptr<SizeDistribution> monodisperse(const Dictionary& coeffs);
    static std::unique_ptr<SizeDistribution> binary(const Dictionary& coeffs);
    static std::unique_ptr<SizeDistribution> discrete(const Dictionary& coeffs);

private:
    std::string type_;
    Sampling sampling_;
};

// Continuous radii on [rMin, rMax] from a base pdf (uniform, normal, logNormal).
class ContinuousSizeDistribution : public SizeDistribution
{
public:
    enum class Kind { uniform, normal, logNormal };

    // p1, p2: (min, max) for uniform, (mean, sigma) [m] for normal, (median [m], sigma of
    // ln r) for logNormal. volumeWeighted: the pdf describes solid volume, not numbers.
    ContinuousSizeDistribution(Kind kind, scalar p1, scalar p2, scalar rMin, scalar rMax,
                               bool volumeWeighted, int nBins);

    std::string type() const override;
    RadiusSample sample(label n, Random& rng) const override;
    scalar meanParticleVolume() const override;
    std::string describe() const override;

    // Number pdf (normalised on [rMin, rMax]) at r [1/m], for tests.
    scalar numberPdf(scalar r) const;
    scalar rMin() const { return rMin_; }
    scalar rMax() const { return rMax_; }

    static std::unique_ptr<SizeDistribution> uniform(const Dictionary& coeffs);
    static std::unique_ptr<SizeDistribution> normal(const Dictionary& coeffs);
    static std::unique_ptr<SizeDistribution> logNormal(const Dictionary& coeffs);

private:
    scalar basePdf(scalar r) const; // un-normalised pdf of the base family
    scalar drawBase(Random& rng) const;
    int binOf(scalar r) const;
    void normalise();

    Kind kind_;
    scalar p1_, p2_, rMin_, rMax_;
    bool volumeWeighted_;
    int nBins_;
    // Normalisation of the number pdf and its mean particle volume (Simpson, 4000 panels).
    scalar norm_ = 1, meanVolume_ = 0;
};

} // namespace packFoam
