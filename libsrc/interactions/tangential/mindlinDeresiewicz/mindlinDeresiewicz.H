// Tangential contact force: the paper's Mindlin-Deresiewicz law (Eq 5, 6, 8).
//
//   deltaT = integral over the contact of the tangential surface velocity (Eq 6)
//   deltaMax = mu (2 - xi) / (2 (1 - xi)) deltaN                            (Eq 8)
//   |Ft| = mu |Fn| [1 - (1 - |deltaT|/deltaMax)^(3/2)], opposing deltaT     (Eq 5)
//   |deltaT| >= deltaMax: sliding, |Ft| = mu |Fn|, deltaT held at deltaMax.
//
// deltaT is contact history. Each step it is first turned back into the current tangent
// plane (magnitude kept: the pair may have rotated), then advanced by vt dt, with vt the
// half-step velocity of velocity Verlet (midpoint rule, second order).
// Parameters per pair: mu (the Coeffs' default, or the pair's `pairs` entry) and
// deltaMax / deltaN of Eq 8 with the pair's Poisson ratio (pairMaterial.H).
// Coefficients: tangential { type mindlinDeresiewicz; mindlinDeresiewiczCoeffs { mu 0.3; } }
// Units: SI; mu dimensionless.
#pragma once

#include "contact.H"
#include "subModel.H"

#include <cmath>
#include <tuple>

namespace packFoam
{

struct MindlinDeresiewicz
{
    struct Coeffs
    {
        scalar mu = 0;             // Coulomb friction coefficient gammaT (Eq 5)         [-]
        scalar deltaMaxFactor = 0; // mu (2 - xi) / (2 (1 - xi)) (Eq 8)                  [-]
        static constexpr auto fields() { return std::make_tuple(&Coeffs::mu, &Coeffs::deltaMaxFactor); }
    };

    scalar mu = 0; // the default of every pair (read)

    static constexpr const char* typeName = "mindlinDeresiewicz";
    static constexpr bool needsHistory = true;
    static constexpr bool makesTorque = true;

    void read(const Dictionary& coeffs, const ContactPairs& species, Notes& notes);
    Coeffs coefficients(const ContactPair& p, const ContactPairs& species, Notes& notes) const;
    std::string describe(const Coeffs& c) const;

    // Updates deltaT, returns the tangential force on i; sets `sliding`. Written without
    // branches (selects only), so that the contact pass can evaluate several contacts in
    // one vector instruction (contactForces.H); the cases are those of Eq 5 and 8.
    PACKFOAM_INLINE vector force(const Coeffs& c, const ContactGeometry& g, scalar normalForce, scalar dt,
                                 vector& deltaT, bool& sliding) const
    {
        // Rotate the history into the current tangent plane, keeping its length
        // (one square root and one division: sqrt(|deltaT|^2 / |projected|^2)); a history
        // along n (or none) is dropped.
        const scalar length2 = deltaT.squaredNorm();
        deltaT -= deltaT.dot(g.n) * g.n;
        const scalar projected2 = deltaT.squaredNorm();
        const bool rotate = projected2 > 0;
        const scalar keepLength = std::sqrt(length2 / (rotate ? projected2 : scalar(1)));
        deltaT *= rotate ? keepLength : scalar(0);
        deltaT += g.tangentialVelocity() * dt;
        const scalar deltaMax = c.deltaMaxFactor * g.deltaN;
        const scalar d2 = deltaT.squaredNorm();
        // No displacement or no friction: no force, history kept as it is.
        const bool active = d2 > 0 && deltaMax > 0;
        const scalar inverseD = active ? 1 / std::sqrt(active ? d2 : scalar(1)) : scalar(0);
        // Sliding (|deltaT| >= deltaMax): |Ft| = mu |Fn| against deltaT, held at deltaMax.
        sliding = active && d2 >= deltaMax * deltaMax;
        // Sticking: |Ft| = mu |Fn| [1 - s^(3/2)], s = 1 - |deltaT| / deltaMax (Eq 5).
        const scalar s = sliding ? scalar(0) : 1 - d2 * inverseD / (active ? deltaMax : scalar(1));
        const scalar mobilised = sliding ? scalar(1) : 1 - s * std::sqrt(s);
        const vector Ft = (-c.mu * normalForce * mobilised * inverseD) * deltaT;
        deltaT *= sliding ? deltaMax * inverseD : scalar(1);
        return Ft;
    }
    // Initial tangential stiffness d|Ft|/d|deltaT| at |deltaT| = 0: 3/2 mu Fn / deltaMax.
    static scalar stiffness(const Coeffs& c, scalar normalForce, scalar deltaN)
    {
        return 1.5 * c.mu * normalForce / (c.deltaMaxFactor * deltaN);
    }
};

} // namespace packFoam
