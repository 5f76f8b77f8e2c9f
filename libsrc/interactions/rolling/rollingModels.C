#include "constantTorqueRolling.H"
#include "dictionary.H"
#include "pairParameter.H"
#include "viscousRolling.H"

#include <sstream>

namespace packFoam
{

namespace
{
// Rolling resistance: refused where read, not later as an "instability".
void checkMuR(scalar muR, const Dictionary& where)
{
    if (!(muR >= 0 && muR <= 1))
        where.fail("muR", "the rolling friction coefficient muR must lie in [0, 1] (a rolling torque muR R F_n "
                          "above R F_n would exceed the sliding limit of any mu <= 1)");
}
void checkGammaR(scalar gammaR, const Dictionary& where)
{
    if (!(gammaR >= 0 && std::isfinite(gammaR)))
        where.fail("gammaR", "the viscous rolling coefficient gammaR must be >= 0 and finite");
}
std::string one(const char* name, scalar value, const char* unit)
{
    std::ostringstream os;
    os.precision(5);
    os << name << " " << value << unit;
    return os.str();
}
} // namespace

void ConstantTorqueRolling::read(const Dictionary& coeffs, const ContactPairs&, Notes&)
{
    muR = coeffs.get<scalar>("muR");
    checkMuR(muR, coeffs);
}

ConstantTorqueRolling::Coeffs ConstantTorqueRolling::coefficients(const ContactPair& p, const ContactPairs&, Notes&) const
{
    Coeffs c;
    c.muR = pairParameter(p, "muR", muR, checkMuR);
    return c;
}

std::string ConstantTorqueRolling::describe(const Coeffs& c) const { return one("muR", c.muR, ""); }

void ViscousRolling::read(const Dictionary& coeffs, const ContactPairs&, Notes&)
{
    gammaR = coeffs.getDimensioned<scalar>("gammaR", dimTime);
    checkGammaR(gammaR, coeffs);
}

ViscousRolling::Coeffs ViscousRolling::coefficients(const ContactPair& p, const ContactPairs&, Notes&) const
{
    Coeffs c;
    c.gammaR = pairParameter(p, "gammaR", gammaR, checkGammaR);
    return c;
}

std::string ViscousRolling::describe(const Coeffs& c) const { return one("gammaR", c.gammaR, " s"); }

} // namespace packFoam
