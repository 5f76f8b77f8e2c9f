// One contact, computed once as shared geometry, then handed to the sub-models in a fixed
// order (normal, tangential, rolling), as LAMMPS GRANULAR does.
//
// Conventions (doc/physics.md, "Contact geometry"; the paper's Eq 1-6):
//   n       unit normal from j to i
//   deltaN  overlap Ri + Rj - |ri - rj| (Eq 4), > 0 in contact                 [m]
//   R       effective radius Ri Rj / (Ri + Rj); a wall is Rj -> inf: R = Ri     [m]
//   vij     vi - vj                                                              [m/s]
// The contact point lies on the plane of the overlap circle, at distance
//   aI = (d^2 + Ri^2 - Rj^2) / (2 d)  from i's centre and aJ = d - aI from j's
// (d = |ri - rj|; a wall: aI = d, the centre's height, aJ = 0), so the velocity of i's
// surface relative to j's at the contact is
//   vc = vij + n x (aI omega_i + aJ omega_j).
// The paper's Eq 6 writes Ri, Rj for the lever arms; they differ by O(deltaN) and would
// make a rigidly rotating overlapping pair slip at omega deltaN (a spurious tangential
// force, tested). packFoam uses aI, aJ for the surface velocity and for the torque of Ft,
// and Ri for the rolling term as Eq 2 does. (Sign convention tested by the 5/7
// sliding-to-rolling test, not by eye.)
#pragma once

#include "primitives.H"

namespace packFoam
{

struct ContactGeometry
{
    vector n = vector::Zero();
    scalar deltaN = 0;
    scalar Ri = 0;
    scalar Rj = 0; // 0 for a wall (it does not spin)
    scalar leverI = 0; // aI: centre of i to the contact plane [m]
    scalar leverJ = 0; // aJ: centre of j to the contact plane (0 for a wall) [m]
    scalar effectiveRadius = 0;
    vector vij = vector::Zero();
    vector omegaI = vector::Zero();
    vector omegaJ = vector::Zero();
    scalar inertiaI = 0; // [kg m^2], for the rolling regularisation
    scalar inertiaJ = 0; // 0 for a wall
    // 1/|omega_i|, 1/|omega_j| (0 for omega = 0) when the caller has them per particle (the
    // contact pass computes them once per step, not once per contact end); negative: not
    // given, the rolling model computes them.
    scalar inverseSpinI = -1;
    scalar inverseSpinJ = -1;

    // Normal component of vij (negative when approaching): d(deltaN)/dt = -vn.
    scalar vn() const { return vij.dot(n); }
    // Relative velocity of the surfaces at the contact point, tangential part.
    vector tangentialVelocity() const
    {
        const vector vc = vij + n.cross(leverI * omegaI + leverJ * omegaJ);
        return vc - vc.dot(n) * n;
    }
};

// What a contact does to its two bodies.
struct ContactResult
{
    vector forceOnI = vector::Zero();  // j's force on i; i's on j is the opposite
    vector torqueOnI = vector::Zero();
    vector torqueOnJ = vector::Zero();
    scalar normalForce = 0;            // |Fn| after the no-attraction clamp [N]
    bool sliding = false;
};

} // namespace packFoam
