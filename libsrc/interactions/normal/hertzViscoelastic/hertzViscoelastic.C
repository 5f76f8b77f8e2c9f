#include "hertzViscoelastic.H"
#include "dictionary.H"
#include "pairMaterial.H"
#include "restitution.H"

#include <sstream>

namespace packFoam
{

namespace
{

// gammaN given, or derived on the reference pair of a restitution target (e at a speed, or
// the Schwager-Poeschel beta); `who` names the pair an override belongs to.
scalar gammaNFrom(const Dictionary& source, const ContactPairs& species, bool noAttraction, const std::string& who,
                  Notes& notes)
{
    if (source.found("gammaN")) return source.getDimensioned<scalar>("gammaN", dimTime);
    const Dictionary* r = source.findDict("restitution");
    if (!r) source.fail("gammaN", "give the normal damping as gammaN [s] or as restitution { e 0.9; speed 0.06 [m/s]; } "
                                  "or restitution { beta 0.12; } (on a reference pair, default the first species with itself)");
    const ContactPair ref = species.reference(*r);
    const scalar E = pairModulus(*ref.a, *ref.b);
    scalar g = 0;
    std::ostringstream os;
    os.precision(5);
    if (r->found("beta"))
    {
        const scalar beta = r->get<scalar>("beta");
        if (!(beta >= 0)) r->fail("beta", "beta must be >= 0");
        g = gammaNFromBeta(beta, E, ref.R, ref.m);
        os << "gammaN" << who << " = " << g << " s from beta = " << beta << " s^(1/5) m^(-1/5) on the " << ref.name << " pair";
    }
    else
    {
        const scalar e = r->get<scalar>("e");
        const scalar v = r->getDimensioned<scalar>("speed", dimVelocity);
        if (!(e > 0 && e <= 1)) r->fail("e", "restitution e must lie in (0, 1]");
        if (!(v > 0)) r->fail("speed", "the reference speed must be positive");
        g = e >= 1 ? 0 : gammaNForRestitution(e, v, E, ref.R, ref.m, noAttraction);
        os << "gammaN" << who << " = " << g << " s from e = " << e << " at " << v << " m/s on the " << ref.name << " pair";
    }
    notes.push_back(os.str());
    return g;
}

} // namespace

void HertzViscoelastic::read(const Dictionary& coeffs, const ContactPairs& species, Notes& notes)
{
    noAttraction = coeffs.getOrDefault<bool>("noAttraction", true);
    gammaN = gammaNFrom(coeffs, species, noAttraction, "", notes);
    if (gammaN < 0) coeffs.fail("gammaN", "gammaN must be >= 0");
}

HertzViscoelastic::Coeffs HertzViscoelastic::coefficients(const ContactPair& p, const ContactPairs& species,
                                                         Notes& notes) const
{
    Coeffs c;
    c.E = pairModulus(*p.a, *p.b);
    const Dictionary* over = p.override;
    c.gammaN = over && (over->found("gammaN") || over->found("restitution"))
                   ? gammaNFrom(*over, species, noAttraction, " of " + p.name, notes)
                   : gammaN;
    if (over && c.gammaN < 0) over->fail("gammaN", "gammaN must be >= 0");
    return c;
}

std::string HertzViscoelastic::describe(const Coeffs& c) const
{
    std::ostringstream os;
    os.precision(5);
    os << "E " << c.E << " Pa, gammaN " << c.gammaN << " s";
    return os.str();
}

NormalLimits HertzViscoelastic::limits(const Coeffs& c, scalar R, scalar m, scalar v) const
{
    NormalLimits l;
    l.contactTime = contactTime(c.E, R, m, v);
    const scalar deltaMax = peakOverlap(c.E, R, m, v);
    const scalar k = c.E * std::sqrt(R * deltaMax);
    const scalar omega = std::sqrt(k / m);
    const scalar zeta = c.gammaN * omega / 2;
    // 2/omega (sqrt(1 + zeta^2) - zeta), written so it cannot round to 0 at large zeta
    l.damping = 2 / omega / (std::sqrt(1 + zeta * zeta) + zeta);
    l.peakForce = 2.0 / 3.0 * k * deltaMax;
    return l;
}

scalar HertzViscoelastic::restitution(const Coeffs& c, scalar R, scalar m, scalar v) const
{
    return packFoam::restitution(restitutionBeta(c.gammaN, c.E, R, m) * std::pow(v, 0.2), noAttraction);
}

scalar HertzViscoelastic::peakOverlap(scalar E, scalar R, scalar m, scalar v)
{
    // 1/2 m v^2 = integral 2/3 E sqrt(R) d^(3/2) dd = 4/15 E sqrt(R) dmax^(5/2)
    return std::pow(15 * m * v * v / (8 * E * std::sqrt(R)), 0.4);
}

scalar HertzViscoelastic::contactTime(scalar E, scalar R, scalar m, scalar v)
{
    // t_c = 2 (deltaMax / v) integral_0^1 dx / sqrt(1 - x^(5/2)) = 2.94324 deltaMax / v
    constexpr scalar twiceIntegral = 2.943240; // 2 sqrt(pi) Gamma(7/5) / Gamma(9/10)
    return twiceIntegral * peakOverlap(E, R, m, v) / v;
}

} // namespace packFoam
