// One head-on collision run through the solver's own machinery: a contact model (any
// ContactModel<Normal, Tangential, Rolling> from modelRegistry.H) and its own parameter table
// (ContactModel::Table), the Stepper (velocity Verlet, velocityVerlet.H, with the neighbour list and wall
// contacts of stepper.H), no gravity. Two spheres of species typeI, typeJ meet along x at
// relative speed v (Eq 8b), or (typeJ < 0) one sphere meets the box's xMin wall at v. They
// start a few steps apart; the run ends a few steps after the surfaces part, and
//   e = -(vij . n)_after / (vij . n)_before            (Eq 8a)
// The time step is given (restitutionCurve takes the advisor's value at this v, as
// `deltaT auto` would). The rig of restitutionCurve and of the collision tests. Units: SI.
#pragma once

#include "box.H"
#include "particleCloud.H"
#include "stepper.H"

#include <algorithm>
#include <string>
#include <vector>

namespace packFoam
{

struct HeadOnSpecies
{
    std::vector<std::string> names; // all species of the case, by typeId
    std::vector<scalar> rho;        // density per typeId [kg/m^3]
};

struct HeadOnResult
{
    scalar e = 0;           // restitution coefficient
    scalar contactTime = 0; // contactSteps dt [s]
    long contactSteps = 0;  // from the first step in overlap to the step that parts, both counted
    long steps = 0;
    scalar peakOverlap = 0; // largest overlap deltaN during the contact [m]
    bool separated = false; // false: the pair stuck (e reported as 0)
};

template<class Model>
HeadOnResult headOnCollision(const Model& model, const typename Model::Table& coeffs, const HeadOnSpecies& species,
                             int typeI, scalar Ri, int typeJ, scalar Rj, scalar v, scalar dt)
{
    const bool wall = typeJ < 0;
    const scalar L = 40 * std::max(Ri, wall ? Ri : Rj);
    const Box box(vector::Zero(), vector(L, L, L));
    const scalar gap = 5 * v * dt; // five steps of approach
    const vector mid(L / 2, L / 2, L / 2);
    ParticleCloud cloud;
    cloud.speciesNames() = species.names;
    if (wall)
    {
        cloud.addParticle(vector(Ri + gap, L / 2, L / 2), Ri, typeI, 0, vector(-v, 0, 0));
    }
    else
    {
        // Centre-of-mass frame is not needed: only vij enters; i moves +x/2, j -x/2.
        cloud.addParticle(mid - vector(Ri + gap / 2, 0, 0), Ri, typeI, 0, vector(v / 2, 0, 0));
        cloud.addParticle(mid + vector(Rj + gap / 2, 0, 0), Rj, typeJ, 1, vector(-v / 2, 0, 0));
    }
    cloud.setMassFromDensity(species.rho);

    StepperSettings st;
    st.skin = 0.1 * std::min(Ri, wall ? Ri : Rj);
    st.resortInterval = 0; // keep the particle order: index 0 stays sphere i
    Stepper<Model> stepper(model, coeffs, box, vector::Zero(), st, cloud);
    stepper.initialise(cloud, 0, dt, false);

    auto overlap = [&]() {
        return wall ? Ri - cloud.position()[0].x() : Ri + Rj - (cloud.position()[1] - cloud.position()[0]).norm();
    };
    auto approachSpeed = [&]() { // (vi - vj) . n with n from j to i = -x (wall: +x)
        return wall ? -cloud.U()[0].x() : cloud.U()[0].x() - cloud.U()[1].x();
    };

    HeadOnResult r;
    // The longest plausible contact: 1e4 x the elastic estimate would be absurd; cap the run
    // at 1e7 steps so an overdamped (stuck) pair ends.
    const long maxSteps = 10000000;
    bool inContact = false;
    long partedAt = -1;
    for (long k = 0; k < maxSteps; ++k)
    {
        stepper.step(cloud, dt);
        ++r.steps;
        const scalar d = overlap();
        if (!inContact && d > 0) inContact = true;
        if (inContact && partedAt < 0)
        {
            ++r.contactSteps;
            r.peakOverlap = std::max(r.peakOverlap, d);
            if (d <= 0) { partedAt = k; r.separated = true; }
        }
        if (partedAt >= 0 && k >= partedAt + 3) break;
        if (inContact && partedAt < 0 && r.contactSteps > 1000000) break; // stuck inside: e = 0
    }
    r.contactTime = scalar(r.contactSteps) * dt;
    r.e = r.separated ? -approachSpeed() / v : 0;
    return r;
}

} // namespace packFoam
