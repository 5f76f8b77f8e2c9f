// Contacts of particles with the flat walls of the box (any of its six faces that is a
// wall): the same normal, tangential and rolling models as between particles with
// R = Ri, m = mi (PHYSICS.md section 1: a wall is Rj -> inf, mj -> inf; it does not move
// or spin). Each particle has one tangential-history slot per face, permuted with the
// particles when they are re-sorted, written to time directories as wall records of the
// contact history (idJ = -face - 1).
#pragma once

#include "box.H"
#include "contactHistory.H"
#include "particleCloud.H"

#include <vector>

namespace packFoam
{

class WallContacts
{
public:
    explicit WallContacts(const Box& box);

    void resize(std::size_t nParticles) { deltaT_.resize(6 * nParticles, vector::Zero()); }
    vector& deltaT(std::size_t particle, int face) { return deltaT_[6 * particle + std::size_t(face)]; }
    const std::vector<int>& wallFaces() const { return faces_; }

    // Follow a re-sorting of the particles (new k is old order[k]).
    void permute(const std::vector<std::size_t>& order);

    ContactHistory exportHistory(const ParticleCloud& cloud) const;
    // Apply records whose idJ < 0 (wall contacts) by matching origIds.
    void importHistory(const ContactHistory& records, const ParticleCloud& cloud);

private:
    std::vector<int> faces_;
    std::vector<vector> deltaT_;
};

} // namespace packFoam
