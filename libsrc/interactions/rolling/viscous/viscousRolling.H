// Rolling resistance, viscous: the torque term of the paper's Eq 2 read literally with gammaR
// in seconds (doc/physics.md, "Rolling resistance"); each particle's own omega_i.
//
//   T_i = -gammaR Ri |Fn| omega_i                          gammaR [s]
//
// Parameters per pair: gammaR (the Coeffs' default, or the pair's `pairs` entry).
// Coefficients: rolling { type viscous; viscousCoeffs { gammaR 2e-3 [s]; } }
#pragma once

#include "contact.H"
#include "subModel.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>

namespace packFoam
{

struct ViscousRolling
{
    struct Coeffs
    {
        scalar gammaR = 0; // viscous rolling coefficient [s]
        static constexpr auto fields() { return std::make_tuple(&Coeffs::gammaR); }
    };

    scalar gammaR = 0; // the default of every pair (read)

    static constexpr const char* typeName = "viscous";
    static constexpr bool usesInverseSpin = false;
    static constexpr bool makesTorque = true;

    void read(const Dictionary& coeffs, const ContactPairs& species, Notes& notes);
    Coeffs coefficients(const ContactPair& p, const ContactPairs& species, Notes& notes) const;
    std::string describe(const Coeffs& c) const;
    // The spin decay rate gammaR R Fmax / I: dt <= I / (gammaR R Fmax) (smallest R and I of
    // the pair, Fmax the normal model's peak force).
    scalar timeStepLimit(const Coeffs& c, scalar Rmin, scalar inertiaMin, scalar Fmax) const
    {
        return c.gammaR > 0 ? inertiaMin / (c.gammaR * Rmin * Fmax) : std::numeric_limits<scalar>::infinity();
    }

    PACKFOAM_INLINE void torque(const Coeffs& c, const ContactGeometry& g, scalar normalForce, scalar,
                                ContactResult& r) const
    {
        r.torqueOnI -= c.gammaR * g.Ri * normalForce * g.omegaI;
        r.torqueOnJ -= (g.inertiaJ > 0 ? c.gammaR * g.Rj * normalForce : scalar(0)) * g.omegaJ; // 0 for a wall
    }
};

} // namespace packFoam
