// Cohesion: the gap-activated Lennard-Jones attraction of the paper (Ferraz, Physica A,
// Eq 9; doc/cohesion.md).
//
//   F = 24 eps/sigma [2 (sigma/r)^13 - (sigma/r)^7] n,   sigma = 2^(-1/6) (Ri + Rj),
//
// active only for Ri + Rj < r < rc = cutoff (Ri + Rj) (cutoff 3 in the paper). At contact
// r = Ri + Rj is the potential minimum, so F = 0 there and it is zero inside contact (the
// Hertz model carries the repulsion). The maximum attraction is
//   Fmax = 24 (12/26) (7/26)^(7/6) eps/sigma = 2.3964 eps/sigma  at r = (26/7)^(1/6) sigma
//        = 1.1084 (Ri + Rj).
// The potential consistent with F, shifted to zero at the cutoff (so a pair that leaves the
// range conserves energy; the force itself jumps to zero at rc unless cutoffTreatment is
// shiftedForce):
//   U(r) = 4 eps [(sigma/r)^12 - (sigma/r)^6] - U0(rc)    for Ri + Rj < r < rc
//   U(r) = U(Ri + Rj) = -eps - U0(rc)                      inside contact (F = 0)
// With cutoffTreatment shiftedForce, F(r) - F(rc) is applied (continuous at rc), and U gets
// the matching linear term.
//
// Strength: `epsilon` (an energy, unit words allowed: 10 [uJ]) times `epsilonScale`
// (the calibration factor kappa of doc/cohesion.md, default 1), or `bondNumber`
// Bo = Fmax / (m g) of the lighter sphere of the pair: then eps = Bo m_min |g| sigma / 2.3964
// for every pair, from its own radii and masses (a polydisperse species keeps Bo exact).
//
// Walls (switch `walls`, default off): a sphere-plane gap, by the equal-sphere image
// convention: the wall acts on a sphere of radius R at height h like a sphere of the same
// radius whose surface touches the plane from behind, i.e. the pair law with Ri = Rj = R and
// r = h + R (same gap h - R as between the two spheres; active while h - R < (cutoff - 1) 2R).
// Its strength is the species-wall entry (default the species' own pair; Bo uses m of the
// sphere).
//
// constant/interactionProperties:
//     cohesion
//     {
//         type lennardJonesGap;                   // or none (the default without the entry)
//         lennardJonesGapCoeffs
//         {
//             epsilon     10 [uJ];   // or bondNumber 0.5;
//             epsilonScale 1;        // kappa: eps_SI = epsilonScale x epsilon
//             cutoff      3;         // rc / (Ri + Rj)
//             cutoffTreatment plain; // or shiftedForce
//             walls       no;        // sphere-wall attraction (convention above)
//             coulombLimit no;       // attraction in the Coulomb limit: see doc/cohesion.md
//             skin        0.4 [um];  // cohesion list skin (default: defaultSkin below)
//             updateInterval 1;      // k: the attraction is evaluated every k steps
//             updateMode  impulse;   // impulse (r-RESPA: k dt F at each evaluation) | held
//         }
//     }
//     pairs { small-large { epsilon 5 [uJ]; } large-wall { bondNumber 0.1; } }  // optional
// Units: SI.
#pragma once

