// Material of a species (or of the walls): density, Young's modulus, Poisson ratio
// (the paper's Table 1: rho = 2500/pi kg/m^3, Y = 1e8 Pa, xi = 0.3), read from a species
// entry of constant/particleProperties. A particle-level type: the observers read the
// densities from it; the contact models mix two materials in pairMaterial.H.
#pragma once

#include "primitives.H"

#include <string>

namespace packFoam
{

class Dictionary;

struct Material
{
    scalar rho = 0; // [kg/m^3]
    scalar Y = 0;   // [Pa]
    scalar xi = 0;  // Poisson ratio [-]

    // Reads rho [kg/m^3], Y [Pa], nu (Poisson ratio; `xi` accepted too) with units.
    static Material fromDict(const Dictionary& dict);
    scalar shearModulus() const { return Y / (2 * (1 + xi)); }
};

// A species as the time-step advisor sees it.
struct SpeciesProperties
{
    std::string name;
    scalar radius = 0; // smallest radius of the species [m]
    Material material;
};

} // namespace packFoam
