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
#include "neighbourList.H"
#include "particleCloud.H"
#include "wallContacts.H"

#include <algorithm>
#include <cmath>
#include <vector>

#ifdef PACKFOAM_OPENMP
#include <omp.h>
#endif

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

inline void computeInverseSpin(const ParticleCloud& c, std::vector<scalar>& inverseSpin, int nThreads)
{
    const std::size_t n = c.size();
    inverseSpin.resize(n);
    const auto& omega = c.omega();
#pragma omp parallel for num_threads(nThreads) schedule(static) if (nThreads > 1)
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

// Pass 2: the forces of contacts [begin, end) of pass 1, `lanes` at a time. A batch's inputs
// are gathered into lane arrays (a scalar loop; unrolling it was measured 2x slower), the contact model runs over
// the lanes in one loop that the compiler vectorises (the sub-models are branch-free, see
// mindlinDeresiewicz.H), and `deliver(q, forceOnI, torqueOnI, torqueOnJ)` hands each result
// back in contact order. A lane's result is bitwise that of the contact evaluated alone
// (IEEE square roots and divisions, no contraction), so results do not depend on batching.
template<class Model, class Deliver>
PACKFOAM_INLINE void contactBatches(const Model& model, const CoefficientTable& coeffs, const ParticleCloud& c,
                                    NeighbourList& list, PairResults& s, scalar* inverseSpin, bool lazySpin,
                                    std::size_t begin, std::size_t end, scalar dt, bool history,
                                    ContactStatistics& stats, Deliver&& deliver)
{
    constexpr int lanes = 8;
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
    for (std::size_t b = begin; b < end; b += lanes)
    {
        const int used = int(std::min<std::size_t>(lanes, end - b));
        // The inputs, one row of `lanes` per quantity.
        enum { dx, dy, dz, r2, Ri, Rj, vx, vy, vz, wix, wiy, wiz, wjx, wjy, wjz, Ii, Ij, si, sj,
               E, gammaN, mu, deltaMaxFactor, rolling, tx, ty, tz, nIn };
        enum { fx, fy, fz, tix, tiy, tiz, tjx, tjy, tjz, ox, oy, oz, ratio, slides, nOut };
        alignas(64) scalar in[nIn][lanes];
        alignas(64) scalar out[nOut][lanes];
        for (int l = 0; l < lanes; ++l)
        {
            const std::size_t q = b + std::size_t(l < used ? l : 0); // idle lanes repeat lane 0
            const std::size_t i = std::size_t(first[q]), j = std::size_t(second[q]);
            const vector& d = separation[q];
            in[dx][l] = d.x(); in[dy][l] = d.y(); in[dz][l] = d.z();
            in[r2][l] = distance2[q];
            in[Ri][l] = R[i]; in[Rj][l] = R[j];
            in[vx][l] = U[i].x() - U[j].x(); in[vy][l] = U[i].y() - U[j].y(); in[vz][l] = U[i].z() - U[j].z();
            in[wix][l] = omega[i].x(); in[wiy][l] = omega[i].y(); in[wiz][l] = omega[i].z();
            in[wjx][l] = omega[j].x(); in[wjy][l] = omega[j].y(); in[wjz][l] = omega[j].z();
            in[Ii][l] = inertia[i]; in[Ij][l] = inertia[j];
            in[si][l] = !inverseSpin ? scalar(-1) : lazySpin ? spinOf(inverseSpin, omegas, i) : inverseSpin[i];
            in[sj][l] = !inverseSpin ? scalar(-1) : lazySpin ? spinOf(inverseSpin, omegas, j) : inverseSpin[j];
            const PairCoefficients& pc = coeffs.between(type[i], type[j]);
            in[E][l] = pc.E; in[gammaN][l] = pc.gammaN; in[mu][l] = pc.mu;
            in[deltaMaxFactor][l] = pc.deltaMaxFactor; in[rolling][l] = pc.rolling;
            const vector t = deltaTs ? deltaTs[pairs[q]] : vector::Zero();
            in[tx][l] = t.x(); in[ty][l] = t.y(); in[tz][l] = t.z();
        }
        // GCC vectorises this loop (8 lanes of AVX-512, or 2 x 4 of AVX2) with `-fno-math-errno` and
        // EIGEN_UNALIGNED_VECTORIZE=0 (CMakeLists.txt). Not `omp simd`: it turns the Eigen locals
        // into per-lane arrays that have no vector type. Members are set component by
        // component: a whole-vector copy is an aggregate copy, which also stops it.
#pragma GCC ivdep
        for (int l = 0; l < lanes; ++l)
        {
            const scalar dist = std::sqrt(in[r2][l]);
            const scalar inverseDist = 1 / dist;
            const scalar sumR = in[Ri][l] + in[Rj][l];
            ContactGeometry g;
            g.n.x() = in[dx][l] * inverseDist;
            g.n.y() = in[dy][l] * inverseDist;
            g.n.z() = in[dz][l] * inverseDist;
            g.deltaN = sumR - dist; // Eq 4
            g.Ri = in[Ri][l];
            g.Rj = in[Rj][l];
            g.leverI = (in[r2][l] + in[Ri][l] * in[Ri][l] - in[Rj][l] * in[Rj][l]) * (scalar(0.5) * inverseDist);
            g.leverJ = dist - g.leverI;
            g.effectiveRadius = in[Ri][l] * in[Rj][l] / sumR;
            g.vij.x() = in[vx][l];
            g.vij.y() = in[vy][l];
            g.vij.z() = in[vz][l];
            g.omegaI.x() = in[wix][l];
            g.omegaI.y() = in[wiy][l];
            g.omegaI.z() = in[wiz][l];
            g.omegaJ.x() = in[wjx][l];
            g.omegaJ.y() = in[wjy][l];
            g.omegaJ.z() = in[wjz][l];
            g.inertiaI = in[Ii][l];
            g.inertiaJ = in[Ij][l];
            g.inverseSpinI = in[si][l];
            g.inverseSpinJ = in[sj][l];
            PairCoefficients pc;
            pc.E = in[E][l];
            pc.gammaN = in[gammaN][l];
            pc.mu = in[mu][l];
            pc.deltaMaxFactor = in[deltaMaxFactor][l];
            pc.rolling = in[rolling][l];
            vector deltaT;
            deltaT.x() = in[tx][l];
            deltaT.y() = in[ty][l];
            deltaT.z() = in[tz][l];
            const ContactResult r = model.compute(pc, g, dt, deltaT);
            out[ox][l] = deltaT.x(); out[oy][l] = deltaT.y(); out[oz][l] = deltaT.z();
            out[fx][l] = r.forceOnI.x(); out[fy][l] = r.forceOnI.y(); out[fz][l] = r.forceOnI.z();
            out[tix][l] = r.torqueOnI.x(); out[tiy][l] = r.torqueOnI.y(); out[tiz][l] = r.torqueOnI.z();
            out[tjx][l] = r.torqueOnJ.x(); out[tjy][l] = r.torqueOnJ.y(); out[tjz][l] = r.torqueOnJ.z();
            out[ratio][l] = g.deltaN / (in[Ri][l] < in[Rj][l] ? in[Ri][l] : in[Rj][l]);
            out[slides][l] = r.sliding ? 1 : 0;
        }
        for (int l = 0; l < used; ++l)
        {
            const std::size_t q = b + std::size_t(l);
            if (deltaTs) deltaTs[pairs[q]] = vector(out[ox][l], out[oy][l], out[oz][l]);
            deliver(q, vector(out[fx][l], out[fy][l], out[fz][l]), vector(out[tix][l], out[tiy][l], out[tiz][l]),
                    vector(out[tjx][l], out[tjy][l], out[tjz][l]));
            stats.sliding += out[slides][l] > 0 ? 1 : 0;
            if (out[ratio][l] > stats.maxOverlapRatio)
            {
                stats.maxOverlapRatio = out[ratio][l];
                stats.maxOverlapParticle = c.origId()[std::size_t(first[q])];
            }
        }
        stats.contacts += used;
    }
}

template<class Model>
PACKFOAM_INLINE void wallContactsOf(const Model& model, const CoefficientTable& coeffs, ParticleCloud& c,
                                    WallContacts& walls, const Box& box, scalar* inverseSpin, std::size_t p,
                                    scalar dt, vector& F, vector& T, ContactStatistics& s)
{
    const vector& x = c.position()[p];
    const scalar R = c.radius()[p];
    for (const int f : walls.wallFaces())
    {
        const int axis = f / 2;
        const bool minSide = (f % 2) == 0;
        const scalar h = minSide ? x[axis] - box.min()[axis] : box.max()[axis] - x[axis];
        vector& deltaT = walls.deltaT(p, f);
        if (h >= R)
        {
            if (deltaT.x() != 0 || deltaT.y() != 0 || deltaT.z() != 0) deltaT = vector::Zero(); // read, write rarely
            continue;
        }
        ContactGeometry g;
        g.n = vector::Zero();
        g.n[axis] = minSide ? 1 : -1; // from the wall into the box
        g.deltaN = R - h;
        g.Ri = R;
        g.Rj = 0;
        g.leverI = h;
        g.leverJ = 0;
        g.effectiveRadius = R;
        g.vij = c.U()[p];
        g.omegaI = c.omega()[p];
        g.inertiaI = c.inertia()[p];
        if (inverseSpin) g.inverseSpinI = spinOf(inverseSpin, c.omega(), p);
        const ContactResult r = model.compute(coeffs.withWall(c.typeId()[p]), g, dt, deltaT);
        F += r.forceOnI;
        T += r.torqueOnI;
        ++s.wallContacts;
        if (r.sliding) ++s.sliding;
        if (g.deltaN / R > s.maxOverlapRatio)
        {
            s.maxOverlapRatio = g.deltaN / R;
            s.maxOverlapParticle = c.origId()[p];
        }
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

    if (nThreads <= 1)
    {
        for (std::size_t p = 0; p < n; ++p)
        {
            F[p] = c.mass()[p] * gravity;
            T[p] = vector::Zero();
        }
        const std::size_t found = findContacts(c, list, 0, n, 0, history, false, scratch);
        if constexpr (Model::usesInverseSpin)
        {
            // Dense (most particles touch): all at once, in one vectorised loop; dilute: each
            // particle's at its first contact (-1: not yet). The same bits either way.
            if (2 * found >= n) computeInverseSpin(c, scratch.inverseSpin, 1);
            else scratch.inverseSpin.assign(n, scalar(-1));
            inverseSpin = scratch.inverseSpin.data();
        }
        contactBatches(model, coeffs, c, list, scratch, inverseSpin, inverseSpin && 2 * found < n, 0, found, dt,
                       history, s,
                       [&](std::size_t q, const vector& f, const vector& tI, const vector& tJ) {
                           const std::size_t i = std::size_t(scratch.first[q]), j = std::size_t(scratch.second[q]);
                           F[i] += f;
                           F[j] -= f;
                           T[i] += tI;
                           T[j] += tJ;
                       });
        for (std::size_t p = 0; p < n; ++p) wallContactsOf(model, coeffs, c, walls, box, inverseSpin, p, dt, F[p], T[p], s);
        return s;
    }

    // Threaded: thread t takes the particles whose listed pairs are the t-th of T equal shares
    // (from offset[its first particle] on), finds and evaluates its contacts into that stretch
    // of the scratch arrays, then (after a barrier) every particle sums its contacts in the
    // serial order.
    scratch.contactOf.resize(m + 1);
    scratch.force.resize(m + 1);
    scratch.torqueI.resize(m + 1);
    scratch.torqueJ.resize(m + 1);
    std::vector<ContactStatistics> perThread(std::size_t(std::max(1, nThreads)));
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
            wallContactsOf(model, coeffs, c, walls, box, inverseSpin, p, dt, f, t, local);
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
