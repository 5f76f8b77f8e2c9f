// The contact pass of a time step: gravity, every listed particle pair in contact, and
// every particle-wall contact, through one ContactModel. Written once, instantiated per
// model combination (the solver's dispatch picks it at start-up).
//
// Order of summation (bitwise reproducibility): each particle's force starts at m g, then
// receives its pairs as the higher index (ascending partner), then its pairs as the lower
// index (ascending partner), then its walls (ascending face). The serial path sums in
// place; the threaded path stores each pair's result and sums per particle in that same
// order, so results are identical for every thread count, and a restart (fresh list, same
// sorted partners) sums as the uninterrupted run did.
// A pair whose overlap has ended loses its tangential history (Eq 6 integrates over one
// contact only).
#pragma once

#include "box.H"
#include "coefficientTable.H"
#include "contactModel.H"
#include "contactStatistics.H"
#include "neighbourList.H"
#include "particleCloud.H"
#include "wallContacts.H"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#ifdef PACKFOAM_OPENMP
#include <omp.h>
#endif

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

// ---- Pass 2: contacts evaluated `lanes` at a time ----------------------------------------
// A batch's inputs are gathered into lane rows (a scalar loop; unrolling it was measured 2x
// slower), then the contact model runs over the lanes in one loop that the compiler vectorises
// (the sub-models are branch-free, see mindlinDeresiewicz.H). A lane's result is bitwise that
// of the contact evaluated alone (IEEE square roots and divisions, no contraction), so results
// do not depend on the batching.
constexpr int contactLanes = 8;

struct LaneRows
{
    // Inputs: the contact geometry of contact.H, the pair's coefficients, the history.
    enum { nx, ny, nz, deltaN, Ri, Rj, leverI, leverJ, effectiveRadius, vx, vy, vz, wix, wiy, wiz, wjx, wjy, wjz,
           Ii, Ij, si, sj, E, gammaN, mu, deltaMaxFactor, rolling, tx, ty, tz, nIn };
    // Outputs: force and torques, the new history, overlap / R, sliding (1) or not (0).
    enum { fx, fy, fz, tix, tiy, tiz, tjx, tjy, tjz, ox, oy, oz, ratio, slides, nOut };
    alignas(64) scalar in[nIn][contactLanes];
    alignas(64) scalar out[nOut][contactLanes];

    // A 3-vector in rows row, row + 1, row + 2 (x, y, z: consecutive above). Set component by
    // component: a whole-vector copy inside evaluateLanes is an aggregate copy, which stops GCC
    // from vectorising the loop.
    PACKFOAM_INLINE void put(int row, int l, const vector& v)
    {
        in[row][l] = v.x();
        in[row + 1][l] = v.y();
        in[row + 2][l] = v.z();
    }
    PACKFOAM_INLINE void take(vector& v, int row, int l) const
    {
        v.x() = in[row][l];
        v.y() = in[row + 1][l];
        v.z() = in[row + 2][l];
    }
    PACKFOAM_INLINE void give(int row, int l, const vector& v)
    {
        out[row][l] = v.x();
        out[row + 1][l] = v.y();
        out[row + 2][l] = v.z();
    }
    vector result(int row, int l) const { return vector(out[row][l], out[row + 1][l], out[row + 2][l]); }

    void setCoefficients(int l, const PairCoefficients& pc)
    {
        in[E][l] = pc.E;
        in[gammaN][l] = pc.gammaN;
        in[mu][l] = pc.mu;
        in[deltaMaxFactor][l] = pc.deltaMaxFactor;
        in[rolling][l] = pc.rolling;
    }
};

