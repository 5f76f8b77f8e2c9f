// The contact kernel: normal, tangential and rolling sub-models applied in a fixed order
// to one contact's shared geometry. A template over its sub-models, so a scene that turns
// a model off (`none`) pays nothing for it and the pair loop carries no string compares or
// virtual calls (the pattern of HOOMD's pair evaluators and LAMMPS GRANULAR's sub-model order).
// Each sub-model owns its parameter type (subModel.H); a pair's parameters are the three
// side by side (ContactCoefficients), looked up in a TypePairTable.
#pragma once

#include "contact.H"
#include "constantTorqueRolling.H"
#include "hertzViscoelastic.H"
#include "mindlinDeresiewicz.H"
#include "noRolling.H"
#include "noTangential.H"
#include "typePairTable.H"
#include "viscousRolling.H"

#include <type_traits>

namespace packFoam
{

// The parameters of one species pair (or species-wall) for a model combination.
template<class Normal, class Tangential, class Rolling>
struct ContactCoefficients
{
    typename Normal::Coeffs normal;
    typename Tangential::Coeffs tangential;
    typename Rolling::Coeffs rolling;

    static_assert(checkFields<typename Normal::Coeffs>() && checkFields<typename Tangential::Coeffs>()
                      && checkFields<typename Rolling::Coeffs>(),
                  "a sub-model's Coeffs has a member that its fields() does not list");
};

template<class Normal, class Tangential, class Rolling>
struct ContactModel
{
    using NormalModel = Normal;
    using TangentialModel = Tangential;
    using RollingModel = Rolling;
    using Coefficients = ContactCoefficients<Normal, Tangential, Rolling>;
    using Table = TypePairTable<Coefficients>;

    Normal normal;
    Tangential tangential;
    Rolling rolling;

    // Rotation must be integrated only if some sub-model makes a torque.
    static constexpr bool hasTorque = Tangential::makesTorque || Rolling::makesTorque;
    // Whether the contact pass keeps tangential history per listed pair and wall contact.
    static constexpr bool needsHistory = Tangential::needsHistory;
    // Whether the contact pass should hand the rolling model 1/|omega| per particle.
    static constexpr bool usesInverseSpin = Rolling::usesInverseSpin;

    // Forces and torques of one contact (g.deltaN > 0); deltaT is its history.
    PACKFOAM_INLINE ContactResult compute(const Coefficients& c, const ContactGeometry& g, scalar dt,
                                          vector& deltaT) const
    {
        ContactResult r;
        r.normalForce = normal.force(c.normal, g.effectiveRadius, g.deltaN, g.vn());
        r.forceOnI = r.normalForce * g.n;
        const vector Ft = tangential.force(c.tangential, g, r.normalForce, dt, deltaT, r.sliding);
        r.forceOnI += Ft;
        // Torque of Ft at the contact point, -aI n from i and +aJ n from j (contact.H).
        const vector nxFt = g.n.cross(Ft);
        r.torqueOnI = -g.leverI * nxFt;
        r.torqueOnJ = -g.leverJ * nxFt;
        rolling.torque(c.rolling, g, r.normalForce, dt, r);
        return r;
    }

    // The table of the three sub-models' tables (same nTypes).
    static Table combine(const TypePairTable<typename Normal::Coeffs>& n,
                         const TypePairTable<typename Tangential::Coeffs>& t,
                         const TypePairTable<typename Rolling::Coeffs>& r)
    {
        Table c;
        c.nTypes = n.nTypes;
        for (std::size_t k = 0; k < n.pair.size(); ++k) c.pair.push_back({n.pair[k], t.pair[k], r.pair[k]});
        for (std::size_t k = 0; k < n.wall.size(); ++k) c.wall.push_back({n.wall[k], t.wall[k], r.wall[k]});
        return c;
    }
};

} // namespace packFoam