#include "primitives.H"
#include "typePairTable.H"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace packFoam
{

class Dictionary;

// Strength of one species pair (or species-wall): exactly one of the two is used.
struct CohesionCoefficients
{
    scalar epsilon = 0;    // [J], used when !byBondNumber
    scalar bondNumber = 0; // [-], used when byBondNumber
    bool byBondNumber = false;
    bool active() const { return byBondNumber ? bondNumber > 0 : epsilon > 0; }
};

using CohesionTable = TypePairTable<CohesionCoefficients>;

// No cohesion (the default without a `cohesion` entry).
struct NoCohesion
{
    static constexpr const char* typeName = "none";
};

class LennardJonesGap
{
public:
    static constexpr const char* typeName = "lennardJonesGap";

    enum class CutoffTreatment { plain, shiftedForce };
    enum class UpdateMode { impulse, held };

    // Fmax sigma / eps and r(Fmax) / sigma (exact: (26/7)^(1/6)).
    static scalar maxForceFactor() { return 24.0 * (12.0 / 26.0) * std::pow(7.0 / 26.0, 7.0 / 6.0); }
    static scalar maxForceDistance() { return std::pow(26.0 / 7.0, 1.0 / 6.0); }
    // sigma / (Ri + Rj)
    static scalar sigmaFactor() { return std::pow(2.0, -1.0 / 6.0); }

    scalar cutoff = 3;
    CutoffTreatment cutoffTreatment = CutoffTreatment::plain;
    bool walls = false;
    scalar skin = 0;            // [m]; 0: defaultSkin
    // The cohesion list's default skin: 0.1 x the smallest diameter x min(k, 5). With k > 1 the
    // pass runs every k-th step, so its listed pairs cost k times less while the list's
    // rebuilds do not: a larger skin (fewer rebuilds, more listed pairs) pays (measured at
    // cutoff 3 on a dense bed, k = 10: skin 0.4 -> 2 um, 9 -> 2 rebuilds in 2000 steps, the
    // step 14 % cheaper; at k = 1 the same skin costs 5 %). The pass's result does not depend
    // on the skin (cohesionForces.H: out-of-range pairs change no bit).
    scalar defaultSkin(scalar smallestRadius) const
    {
        return 0.2 * smallestRadius * scalar(std::min(std::max(updateInterval, 1), 5));
    }
    int updateInterval = 1;     // k
    UpdateMode updateMode = UpdateMode::impulse;

    // Reads the Coeffs dictionary's switches (not the strengths: InteractionProperties).
    void readSettings(const Dictionary& coeffs);

    // eps [J] of a pair with radii sum sumR and the lighter mass mMin under |g|.
    static scalar epsilonOf(const CohesionCoefficients& c, scalar sumR, scalar mMin, scalar g)
    {
        if (!c.byBondNumber) return c.epsilon;
        return c.bondNumber * mMin * g * sigmaFactor() * sumR / maxForceFactor();
    }

    // The signed magnitude along n (positive repulsive, negative attractive) of the
    // unshifted law at distance r for a pair of radius sum sumR and strength eps; 0 outside
    // (sumR, rc).
    static scalar rawForce(scalar r, scalar sumR, scalar eps)
    {
        const scalar sigma = sigmaFactor() * sumR;
        const scalar x = sigma / r, x6 = x * x * x * x * x * x;
        return 24 * eps / sigma * x * x6 * (2 * x6 - 1);
    }
    static scalar rawPotential(scalar r, scalar sumR, scalar eps)
    {
        const scalar sigma = sigmaFactor() * sumR;
        const scalar x = sigma / r, x6 = x * x * x * x * x * x;
        return 4 * eps * x6 * (x6 - 1);
    }

    // The force actually applied at r (cutoff treatment included); 0 in contact or beyond rc.
    scalar force(scalar r, scalar sumR, scalar eps) const
    {
        const scalar rc = cutoff * sumR;
        if (r <= sumR || r >= rc) return 0;
        scalar F = rawForce(r, sumR, eps);
        if (cutoffTreatment == CutoffTreatment::shiftedForce) F -= rawForce(rc, sumR, eps);
        return F;
    }
    // force(r) / r from r^2, for the pair pass: with x = sigma / r,
    //   F / r = 24 eps / sigma^2 x^8 (2 x^6 - 1),   x^2 = sigma^2 / r^2,
    // one division and no square root (plain cutoff). The caller has checked
    // (Ri + Rj)^2 < r^2 < rc^2. Equal to force(sqrt(r2)) / sqrt(r2) to rounding (tested).
    scalar forceOverDistance(scalar r2, scalar sumR, scalar eps) const
    {
        const scalar sigma2 = sigmaFactor() * sigmaFactor() * sumR * sumR;
        const scalar x2 = sigma2 / r2, x6 = x2 * x2 * x2;
        scalar FoverR = 24 * eps / sigma2 * x6 * x2 * (2 * x6 - 1);
        if (cutoffTreatment == CutoffTreatment::shiftedForce)
            FoverR -= rawForce(cutoff * sumR, sumR, eps) / std::sqrt(r2);
        return FoverR;
    }

    // The potential whose -dU/dr is force(), zero at and beyond rc, constant in contact.
    scalar potential(scalar r, scalar sumR, scalar eps) const
    {
        const scalar rc = cutoff * sumR;
        if (r >= rc) return 0;
        const scalar rr = std::max(r, sumR);
        scalar U = rawPotential(rr, sumR, eps) - rawPotential(rc, sumR, eps);
        if (cutoffTreatment == CutoffTreatment::shiftedForce) U += (rr - rc) * rawForce(rc, sumR, eps);
        return U;
    }

    // Stiffness of the well at contact, 72 eps / (Ri + Rj)^2 (|dF/dr| at r = Ri + Rj).
    static scalar contactStiffness(scalar sumR, scalar eps) { return 72 * eps / (sumR * sumR); }
    // Depth of the (shifted) well: the energy a pair gains falling from rc to contact.
    scalar wellDepth(scalar sumR, scalar eps) const { return -potential(sumR, sumR, eps); }

    std::string describe() const;
};

} // namespace packFoam