// The contact model on every lane. GCC vectorises this loop (8 lanes of AVX-512, or 2 x 4 of
// AVX2) with `-fno-math-errno` and EIGEN_UNALIGNED_VECTORIZE=0 (CMakeLists.txt). Not `omp
// simd`: it turns the Eigen locals into per-lane arrays that have no vector type.
template<class Model>
PACKFOAM_INLINE void evaluateLanes(const Model& model, LaneRows& rows, scalar dt)
{
    using L = LaneRows;
    auto& in = rows.in;
    auto& out = rows.out;
#pragma GCC ivdep
    for (int l = 0; l < contactLanes; ++l)
    {
        ContactGeometry g;
        rows.take(g.n, L::nx, l);
        g.deltaN = in[L::deltaN][l];
        g.Ri = in[L::Ri][l];
        g.Rj = in[L::Rj][l];
        g.leverI = in[L::leverI][l];
        g.leverJ = in[L::leverJ][l];
        g.effectiveRadius = in[L::effectiveRadius][l];
        rows.take(g.vij, L::vx, l);
        rows.take(g.omegaI, L::wix, l);
        rows.take(g.omegaJ, L::wjx, l);
        g.inertiaI = in[L::Ii][l];
        g.inertiaJ = in[L::Ij][l];
        g.inverseSpinI = in[L::si][l];
        g.inverseSpinJ = in[L::sj][l];
        PairCoefficients pc;
        pc.E = in[L::E][l];
        pc.gammaN = in[L::gammaN][l];
        pc.mu = in[L::mu][l];
        pc.deltaMaxFactor = in[L::deltaMaxFactor][l];
        pc.rolling = in[L::rolling][l];
        vector deltaT;
        rows.take(deltaT, L::tx, l);
        const ContactResult r = model.compute(pc, g, dt, deltaT);
        rows.give(L::ox, l, deltaT);
        rows.give(L::fx, l, r.forceOnI);
        rows.give(L::tix, l, r.torqueOnI);
        rows.give(L::tjx, l, r.torqueOnJ);
        // overlap over the smaller radius (a wall, Rj = 0: over Ri)
        const scalar smaller = g.Rj > 0 && g.Rj < g.Ri ? g.Rj : g.Ri;
        out[L::ratio][l] = g.deltaN / smaller;
        out[L::slides][l] = r.sliding ? 1 : 0;
    }
}

// Statistics of the used lanes; `particleOf(l)` is the particle to name for the largest overlap.
template<class ParticleOf>
PACKFOAM_INLINE void countLanes(const LaneRows& rows, int used, const ParticleCloud& c, ContactStatistics& stats,
                                ParticleOf&& particleOf)
{
    for (int l = 0; l < used; ++l)
    {
        stats.sliding += rows.out[LaneRows::slides][l] > 0 ? 1 : 0;
        if (rows.out[LaneRows::ratio][l] > stats.maxOverlapRatio)
        {
            stats.maxOverlapRatio = rows.out[LaneRows::ratio][l];
            stats.maxOverlapParticle = c.origId()[particleOf(l)];
        }
    }
}

