// Rolling resistance "type A": the torque term of the paper's Eq 2 read with a dimensionless
// muR (doc/physics.md, "Rolling resistance"); each particle's own omega_i, as the paper has it.
//
//   T_i = -muR Ri |Fn| omega_i / max(|omega_i|, omegaC)    muR [-]
//
// Below omegaC it is viscous so that it cannot flip the spin within a step:
// omegaC = 6 muR Ri |Fn| dt / I_i makes the linearised decay rate 1/(6 dt) per contact,
// stable for up to 12 simultaneous contacts. Each contact adds the term to both particles.
// Parameters per pair: muR (the Coeffs' default, or the pair's `pairs` entry).
// Coefficients: rolling { type constantTorque; constantTorqueCoeffs { muR 0.002; } }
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

struct ConstantTorqueRolling
{
    struct Coeffs
    {
        scalar muR = 0; // rolling friction coefficient [-]
        static constexpr auto fields() { return std::make_tuple(&Coeffs::muR); }
    };

    scalar muR = 0; // the default of every pair (read)

    static constexpr const char* typeName = "constantTorque";
    static constexpr bool usesInverseSpin = true;
    static constexpr bool makesTorque = true;

    void read(const Dictionary& coeffs, const ContactPairs& species, Notes& notes);
    Coeffs coefficients(const ContactPair& p, const ContactPairs& species, Notes& notes) const;
    std::string describe(const Coeffs& c) const;
    // Regularised below omegaC: no step limit of its own.
    scalar timeStepLimit(const Coeffs&, scalar, scalar, scalar) const { return std::numeric_limits<scalar>::infinity(); }

    PACKFOAM_INLINE void torque(const Coeffs& c, const ContactGeometry& g, scalar normalForce, scalar dt,
                                ContactResult& r) const
    {
        // Branch-free (contactForces.H evaluates several contacts at once): a wall (I_j = 0)
        // gets a zero coefficient instead of a skipped line.
        r.torqueOnI -= coefficient(c.muR, g.Ri, g.inertiaI, g.omegaI, g.inverseSpinI, normalForce, dt) * g.omegaI;
        const scalar cJ = coefficient(c.muR, g.Rj, g.inertiaJ, g.omegaJ, g.inverseSpinJ, normalForce, dt);
        r.torqueOnJ -= (g.inertiaJ > 0 ? cJ : scalar(0)) * g.omegaJ;
    }
    // min(muR R Fn / |omega|, I / (6 dt)): the torque is -coefficient omega. 1/|omega| from the
    // caller when given (>= 0), else computed here (a select, so no branch either way).
    static PACKFOAM_INLINE scalar coefficient(scalar muR, scalar R, scalar inertia, const vector& omega,
                                              scalar inverseSpin, scalar Fn, scalar dt)
    {
        const scalar w2 = inverseSpin < 0 ? omega.squaredNorm() : scalar(0);
        const scalar own = w2 > 0 ? 1 / std::sqrt(w2 > 0 ? w2 : scalar(1)) : scalar(0);
        const scalar s = inverseSpin < 0 ? own : inverseSpin;
        return std::min(muR * R * Fn * s, inertia / (6 * dt));
    }
    // -muR R Fn omega / max(|omega|, omegaC) written as -omega min(muR R Fn / |omega|, I / (6 dt))
    // (omegaC = 6 muR R Fn dt / I), so that with 1/|omega| given (inverseSpin >= 0) a contact
    // needs no square root and no division.
    static PACKFOAM_INLINE vector term(scalar muR, scalar R, scalar inertia, const vector& omega, scalar inverseSpin,
                                       scalar Fn, scalar dt)
    {
        return -coefficient(muR, R, inertia, omega, inverseSpin, Fn, dt) * omega;
    }
    static vector term(scalar muR, scalar R, scalar inertia, const vector& omega, scalar Fn, scalar dt)
    {
        return term(muR, R, inertia, omega, scalar(-1), Fn, dt);
    }
};

} // namespace packFoam
