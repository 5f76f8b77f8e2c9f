#include "mindlinDeresiewicz.H"
#include "dictionary.H"
#include "pairMaterial.H"
#include "pairParameter.H"

#include <sstream>

namespace packFoam
{

namespace
{
// Coulomb friction: refused where read, not later as an "instability" (a negative mu would
// silently turn friction off).
void checkMu(scalar mu, const Dictionary& where)
{
    if (!(mu >= 0 && std::isfinite(mu))) where.fail("mu", "the friction coefficient mu must be >= 0 and finite");
}
} // namespace

void MindlinDeresiewicz::read(const Dictionary& coeffs, const ContactPairs&, Notes&)
{
    mu = coeffs.get<scalar>("mu");
    checkMu(mu, coeffs);
}

MindlinDeresiewicz::Coeffs MindlinDeresiewicz::coefficients(const ContactPair& p, const ContactPairs&, Notes&) const
{
    Coeffs c;
    c.mu = pairParameter(p, "mu", mu, checkMu);
    c.deltaMaxFactor = deltaMaxFactor(c.mu, pairPoisson(*p.a, *p.b));
    return c;
}

std::string MindlinDeresiewicz::describe(const Coeffs& c) const
{
    std::ostringstream os;
    os.precision(5);
    os << "mu " << c.mu;
    return os.str();
}

} // namespace packFoam
