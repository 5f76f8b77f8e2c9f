// Normal contact force: the linear spring-dashpot (Cundall and Strack 1979; LAMMPS
// pair gran/hooke and GRANULAR `hooke`, LIGGGHTS `model hooke`).
//
//   Fn = [ kn deltaN - gamman (vij . n) ] n          kn [N/m], gamman [kg/s]
//
// (vij . n = -d(deltaN)/dt). With the no-attraction clamp (default on) the total normal force
// never pulls: Fn = max(Fn, 0). Head-on, a pair of effective mass m* is a damped oscillator,
// omega0^2 = kn/m*, beta = gamman/(2 m*), omega_d^2 = omega0^2 - beta^2, and (unclamped)
//   contact time  t_c = pi / omega_d,         restitution  e = exp(-beta pi / omega_d),
// both independent of the impact speed. Given e and t_c on a reference pair instead
// (LIGGGHTS' convention; LAMMPS' pair gran/hooke takes gamma_n = gamman / m* in 1/s):
//   kn = m* (pi^2 + ln^2 e) / t_c^2,     gamman = -2 m* ln e / t_c
// (= sqrt(4 m* kn / (1 + (pi / ln e)^2)), LIGGGHTS' form). kn and gamman are then used for
// every pair unless the pair's `pairs` entry sets its own (kn, gamman, or e and contactTime).
// With the clamp, the force reaches 0 at omega_d t* = pi - atan(gamman omega_d / (kn - gamman
// beta)) before the overlap ends, and the pair leaves at the speed of that instant:
//   e = -exp(-beta t*) (cos(omega_d t*) - beta/omega_d sin(omega_d t*))   (restitution()).
// Coefficients (constant/interactionProperties):
//     normal { type hooke; hookeCoeffs { kn 50 [N/m]; gamman 2e-9 [kg/s]; noAttraction yes; } }
//     normal { type hooke; hookeCoeffs { e 0.9; contactTime 1e-7 [s]; pair (large large); } }
// Units: SI.
#pragma once

#include "contact.H"
#include "subModel.H"

#include <tuple>

namespace packFoam
{

struct HookeSpringDashpot
{
    struct Coeffs
    {
        scalar kn = 0;     // normal spring stiffness [N/m]
        scalar gamman = 0; // normal damping coefficient [kg/s]
        static constexpr auto fields() { return std::make_tuple(&Coeffs::kn, &Coeffs::gamman); }
    };

    bool noAttraction = true;
    Coeffs given; // the default of every pair (read)

    static constexpr const char* typeName = "hooke";
    static constexpr bool cohesive = false;
    static constexpr const char* contactLabel = "hooke";

    void read(const Dictionary& coeffs, const ContactPairs& species, Notes& notes);
    Coeffs coefficients(const ContactPair& p, const ContactPairs& species, Notes& notes) const;
    std::string describe(const Coeffs& c) const;

    PACKFOAM_INLINE scalar force(const Coeffs& c, scalar, scalar deltaN, scalar vn) const
    {
        const scalar F = c.kn * deltaN - c.gamman * vn;
        return noAttraction && F < 0 ? scalar(0) : F;
    }

    // The advisor's facts: t_c = pi / omega_d (pi / omega0 if overdamped), the damping limit
    // 2/omega0 (sqrt(1 + zeta^2) - zeta) with zeta = gamman / (2 sqrt(m kn)), the peak force
    // kn deltaMax = v sqrt(m kn) (elastic).
    NormalLimits limits(const Coeffs& c, scalar effectiveRadius, scalar effectiveMass, scalar v) const;
    // e of a head-on impact (speed-independent): exp(-beta pi / omega_d), or with the clamp the
    // speed at the instant the force reaches 0 (above); 0 if overdamped.
    scalar restitution(const Coeffs& c, scalar effectiveRadius, scalar effectiveMass, scalar v) const;

    // kn and gamman of restitution e and contact time tc for effective mass m (above).
    static Coeffs fromRestitution(scalar e, scalar tc, scalar effectiveMass);
};

} // namespace packFoam
