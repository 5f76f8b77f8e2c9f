// Observables of one particle state (doc/functionObjects.md), freud-like: construct with
// settings, compute(...), read the getters. Nothing here prints or writes files.
//
//   Coordination     z: mean number of particle-particle contacts (deltaN > 0) per particle
//                    whose centre lies in the region; also per species pair: z(a, b) = mean
//                    number of contacts with species b per particle of species a.
//   EnergyAnalysis   K (translational, rotational), U_g = m |g| h (h above the floor, along
//                    -g), per particle, and K/U_g.
//   CohesionRatio    zeta = <|F_LJ|> / <m g> over the particles (Eq 14b), |F_LJ| the magnitude
//                    of each particle's net Lennard-Jones force; zetaPairSum uses the sum of
//                    its pair magnitudes instead (the paper does not say which it averaged).
//   ContactAnalysis  particle-particle and wall contacts and max deltaN / min(Ri, Rj) from the
//                    geometry alone (the sliding fraction needs the contact history: the
//                    solver's ContactStatistics carries it at run time).
// Each compute() that needs contacts either takes the solver's contact list (any skin) or
// builds its own.
// Units: SI.
#pragma once

#include "box.H"
#include "cohesionField.H"
#include "neighbourList.H"
#include "particleCloud.H"

#include <vector>

namespace packFoam
{

class Coordination
{
public:
    // Contacts from `list` (pairs within its range; those with deltaN > 0 count).
    void compute(const ParticleCloud& c, const AxisAlignedBox& region, const NeighbourList& list);
    // Builds a contact list itself.
    void compute(const ParticleCloud& c, const Box& box, const AxisAlignedBox& region);

    scalar z() const { return z_; }                       // 0 if no particle in the region
    long particlesInRegion() const { return n_; }
    long contactsOfRegionParticles() const { return ends_; }
    int nSpecies() const { return nSpecies_; }
    scalar z(int a, int b) const { return zab_[std::size_t(a * nSpecies_ + b)]; }
    long particlesInRegion(int a) const { return na_[std::size_t(a)]; }
    const std::vector<int>& perParticle() const { return count_; } // contacts of every particle

private:
    scalar z_ = 0;
    long n_ = 0, ends_ = 0;
    int nSpecies_ = 0;
    std::vector<scalar> zab_;
    std::vector<long> na_;
    std::vector<int> count_;
};

class EnergyAnalysis
{
public:
    // floorPoint: a point of the floor (heights along -g from it).
    void compute(const ParticleCloud& c, const vector& gravity, const vector& floorPoint);
    scalar translational() const { return Kt_; }  // per particle [J]
    scalar rotational() const { return Kr_; }     // per particle [J]
    scalar kinetic() const { return Kt_ + Kr_; }
    scalar gravitational() const { return Ug_; }  // per particle [J]
    scalar ratio() const { return Ug_ > 0 ? (Kt_ + Kr_) / Ug_ : 0; } // K/U_g

private:
    scalar Kt_ = 0, Kr_ = 0, Ug_ = 0;
};

class CohesionRatio
{
public:
    // From a per-particle cohesion field (the solver's, or one evaluated after the fact by
    // the solver's cohesion pass: functionObject.H's CohesionEvaluator).
    void compute(const ParticleCloud& c, const vector& gravity, const CohesionField& field);

    scalar zeta() const { return zeta_; }
    scalar zetaPairSum() const { return zetaSum_; }
    scalar meanForce() const { return meanF_; }   // <|F_LJ|> [N]
    scalar meanWeight() const { return meanW_; }  // <m g> [N]
    long bondedParticles() const { return bonded_; } // with a nonzero F_LJ

private:
    scalar zeta_ = 0, zetaSum_ = 0, meanF_ = 0, meanW_ = 0;
    long bonded_ = 0;
};

class ContactAnalysis
{
public:
    void compute(const ParticleCloud& c, const Box& box, const NeighbourList& list);
    void compute(const ParticleCloud& c, const Box& box);
    long contacts() const { return contacts_; }
    long wallContacts() const { return walls_; }
    scalar maxOverlapRatio() const { return maxOverlap_; }

private:
    long contacts_ = 0, walls_ = 0;
    scalar maxOverlap_ = 0;
};

} // namespace packFoam
