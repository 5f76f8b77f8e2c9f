// The particle-particle part of the contact pass (contactForces.H): pass 1 finds the listed
// pairs in contact (a cheap, branch-free distance test), pass 2 evaluates only those, in
// batches of lane rows (laneRows.H).
#pragma once

#include "laneRows.H"
#include "neighbourList.H"
#include "particleCloud.H"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace packFoam
{

// The pairs found in contact by the overlap pass (pass 1), in list order, and what the
// force pass (pass 2) made of them. Pass 1 does only the cheap distance test, branch-free,
// so that pass 2 runs over contacts alone: no mispredicted contact/no-contact branch in the
// expensive kernel, and its lanes can be evaluated together (SIMD, batches of `lanes`).
struct PairResults
{
    std::vector<int> pair, first, second;   // per contact: list index k, particles i < j
    std::vector<vector> separation;         // ri - rj (minimum image)
    std::vector<scalar> distance2;          // |ri - rj|^2
    std::vector<int> contactOf;             // per listed pair: its contact, or -1 (threaded pass)
    std::vector<vector> force, torqueI, torqueJ; // per contact (threaded pass)
    std::vector<int> wallParticle, wallFace;     // per wall contact: particle, face (2 axis + side)
    std::vector<vector> wallForce, wallTorque;   // per wall contact (threaded pass)
    std::vector<int> wallFirst;                  // per particle: its first wall contact (threaded pass)
    std::vector<std::uint8_t> wallCount;         // per particle: its number of wall contacts
    std::vector<std::uint8_t> wallTouch;         // per particle: the faces it touches (bit per face)
    std::vector<scalar> inverseSpin; // 1/|omega| per particle (0 at rest), if the rolling model uses it
};

// 1/|omega_p| (0 where omega = 0): at most one square root and one division per particle per
// step instead of two per contact. The threaded pass, and the serial pass on a dense bed,
// fill it for every particle first; the serial pass on a dilute one fills it with -1 and
// computes a particle's value at its first contact (spinOf), so a step with few contacts
// pays nothing for it. All give the same bits.
inline scalar inverseSpinOf(const vector& omega)
{
    const scalar w2 = omega.squaredNorm();
    return w2 > 0 ? 1 / std::sqrt(w2) : scalar(0);
}

PACKFOAM_INLINE scalar spinOf(scalar* inverseSpin, const std::vector<vector>& omega, std::size_t p)
{
    if (inverseSpin[p] < 0) inverseSpin[p] = inverseSpinOf(omega[p]);
    return inverseSpin[p];
}

// Every particle's (the serial pass on a dense bed; the threaded pass does this in its region).
inline void computeInverseSpin(const ParticleCloud& c, std::vector<scalar>& inverseSpin)
{
    const std::size_t n = c.size();
    inverseSpin.resize(n);
    const auto& omega = c.omega();
    for (std::size_t p = 0; p < n; ++p) inverseSpin[p] = inverseSpinOf(omega[p]);
}

// Pass 1 over the particles [begin, end): every listed pair whose spheres overlap
// (|d|^2 < (Ri + Rj)^2) is appended at out, out + 1, ... (the arrays hold one slot per
// listed pair, so the unconditional stores stay in bounds); a pair out of contact loses its
// tangential history (Eq 6 integrates over one contact only). Returns the number found.
inline std::size_t findContacts(const ParticleCloud& c, NeighbourList& list, std::size_t begin, std::size_t end,
                                std::size_t out, bool history, bool markContacts, PairResults& s)
{
    // Written out, not through forEachListedPair (neighbourList.H): that form was not shown to be
    // as fast (the dilute step, where this loop is most of the work, within noise of +-3 %).
    const auto& x = c.position();
    const auto& R = c.radius();
    const int* offset = list.offset().data();
    const int* partner = list.partner().data();
    const vector* shift = list.hasShift() ? list.shift().data() : nullptr;
    vector* deltaT = history ? list.deltaT().data() : nullptr;
    int* pair = s.pair.data();
    int* first = s.first.data();
    int* second = s.second.data();
    vector* separation = s.separation.data();
    scalar* distance2 = s.distance2.data();
    int* contactOf = s.contactOf.data();
    std::size_t found = out;
    for (std::size_t i = begin; i < end; ++i)
    {
        const vector xi = x[i];
        const scalar Ri = R[i];
        for (int k = offset[i]; k < offset[i + 1]; ++k)
        {
            const int j = partner[k];
            vector d = xi - x[std::size_t(j)];
            if (shift) d -= shift[k];
            const scalar sumR = Ri + R[std::size_t(j)];
            const scalar r2 = d.squaredNorm();
            const bool touching = r2 < sumR * sumR;
            pair[found] = k;
            first[found] = int(i);
            second[found] = j;
            separation[found] = d;
            distance2[found] = r2;
            if (markContacts) contactOf[k] = touching ? int(found) : -1;
            if (deltaT) // a select, not a branch: the test is unpredictable in a dense bed
            {
                const scalar keep = touching ? scalar(1) : scalar(0);
                deltaT[k] *= keep;
            }
            found += touching ? 1 : 0;
        }
    }
    return found - out;
}

// The particle-particle contacts [begin, end) of pass 1; `deliver(q, forceOnI, torqueOnI,
// torqueOnJ)` hands each result back in contact order.
template<class Model, class Deliver>
PACKFOAM_INLINE void contactBatches(const Model& model, const typename Model::Table& coeffs, const ParticleCloud& c,
                                    NeighbourList& list, PairResults& s, scalar* inverseSpin, bool lazySpin,
                                    std::size_t begin, std::size_t end, scalar dt, bool history,
                                    ContactStatistics& stats, Deliver&& deliver)
{
    using L = LaneRows<typename Model::Coefficients>;
    constexpr int lanes = contactLanes;
    const scalar* R = c.radius().data();
    const vector* U = c.U().data();
    const std::vector<vector>& omegas = c.omega();
    const vector* omega = omegas.data();
    const scalar* inertia = c.inertia().data();
    const std::int32_t* type = c.typeId().data();
    const int* first = s.first.data();
    const int* second = s.second.data();
    const int* pairs = s.pair.data();
    const vector* separation = s.separation.data();
    const scalar* distance2 = s.distance2.data();
    vector* deltaTs = history ? list.deltaT().data() : nullptr;
    L rows;
    auto& in = rows.in;
    alignas(64) scalar r2[lanes];
    for (std::size_t b = begin; b < end; b += lanes)
    {
        const int used = int(std::min<std::size_t>(lanes, end - b));
        for (int l = 0; l < lanes; ++l)
        {
            const std::size_t q = b + std::size_t(l < used ? l : 0); // idle lanes repeat lane 0
            const std::size_t i = std::size_t(first[q]), j = std::size_t(second[q]);
            rows.put(L::nx, l, separation[q]); // made a unit vector below
            r2[l] = distance2[q];
            in[L::Ri][l] = R[i]; in[L::Rj][l] = R[j];
            rows.put(L::vx, l, U[i] - U[j]);
            rows.put(L::wix, l, omega[i]);
            rows.put(L::wjx, l, omega[j]);
            in[L::Ii][l] = inertia[i]; in[L::Ij][l] = inertia[j];
            in[L::si][l] = !inverseSpin ? scalar(-1) : lazySpin ? spinOf(inverseSpin, omegas, i) : inverseSpin[i];
            in[L::sj][l] = !inverseSpin ? scalar(-1) : lazySpin ? spinOf(inverseSpin, omegas, j) : inverseSpin[j];
            rows.setCoefficients(l, coeffs.between(type[i], type[j]));
            rows.put(L::tx, l, deltaTs ? deltaTs[pairs[q]] : vector::Zero());
        }
        // The pair geometry (contact.H), vectorised as evaluateLanes is.
#pragma GCC ivdep
        for (int l = 0; l < lanes; ++l)
        {
            const scalar dist = std::sqrt(r2[l]);
            const scalar inverseDist = 1 / dist;
            const scalar Ri = in[L::Ri][l], Rj = in[L::Rj][l];
            const scalar sumR = Ri + Rj;
            in[L::nx][l] *= inverseDist;
            in[L::ny][l] *= inverseDist;
            in[L::nz][l] *= inverseDist;
            in[L::deltaN][l] = sumR - dist; // Eq 4
            const scalar leverI = (r2[l] + Ri * Ri - Rj * Rj) * (scalar(0.5) * inverseDist);
            in[L::leverI][l] = leverI;
            in[L::leverJ][l] = dist - leverI;
            in[L::effectiveRadius][l] = Ri * Rj / sumR;
        }
        evaluateLanes(model, rows, dt);
        for (int l = 0; l < used; ++l)
        {
            const std::size_t q = b + std::size_t(l);
            if (deltaTs) deltaTs[pairs[q]] = rows.result(L::ox, l);
            deliver(q, rows.result(L::fx, l), rows.result(L::tix, l), rows.result(L::tjx, l));
        }
        countLanes(rows, used, c, stats, [&](int l) { return std::size_t(first[b + std::size_t(l)]); });
        stats.contacts += used;
    }
}

} // namespace packFoam
