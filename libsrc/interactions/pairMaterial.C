#include "pairMaterial.H"

namespace packFoam
{

scalar pairModulus(const Material& a, const Material& b)
{
    const scalar inverseEStar = (1 - a.xi * a.xi) / a.Y + (1 - b.xi * b.xi) / b.Y;
    return 2 / inverseEStar;
}

scalar pairPoisson(const Material& a, const Material& b) { return 0.5 * (a.xi + b.xi); }

scalar deltaMaxFactor(scalar mu, scalar xi) { return mu * (2 - xi) / (2 * (1 - xi)); }

} // namespace packFoam
