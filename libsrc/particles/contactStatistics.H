// What the contact pass reports each step (contactForces.H fills it; the function objects and
// the solver's log read it). A result type of its own, so that readers need no kernel.
#pragma once

#include "primitives.H"

namespace packFoam
{

struct ContactStatistics
{
    long contacts = 0;      // particle-particle
    long wallContacts = 0;
    long sliding = 0;
    scalar maxOverlapRatio = 0; // max deltaN / min(Ri, Rj)
    long maxOverlapParticle = -1; // origId of a particle in that contact
};

} // namespace packFoam
