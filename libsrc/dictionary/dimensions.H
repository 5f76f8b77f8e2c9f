// Physical dimensions and unit words for dictionary entries.
// Dimensions are the seven SI exponents in OpenFOAM's order [kg m s K mol A cd].
// A dictionary value may carry either OpenFOAM's dimension set `[1 -1 -2 0 0 0 0]` (the
// number is then already SI) or unit words `[um]`, `[uJ]`, `[kg/m^3]`, `[m s^-2]`
// (the number is converted to SI). See doc/dictionary.md for the unit table.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace packFoam
{

struct Dimensions
{
    // kg, m, s, K, mol, A, cd
    std::array<double, 7> exponent{0, 0, 0, 0, 0, 0, 0};

    static Dimensions make(double kg, double m, double s, double K = 0, double mol = 0,
                           double A = 0, double cd = 0)
    {
        return Dimensions{{kg, m, s, K, mol, A, cd}};
    }

    bool operator==(const Dimensions& o) const;
    bool operator!=(const Dimensions& o) const { return !(*this == o); }
    Dimensions operator*(const Dimensions& o) const;
    Dimensions operator/(const Dimensions& o) const;
    Dimensions pow(double p) const;
    bool dimensionless() const;

    // "[1 -1 -2 0 0 0 0]"
    std::string str() const;
    // "pressure", "length", ... or the bracket form when it has no common name.
    std::string describe() const;
};

extern const Dimensions dimless;
extern const Dimensions dimMass;
extern const Dimensions dimLength;
extern const Dimensions dimTime;
extern const Dimensions dimTemperature;
extern const Dimensions dimVelocity;
extern const Dimensions dimAcceleration;
extern const Dimensions dimDensity;
extern const Dimensions dimForce;
extern const Dimensions dimEnergy;
extern const Dimensions dimPressure;
extern const Dimensions dimArea;
extern const Dimensions dimVolume;

// A unit annotation resolved: the dimensions and the factor to SI.
struct Unit
{
    Dimensions dimensions;
    double toSI = 1.0;
};

// Parse the inside of a bracket annotation: either 5 or 7 numbers (OpenFOAM dimension
// set, factor 1) or unit words. Throws std::invalid_argument with a readable reason
// (the caller adds file and line).
Unit parseUnit(const std::string& bracketContents);

// The unit words known, for error messages and doc/dictionary.md.
std::vector<std::string> unitWords();

} // namespace packFoam
