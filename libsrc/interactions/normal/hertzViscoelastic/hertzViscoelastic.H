// Normal contact force: viscoelastic Hertz (the paper's Eq 3; Brilliantov et al. 1996).
//
//   Fn = [ 2/3 E sqrt(R) deltaN^(3/2) - gammaN E sqrt(R) sqrt(deltaN) (vij . n) ] n
//
// gammaN [s] is Brilliantov's dissipative constant A times 3/2:
// Fn = 2/3 E sqrt(R) [deltaN^(3/2) + 3/2 A sqrt(deltaN) d(deltaN)/dt]. With the
// no-attraction clamp (default on) the total normal force never pulls: Fn = max(Fn, 0).
// Parameters per pair: E (Eq 7, 2 E* of the two materials: pairMaterial.H) and gammaN, a
// material constant: given, or derived on one reference pair from a restitution target, and
// used for every pair unless the pair's `pairs` entry sets its own.
// Coefficients (constant/interactionProperties):
//     normal { type hertzViscoelastic; hertzViscoelasticCoeffs {
//         gammaN 5e-9 [s];        // or: restitution { e 0.9; speed 0.06 [m/s]; pair (large large); }
//                                 //  or: restitution { beta 0.12; }  (beta = 3/2 gammaN k^(2/5))
//         noAttraction yes; } }
// Units: SI.
#pragma once

#include "contact.H"
#include "subModel.H"

#include <cmath>
#include <tuple>

namespace packFoam
{

struct HertzViscoelastic
{
    struct Coeffs
    {
        scalar E = 0;      // pair elastic modulus (Eq 7, see pairMaterial.H)  [Pa]
        scalar gammaN = 0; // normal dissipative constant (Eq 3)                [s]
        static constexpr auto fields() { return std::make_tuple(&Coeffs::E, &Coeffs::gammaN); }
    };

    bool noAttraction = true;
    scalar gammaN = 0; // the default of every pair (read)

    static constexpr const char* typeName = "hertzViscoelastic";
    static constexpr bool cohesive = false; // never pulls with noAttraction (Fn >= 0)
    static constexpr const char* contactLabel = "Hertz"; // the advisor's name for its contact time

    void read(const Dictionary& coeffs, const ContactPairs& species, Notes& notes);
    Coeffs coefficients(const ContactPair& p, const ContactPairs& species, Notes& notes) const;
    std::string describe(const Coeffs& c) const;

    // |Fn| (signed before the clamp) for overlap deltaN > 0 and normal velocity vn = vij.n.
    PACKFOAM_INLINE scalar force(const Coeffs& c, scalar effectiveRadius, scalar deltaN, scalar vn) const
    {
        const scalar a = c.E * std::sqrt(effectiveRadius * deltaN); // E sqrt(R) sqrt(deltaN)
        const scalar F = a * (scalar(2) / 3 * deltaN - c.gammaN * vn);
        return noAttraction && F < 0 ? scalar(0) : F;
    }

    // Tangent stiffness dFn/d(deltaN) of the elastic part: E sqrt(R deltaN) [N/m].
    static scalar stiffness(const Coeffs& c, scalar effectiveRadius, scalar deltaN)
    {
        return c.E * std::sqrt(effectiveRadius * deltaN);
    }

    // The advisor's facts of an impact at v (doc/physics.md, "Time step"): the elastic contact
    // time; the damping limit 2/omega (sqrt(1 + zeta^2) - zeta) with omega^2 = k/m,
    // k = E sqrt(R deltaMax), zeta = gammaN omega / 2 (the viscous term of Eq 3 is gammaN k);
    // the peak elastic force 2/3 k deltaMax.
    NormalLimits limits(const Coeffs& c, scalar effectiveRadius, scalar effectiveMass, scalar v) const;
    // e of a head-on impact at v: the collision ODE (restitution.H) with beta of the pair.
    scalar restitution(const Coeffs& c, scalar effectiveRadius, scalar effectiveMass, scalar v) const;

    // Peak overlap of an elastic head-on impact at speed v (energy balance:
    // 1/2 m v^2 = 4/15 E sqrt(R) deltaMax^(5/2)).
    static scalar peakOverlap(scalar E, scalar effectiveRadius, scalar effectiveMass, scalar v);
    // Duration of an elastic head-on impact at speed v: 2.94324 deltaMax / v
    // (Hertz; the integral of d(delta)/sqrt(1 - (delta/deltaMax)^(5/2))).
    static scalar contactTime(scalar E, scalar effectiveRadius, scalar effectiveMass, scalar v);
};

} // namespace packFoam