// The particle-particle contacts [begin, end) of pass 1; `deliver(q, forceOnI, torqueOnI,
// torqueOnJ)` hands each result back in contact order.
template<class Model, class Deliver>
PACKFOAM_INLINE void contactBatches(const Model& model, const CoefficientTable& coeffs, const ParticleCloud& c,
                                    NeighbourList& list, PairResults& s, scalar* inverseSpin, bool lazySpin,
                                    std::size_t begin, std::size_t end, scalar dt, bool history,
                                    ContactStatistics& stats, Deliver&& deliver)
{
    using L = LaneRows;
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
    LaneRows rows;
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
PACKFOAM_INLINE void wallBatches(const Model& model, const CoefficientTable& coeffs, const ParticleCloud& c,
                                 WallContacts& walls, const Box& box, PairResults& s, scalar* inverseSpin,
                                 bool lazySpin, std::size_t begin, std::size_t end, scalar dt,
                                 ContactStatistics& stats, Deliver&& deliver)
{
    using L = LaneRows;
    constexpr int lanes = contactLanes;
    const auto& x = c.position();
    const auto& R = c.radius();
    const auto& U = c.U();
    const auto& omega = c.omega();
    LaneRows rows;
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

// Forces and torques on every particle (overwritten), history updated.
template<class Model>
ContactStatistics computeContactForces(const Model& model, const CoefficientTable& coeffs,
                                       ParticleCloud& c, NeighbourList& list, WallContacts& walls,
                                       const Box& box, const vector& gravity, scalar dt, int nThreads,
                                       PairResults& scratch)
{
    const std::size_t n = c.size();
    const std::size_t m = list.nPairs();
    auto& F = c.force();
    auto& T = c.torque();
    ContactStatistics s;
    const bool history = !list.deltaT().empty();
    walls.resize(n);
    scalar* inverseSpin = nullptr;
    if constexpr (Model::usesInverseSpin)
    {
        if (nThreads > 1) scratch.inverseSpin.resize(n); // filled inside the parallel region
        inverseSpin = scratch.inverseSpin.data();
    }
    scratch.pair.resize(m + 1);
    scratch.first.resize(m + 1);
    scratch.second.resize(m + 1);
    scratch.separation.resize(m + 1);
    scratch.distance2.resize(m + 1);
    const std::size_t wallSlots = walls.wallFaces().size() * n + 1;
    scratch.wallParticle.resize(wallSlots);
    scratch.wallFace.resize(wallSlots);
    scratch.wallTouch.resize(n);

    if (nThreads <= 1)
    {
        for (std::size_t p = 0; p < n; ++p)
        {
            F[p] = c.mass()[p] * gravity;
            T[p] = vector::Zero();
        }
        const std::size_t found = findContacts(c, list, 0, n, 0, history, false, scratch);
        const std::size_t foundWalls = findWallContacts(c, walls, box, 0, n, 0, scratch);
        bool lazySpin = false;
        if constexpr (Model::usesInverseSpin)
        {
            // Dense (most particles touch): all at once, in one vectorised loop; dilute: each
            // particle's at its first contact (-1: not yet). The same bits either way.
            lazySpin = 2 * (found + foundWalls) < n;
            if (!lazySpin) computeInverseSpin(c, scratch.inverseSpin);
            else scratch.inverseSpin.assign(n, scalar(-1));
            inverseSpin = scratch.inverseSpin.data();
        }
        contactBatches(model, coeffs, c, list, scratch, inverseSpin, lazySpin, 0, found, dt, history, s,
                       [&](std::size_t q, const vector& f, const vector& tI, const vector& tJ) {
                           const std::size_t i = std::size_t(scratch.first[q]), j = std::size_t(scratch.second[q]);
                           F[i] += f;
                           F[j] -= f;
                           T[i] += tI;
                           T[j] += tJ;
                       });
        wallBatches(model, coeffs, c, walls, box, scratch, inverseSpin, lazySpin, 0, foundWalls, dt, s,
                    [&](std::size_t w, const vector& f, const vector& t) {
                        const std::size_t p = std::size_t(scratch.wallParticle[w]);
                        F[p] += f;
                        T[p] += t;
                    });
        return s;
    }

    // Threaded: thread t takes the particles whose listed pairs are the t-th of T equal shares
    // (from offset[its first particle] on), finds and evaluates its contacts and wall contacts
    // into its stretch of the scratch arrays, then (after a barrier) every particle sums its
    // contacts in the serial order: pairs as the higher index, as the lower, then walls by face.
    scratch.contactOf.resize(m + 1);
    scratch.force.resize(m + 1);
    scratch.torqueI.resize(m + 1);
    scratch.torqueJ.resize(m + 1);
    scratch.wallForce.resize(wallSlots);
    scratch.wallTorque.resize(wallSlots);
    scratch.wallFirst.resize(n);
    scratch.wallCount.resize(n);
    std::vector<ContactStatistics> perThread(std::size_t(std::max(1, nThreads)));
    const std::size_t nFaces = walls.wallFaces().size();
#pragma omp parallel num_threads(nThreads)
    {
#ifdef PACKFOAM_OPENMP
        const int tid = omp_get_thread_num();
        const int team = omp_get_num_threads();
#else
        const int tid = 0;
        const int team = 1;
#endif
        // Counted on this thread's stack, stored once at the end: the threads' entries of
        // perThread share a cache line, and updating them per batch was measured to make two
        // threads slower than one (false sharing).
        ContactStatistics local;
        // Split by listed pairs, not by particles: after the spatial re-sort the particles at
        // the top of a pile (the end of the order) have fewer neighbours, and an equal split
        // by count left one thread waiting a fifth of the pass at the barrier (measured).
        const auto splitAt = [&](int t) {
            const int target = int(m * std::size_t(t) / std::size_t(team));
            const auto& o = list.offset();
            return t == team ? n : std::size_t(std::lower_bound(o.begin(), o.begin() + long(n), target) - o.begin());
        };
        const std::size_t begin = splitAt(tid);
        const std::size_t end = splitAt(tid + 1);
        if constexpr (Model::usesInverseSpin)
        {
            // Every particle's 1/|omega| before any contact reads it (the barrier of `omp for`).
            const auto& omega = c.omega();
#pragma omp for schedule(static)
            for (std::size_t p = 0; p < n; ++p) inverseSpin[p] = inverseSpinOf(omega[p]);
        }
        const std::size_t out = std::size_t(list.offset()[begin]);
        const std::size_t found = findContacts(c, list, begin, end, out, history, true, scratch);
        contactBatches(model, coeffs, c, list, scratch, inverseSpin, false, out, out + found, dt, history, local,
                       [&](std::size_t q, const vector& f, const vector& tI, const vector& tJ) {
                           scratch.force[q] = f;
                           scratch.torqueI[q] = tI;
                           scratch.torqueJ[q] = tJ;
                       });
        const std::size_t wallOut = nFaces * begin;
        const std::size_t foundWalls = findWallContacts(c, walls, box, begin, end, wallOut, scratch);
        wallBatches(model, coeffs, c, walls, box, scratch, inverseSpin, false, wallOut, wallOut + foundWalls, dt, local,
                    [&](std::size_t w, const vector& f, const vector& t) {
                        scratch.wallForce[w] = f;
                        scratch.wallTorque[w] = t;
                    });
        // p's wall contacts are [wallFirst[p], wallFirst[p] + wallCount[p]).
        {
            std::size_t w = wallOut;
            for (std::size_t p = begin; p < end; ++p)
            {
                scratch.wallFirst[p] = int(w);
                while (w < wallOut + foundWalls && std::size_t(scratch.wallParticle[w]) == p) ++w;
                scratch.wallCount[p] = std::uint8_t(std::size_t(w) - std::size_t(scratch.wallFirst[p]));
            }
        }
#pragma omp barrier
#pragma omp for schedule(static)
        for (std::size_t p = 0; p < n; ++p)
        {
            vector f = c.mass()[p] * gravity;
            vector t = vector::Zero();
            for (int r = list.reverseOffset()[p]; r < list.reverseOffset()[p + 1]; ++r)
            {
                const int q = scratch.contactOf[std::size_t(list.reversePair()[std::size_t(r)])];
                if (q < 0) continue;
                f -= scratch.force[std::size_t(q)];
                t += scratch.torqueJ[std::size_t(q)];
            }
            for (int k = list.offset()[p]; k < list.offset()[p + 1]; ++k)
            {
                const int q = scratch.contactOf[std::size_t(k)];
                if (q < 0) continue;
                f += scratch.force[std::size_t(q)];
                t += scratch.torqueI[std::size_t(q)];
            }
            for (int w = scratch.wallFirst[p]; w < scratch.wallFirst[p] + scratch.wallCount[p]; ++w)
            {
                f += scratch.wallForce[std::size_t(w)];
                t += scratch.wallTorque[std::size_t(w)];
            }
            F[p] = f;
            T[p] = t;
        }
        perThread[std::size_t(tid)] = local;
    }
    for (const auto& l : perThread)
    {
        s.contacts += l.contacts;
        s.wallContacts += l.wallContacts;
        s.sliding += l.sliding;
        if (l.maxOverlapRatio > s.maxOverlapRatio)
        {
            s.maxOverlapRatio = l.maxOverlapRatio;
            s.maxOverlapParticle = l.maxOverlapParticle;
        }
    }
    return s;
}

} // namespace packFoam
