// The particle-wall part of the contact pass (contactForces.H): which particles touch which
// wall faces, then those contacts in batches of lane rows (laneRows.H), as pairs with a
// sphere of infinite radius that does not move (contact.H).
#pragma once

#include "box.H"
#include "laneRows.H"
#include "pairContacts.H"
#include "particleCloud.H"
#include "wallContacts.H"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace packFoam
{

// ---- Walls ---------------------------------------------------------------------------------
// Wall contacts of the particles [begin, end), found as the pairs are (a cheap test, then only
// the contacts are evaluated) and appended at out, out + 1, ... as (particle, face), by particle
// then face. A face the particle has left loses its history (Eq 6); WallContacts remembers
// which faces may hold some, so a particle far from every wall costs no history read.
inline std::size_t findWallContacts(const ParticleCloud& c, WallContacts& walls, const Box& box, std::size_t begin,
                                    std::size_t end, std::size_t out, PairResults& s)
{
    const vector* x = c.position().data();
    const scalar* R = c.radius().data();
    const std::vector<int>& faces = walls.wallFaces();
    // Which faces each particle touches, one face at a time over all particles (a loop the
    // compiler vectorises), as a bit mask per particle.
    std::uint8_t* touch = s.wallTouch.data(); // sized by the caller (threads share it)
    std::fill(touch + begin, touch + end, std::uint8_t(0));
    for (const int f : faces)
    {
        const int axis = f / 2;
        const bool minSide = (f % 2) == 0;
        const scalar sign = minSide ? 1 : -1;
        const scalar plane = minSide ? box.min()[axis] : box.max()[axis];
        const std::uint8_t bit = std::uint8_t(1u << f);
        for (std::size_t p = begin; p < end; ++p)
        {
            const scalar h = sign * (x[p][axis] - plane); // the centre's height above the wall
            touch[p] |= h < R[p] ? bit : std::uint8_t(0);
        }
    }
    std::size_t found = out;
    for (std::size_t p = begin; p < end; ++p)
    {
        std::uint8_t& held = walls.held(p);
        if ((touch[p] | held) == 0) continue; // most particles: no wall, no history
        if (held & ~touch[p]) // a contact has just ended: its history goes
            for (const int f : faces)
                if ((held & ~touch[p]) & (1u << f)) walls.deltaT(p, f) = vector::Zero();
        for (const int f : faces)
            if (touch[p] & (1u << f))
            {
                s.wallParticle[found] = int(p);
                s.wallFace[found] = f;
                ++found;
            }
        held = touch[p];
    }
    return found - out;
}

// The wall contacts [begin, end) of findWallContacts, `lanes` at a time, as pairs with a sphere
// of infinite radius that does not move (R = Ri, lever h, no second body: contact.H);
// `deliver(w, force, torque)` hands each result back in contact order.
template<class Model, class Deliver>
PACKFOAM_INLINE void wallBatches(const Model& model, const typename Model::Table& coeffs, const ParticleCloud& c,
                                 WallContacts& walls, const Box& box, PairResults& s, scalar* inverseSpin,
                                 bool lazySpin, std::size_t begin, std::size_t end, scalar dt,
                                 ContactStatistics& stats, Deliver&& deliver)
{
    using L = LaneRows<typename Model::Coefficients>;
    constexpr int lanes = contactLanes;
    const auto& x = c.position();
    const auto& R = c.radius();
    const auto& U = c.U();
    const auto& omega = c.omega();
    L rows;
    auto& in = rows.in;
    for (std::size_t b = begin; b < end; b += lanes)
    {
        const int used = int(std::min<std::size_t>(lanes, end - b));
        for (int l = 0; l < lanes; ++l)
        {
            const std::size_t w = b + std::size_t(l < used ? l : 0); // idle lanes repeat lane 0
            const std::size_t p = std::size_t(s.wallParticle[w]);
            const int f = s.wallFace[w], axis = f / 2;
            const bool minSide = (f % 2) == 0;
            const scalar h = minSide ? x[p][axis] - box.min()[axis] : box.max()[axis] - x[p][axis];
            in[L::nx][l] = axis == 0 ? (minSide ? 1 : -1) : 0; // from the wall into the box
            in[L::ny][l] = axis == 1 ? (minSide ? 1 : -1) : 0;
            in[L::nz][l] = axis == 2 ? (minSide ? 1 : -1) : 0;
            in[L::deltaN][l] = R[p] - h;
            in[L::Ri][l] = R[p];
            in[L::Rj][l] = 0;
            in[L::leverI][l] = h;
            in[L::leverJ][l] = 0;
            in[L::effectiveRadius][l] = R[p];
            rows.put(L::vx, l, U[p]);
            rows.put(L::wix, l, omega[p]);
            rows.put(L::wjx, l, vector::Zero());
            in[L::Ii][l] = c.inertia()[p];
            in[L::Ij][l] = 0;
            in[L::si][l] = !inverseSpin ? scalar(-1) : lazySpin ? spinOf(inverseSpin, omega, p) : inverseSpin[p];
            in[L::sj][l] = 0;
            rows.setCoefficients(l, coeffs.withWall(c.typeId()[p]));
            rows.put(L::tx, l, static_cast<const WallContacts&>(walls).deltaT(p, f));
        }
        evaluateLanes(model, rows, dt);
        for (int l = 0; l < used; ++l)
        {
            const std::size_t w = b + std::size_t(l);
            walls.deltaT(std::size_t(s.wallParticle[w]), s.wallFace[w]) = rows.result(L::ox, l);
            deliver(w, rows.result(L::fx, l), rows.result(L::tix, l));
        }
        countLanes(rows, used, c, stats, [&](int l) { return std::size_t(s.wallParticle[b + std::size_t(l)]); });
        stats.wallContacts += used;
    }
}

} // namespace packFoam
