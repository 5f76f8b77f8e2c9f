#include "material.H"
#include "dictionary.H"

namespace packFoam
{

Material Material::fromDict(const Dictionary& d)
{
    Material m;
    m.rho = d.getDimensioned<scalar>("rho", dimDensity);
    m.Y = d.getDimensioned<scalar>("Y", dimPressure);
    m.xi = d.found("xi") ? d.get<scalar>("xi") : d.get<scalar>("nu");
    if (!(m.rho > 0)) d.fail("rho", "density must be positive");
    if (!(m.Y > 0)) d.fail("Y", "Young's modulus must be positive");
    if (!(m.xi > -1 && m.xi < 0.5)) d.fail(d.found("xi") ? "xi" : "nu", "Poisson ratio must lie in (-1, 0.5)");
    return m;
}

} // namespace packFoam
