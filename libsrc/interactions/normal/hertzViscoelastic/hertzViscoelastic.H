// Normal contact force: viscoelastic Hertz (the paper's Eq 3; Brilliantov et al. 1996).
//
//   Fn = [ 2/3 E sqrt(R) deltaN^(3/2) - gammaN E sqrt(R) sqrt(deltaN) (vij . n) ] n
//
// gammaN [s] is Brilliantov's dissipative constant A times 3/2:
// Fn = 2/3 E sqrt(R) [deltaN^(3/2) + 3/2 A sqrt(deltaN) d(deltaN)/dt]. With the
// no-attraction clamp (default on) the total normal force never pulls: Fn = max(Fn, 0).
// Coefficients (constant/interactionProperties):
//     normal { type hertzViscoelastic; hertzViscoelasticCoeffs {
//         gammaN 5e-9 [s];        // or: restitution { e 0.9; speed 0.06 [m/s]; }
//         noAttraction yes; } }
// Units: SI.
#pragma once

#include "contact.H"

#include <cmath>

namespace packFoam
{

class Dictionary;

struct HertzViscoelastic
{
    bool noAttraction = true;

    static constexpr const char* typeName = "hertzViscoelastic";

    // |Fn| (signed before the clamp) for overlap deltaN > 0 and normal velocity vn = vij.n.
    PACKFOAM_INLINE scalar force(const PairCoefficients& c, scalar effectiveRadius, scalar deltaN,
                        scalar vn) const
    {
        const scalar a = c.E * std::sqrt(effectiveRadius * deltaN); // E sqrt(R) sqrt(deltaN)
        const scalar F = a * (scalar(2) / 3 * deltaN - c.gammaN * vn);
        return noAttraction && F < 0 ? scalar(0) : F;
    }

    // Tangent stiffness dFn/d(deltaN) of the elastic part: E sqrt(R deltaN) [N/m].
    static scalar stiffness(const PairCoefficients& c, scalar effectiveRadius, scalar deltaN)
    {
        return c.E * std::sqrt(effectiveRadius * deltaN);
    }

    // Peak overlap of an elastic head-on impact at speed v (energy balance:
    // 1/2 m v^2 = 4/15 E sqrt(R) deltaMax^(5/2)).
    static scalar peakOverlap(scalar E, scalar effectiveRadius, scalar effectiveMass, scalar v);
    // Duration of an elastic head-on impact at speed v: 2.94324 deltaMax / v
    // (Hertz; the integral of d(delta)/sqrt(1 - (delta/deltaMax)^(5/2))).
    static scalar contactTime(scalar E, scalar effectiveRadius, scalar effectiveMass, scalar v);
};

} // namespace packFoam
