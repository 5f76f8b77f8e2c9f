#include "hookeSpringDashpot.H"
#include "dictionary.H"

#include <cmath>
#include <limits>
#include <sstream>

namespace packFoam
{

namespace
{

const Dimensions& stiffnessDims()
{
    static const Dimensions d = dimForce / dimLength;
    return d;
}
const Dimensions& dampingDims()
{
    static const Dimensions d = dimMass / dimTime;
    return d;
}

// kn and gamman from `source` (the Coeffs or a pair's entry): given, or from e and
// contactTime on the reference pair; `deflt` fills what a pair's entry leaves out.
HookeSpringDashpot::Coeffs readCoeffs(const Dictionary& source, const ContactPairs& species,
                                      const HookeSpringDashpot::Coeffs* deflt, const std::string& who, Notes& notes)
{
    HookeSpringDashpot::Coeffs c;
    const bool direct = source.found("kn") || source.found("gamman");
    const bool calibrated = source.found("e") || source.found("contactTime");
    if (direct && calibrated)
        source.fail("e", "give the normal spring as kn [N/m] and gamman [kg/s], or as e and contactTime [s], not both");
    if (calibrated)
    {
        const scalar e = source.get<scalar>("e");
        const scalar tc = source.getDimensioned<scalar>("contactTime", dimTime);
        if (!(e > 0 && e <= 1)) source.fail("e", "restitution e must lie in (0, 1]");
        if (!(tc > 0 && std::isfinite(tc))) source.fail("contactTime", "the contact time must be positive and finite");
        const ContactPair ref = species.reference(source);
        c = HookeSpringDashpot::fromRestitution(e, tc, ref.m);
        std::ostringstream os;
        os.precision(5);
        os << "kn" << who << " = " << c.kn << " N/m, gamman" << who << " = " << c.gamman << " kg/s from e = " << e
           << ", contactTime = " << tc << " s on the " << ref.name << " pair (m* " << ref.m << " kg)";
        notes.push_back(os.str());
        return c;
    }
    if (!direct && !deflt)
        source.fail("kn", "give the normal spring as kn [N/m] and gamman [kg/s], or as e 0.9; contactTime 1e-7 [s]; "
                          "(on a reference pair, default the first species with itself)");
    c = deflt ? *deflt : HookeSpringDashpot::Coeffs();
    if (source.found("kn") || !deflt) c.kn = source.getDimensioned<scalar>("kn", stiffnessDims());
    if (source.found("gamman")) c.gamman = source.getDimensioned<scalar>("gamman", dampingDims());
    if (!(c.kn > 0 && std::isfinite(c.kn))) source.fail("kn", "the spring stiffness kn must be positive and finite");
    if (!(c.gamman >= 0 && std::isfinite(c.gamman))) source.fail("gamman", "the damping gamman must be >= 0 and finite");
    return c;
}

} // namespace

HookeSpringDashpot::Coeffs HookeSpringDashpot::fromRestitution(scalar e, scalar tc, scalar m)
{
    const scalar lnE = std::log(e);
    Coeffs c;
    c.kn = m * (pi * pi + lnE * lnE) / (tc * tc);
    c.gamman = -2 * m * lnE / tc;
    return c;
}

void HookeSpringDashpot::read(const Dictionary& coeffs, const ContactPairs& species, Notes& notes)
{
    noAttraction = coeffs.getOrDefault<bool>("noAttraction", true);
    given = readCoeffs(coeffs, species, nullptr, "", notes);
}

HookeSpringDashpot::Coeffs HookeSpringDashpot::coefficients(const ContactPair& p, const ContactPairs& species,
                                                            Notes& notes) const
{
    const Dictionary* over = p.override;
    if (over && (over->found("kn") || over->found("gamman") || over->found("e") || over->found("contactTime")))
        return readCoeffs(*over, species, &given, " of " + p.name, notes);
    return given;
}

std::string HookeSpringDashpot::describe(const Coeffs& c) const
{
    std::ostringstream os;
    os.precision(5);
    os << "kn " << c.kn << " N/m, gamman " << c.gamman << " kg/s";
    return os.str();
}

NormalLimits HookeSpringDashpot::limits(const Coeffs& c, scalar, scalar m, scalar v) const
{
    NormalLimits l;
    const scalar omega0 = std::sqrt(c.kn / m);
    const scalar beta = c.gamman / (2 * m);
    const scalar omegaD2 = omega0 * omega0 - beta * beta;
    l.contactTime = pi / (omegaD2 > 0 ? std::sqrt(omegaD2) : omega0);
    const scalar zeta = beta / omega0;
    l.damping = 2 / omega0 / (std::sqrt(1 + zeta * zeta) + zeta);
    l.peakForce = v * std::sqrt(m * c.kn);
    return l;
}

scalar HookeSpringDashpot::restitution(const Coeffs& c, scalar, scalar m, scalar) const
{
    const scalar omega0 = std::sqrt(c.kn / m);
    const scalar beta = c.gamman / (2 * m);
    const scalar omegaD2 = omega0 * omega0 - beta * beta;
    if (!(omegaD2 > 0)) return 0; // overdamped: the pair does not come apart
    const scalar omegaD = std::sqrt(omegaD2);
    if (!noAttraction) return std::exp(-beta * pi / omegaD);
    // The clamp: F = kn delta + gamman delta' = 0 at tan(omega_d t*) = -gamman omega_d / (kn - gamman beta),
    // omega_d t* in (pi/2, pi] (or (0, pi/2) when kn < gamman beta).
    const scalar theta = std::atan2(c.gamman * omegaD, -(c.kn - c.gamman * beta));
    const scalar t = theta / omegaD;
    return -std::exp(-beta * t) * (std::cos(theta) - beta / omegaD * std::sin(theta));
}

} // namespace packFoam
