// The cohesion pass: the gap-activated Lennard-Jones force (lennardJonesGap.H) of every
// pair on the cohesion neighbour list (its own half list, rangeFactor = cutoff, built only
// when cohesion is on) and, behind the `walls` switch, of every wall face.
//
// Pairs in contact (r <= Ri + Rj) are on this list too (it is a superset of the contact
// list) but get no force here: Eq 9 is zero inside contact, so no contact is handled twice.
//
// How it runs (cohesionLanes.H has the kernel):
//   - Each pair's strength, 24 eps / sigma^2 (zero for a pair without cohesion), is computed
//     once per list build (CohesionWorkspace), so the pass itself reads one number per pair
//     and never looks at species, masses or the bond-number rule.
//   - A particle's listed pairs go through the force law `cohesionLanes` at a time: F/r from
//     r^2 (one division, no square root), the gap test (Ri + Rj < r < rc) a select, so the
//     loop vectorises; lanes outside the range give exactly zero.
//   - The per-pair sums of |F| (`magnitude`, one square root per pair) are computed only
//     when asked for: a function object's sample, never the dynamics.
//
// Order of summation (bitwise reproducibility, as in contactForces.H): a particle's cohesive
// force is
//   (its pairs as the higher index, one at a time in ascending order of the lower particle)
//   + (its pairs as the lower index that lie in the gap range, in ascending partner order,
//      compacted and summed in four interleaved partial sums: interleavedSum)
//   + (its walls, one at a time by face).
// A pair outside the gap range adds an exact zero to the first sum and takes no place in the
// second, so the result does not depend on which out-of-range pairs the list happens to hold
// (a restart's fresh list sums as the uninterrupted run's older one).
// Threads: thread t owns a contiguous range [b, e) of particles (shares of the listed pairs
// balanced by the threads' measured times, CohesionWorkspace::balance). It first gives each of
// its particles the pairs it has as the higher index with a lower particle before the range
// (i < b, ascending i: the reverse list), then runs its own particles in order, adding each
// pair to both ends when both are its own and to the lower end only when the partner is
// beyond e (the partner's thread adds it, at its start). So no thread writes another's
// particles, no barrier or per-pair scratch is needed, every particle sums in the order
// above, and any thread count gives the one-thread bits. The price: a pair across a range
// boundary is evaluated by both threads (CohesionWorkspace::boundaryPairs counts them).
// The result is a separate per-particle array (the stepper adds it to the contact forces in
// one operation, so any thread count gives identical bits).
#pragma once

#include "box.H"
#include "cohesionField.H"
#include "cohesionLanes.H"
#include "lennardJonesGap.H"
#include "neighbourList.H"
#include "particleCloud.H"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#ifdef PACKFOAM_OPENMP
#include <omp.h>
#endif

namespace packFoam
{

// What the pass derives from a list build and keeps until the next one: per listed pair its
// strength 24 eps / sigma^2 (Eq 9's prefactor of F/r, zero without cohesion) and its lower
// particle (the owner, for the reverse list). Strengths depend on the species, radii and
// masses of the two spheres and on |g| (bondNumber), all fixed between builds.
struct CohesionWorkspace
{
    // Per listed pair, padded with cohesionLaneCount entries (partner 0, strength 0) so that
    // the lanes of a particle's last batch load past its end without a bounds test.
    std::vector<scalar> strength;
    std::vector<int> partner; // the list's partners (padded copy)
    std::vector<int> owner;
    std::vector<scalar> packed; // x, y, z, R per particle (the pass's own copy, cohesionLanes.H)
    std::vector<scalar> accumulator; // Fx, Fy, Fz, -sum |F| per particle
    std::uint64_t stamp = 0; // NeighbourList::buildStamp() they were computed for
    scalar g = -1;           // and |g|
    long boundaryPairs = 0;  // pairs evaluated twice by the last threaded pass
    // The threads' shares of the listed pairs. A range's pairs with an earlier range are
    // evaluated on both sides, so equal shares of pairs are not equal work (and a thread may
    // share its core with another process): after each pass the shares move halfway towards
    // the ones that would have made the threads' times equal (pairs per second measured per
    // thread). The split changes no bit of the result.
    std::vector<double> share;
    double shareBefore(int t, int team)
    {
        if (int(share.size()) != team) share.assign(std::size_t(team), 1.0 / team);
        double s = 0;
        for (int k = 0; k < t; ++k) s += share[std::size_t(k)];
        return s;
    }
    void balance(const std::vector<double>& pairs, const std::vector<double>& seconds)
    {
        if (share.size() != pairs.size()) return;
        std::vector<double> rate(pairs.size());
        double sum = 0;
        for (std::size_t t = 0; t < pairs.size(); ++t)
        {
            if (!(seconds[t] > 0) || !(pairs[t] > 0)) return; // nothing measured: keep the shares
            rate[t] = pairs[t] / seconds[t];
            sum += rate[t];
        }
        for (std::size_t t = 0; t < share.size(); ++t)
            share[t] = std::clamp(0.5 * (share[t] + rate[t] / sum), 0.05 / double(share.size()), 1.0);
        double total = 0;
        for (double x : share) total += x;
        for (double& x : share) x /= total;
    }
    int maxPairs = 0;        // the most pairs one particle holds as the lower index
};

namespace detail
{

inline void updateCohesionStrengths(const CohesionTable& table, const ParticleCloud& c, const NeighbourList& list,
                                    scalar g, CohesionWorkspace& ws)
{
    if (ws.stamp == list.buildStamp() && ws.stamp != 0 && ws.g == g && ws.owner.size() == list.nPairs()) return;
    const std::size_t n = c.size();
    const std::size_t m = list.nPairs();
    ws.strength.assign(m + cohesionLaneCount, 0);
    ws.partner.assign(m + cohesionLaneCount, 0);
    ws.owner.resize(m);
    const scalar sF = LennardJonesGap::sigmaFactor();
    for (std::size_t i = 0; i < n; ++i)
        for (int kk = list.offset()[i]; kk < list.offset()[i + 1]; ++kk)
        {
            const std::size_t k = std::size_t(kk);
            const std::size_t j = std::size_t(list.partner()[k]);
            ws.owner[k] = int(i);
            ws.partner[k] = int(j);
            const CohesionCoefficients& cc = table.between(c.typeId()[i], c.typeId()[j]);
            if (!cc.active())
            {
                ws.strength[k] = 0;
                continue;
            }
            const scalar sumR = c.radius()[i] + c.radius()[j];
            const scalar eps = LennardJonesGap::epsilonOf(cc, sumR, std::min(c.mass()[i], c.mass()[j]), g);
            const scalar sigma2 = sF * sF * sumR * sumR;
            ws.strength[k] = 24 * eps / sigma2;
        }
    ws.maxPairs = 0;
    for (std::size_t i = 0; i < n; ++i) ws.maxPairs = std::max(ws.maxPairs, list.offset()[i + 1] - list.offset()[i]);
    ws.stamp = list.buildStamp();
    ws.g = g;
}

// The attraction of the walls on particle p, added to f (and mag) in ascending face order.
inline void addWallCohesion(const LennardJonesGap& lj, const CohesionTable& table, const ParticleCloud& c,
                            const Box& box, scalar g, std::size_t p, vector& f, scalar& mag, CohesionStatistics& st)
{
    const CohesionCoefficients& cc = table.withWall(c.typeId()[p]);
    if (!cc.active()) return;
    const vector& x = c.position()[p];
    const scalar R = c.radius()[p];
    const scalar sumR = 2 * R;
    const scalar eps = LennardJonesGap::epsilonOf(cc, sumR, c.mass()[p], g);
    for (int face = 0; face < 6; ++face)
    {
        if (!box.isWall(face)) continue;
        const int axis = face / 2;
        const bool minSide = (face % 2) == 0;
        const scalar h = minSide ? x[axis] - box.min()[axis] : box.max()[axis] - x[axis];
        const scalar r = h + R; // equal-sphere image (lennardJonesGap.H)
        const scalar F = lj.force(r, sumR, eps);
        if (F == 0) continue;
        f[axis] += minSide ? F : -F; // n points from the wall into the box
        mag += std::abs(F);
        ++st.activeWalls;
        st.maxForce = std::max(st.maxForce, std::abs(F));
    }
}

// Particles [begin, end) of one thread (the file comment): first the pairs they have as the
// higher index with an owner below `begin`, then their own pairs, then their walls.
template<bool Periodic, bool Shifted, bool Magnitude>
void cohesionRange(const LennardJonesGap& lj, const CohesionTable& table, const ParticleCloud& c,
                   const NeighbourList& list, CohesionWorkspace& ws, const Box& box, scalar g, std::size_t begin,
                   std::size_t end, CohesionField& field, CohesionStatistics& st, long& boundary)
{
    const CohesionLaw law(lj);
    const vector* x = c.position().data();
    const scalar* R = c.radius().data();
    const int* offset = list.offset().data();
    const vector* shift = Periodic ? list.shift().data() : nullptr;
    const scalar* strength = ws.strength.data();
    const int* lanePartner = ws.partner.data();
    // The pass's accumulators, 4 per particle (cohesionLanes.H).
    scalar* A = ws.accumulator.data();
    scalar maxF2 = 0;
    long active = 0;

    // Pairs whose lower particle lies before this range, in ascending owner order.
    if (begin > 0)
    {
        const int* rOffset = list.reverseOffset().data();
        const int* rPair = list.reversePair().data();
        const int* owner = ws.owner.data();
#ifdef PACKFOAM_COHESION_AVX512
        std::vector<int> o;
        std::vector<scalar> C;
#endif
        for (std::size_t p = begin; p < end; ++p)
        {
#ifdef PACKFOAM_COHESION_AVX512
            if constexpr (!Periodic)
            {
                o.clear();
                C.clear();
                for (int q = rOffset[p]; q < rOffset[p + 1]; ++q)
                {
                    const std::size_t k = std::size_t(rPair[q]);
                    if (std::size_t(owner[k]) >= begin) break;
                    o.push_back(owner[k]);
                    C.push_back(strength[k]);
                }
                if (o.empty()) continue;
                const int count = int(o.size());
                boundary += count;
                o.resize(o.size() + 4, int(p));
                C.resize(C.size() + 4, 0);
                cohesionReverseOfAvx512<Shifted, Magnitude>(law, ws.packed.data(), p, o.data(), C.data(), count, A);
                continue;
            }
#endif
            for (int q = rOffset[p]; q < rOffset[p + 1]; ++q)
            {
                const std::size_t k = std::size_t(rPair[q]);
                const std::size_t i = std::size_t(owner[k]);
                if (i >= begin) break;
                ++boundary;
                const vector d = separationOf<Periodic>(x, shift, i, p, k);
                scalar on, force2, mag;
                const scalar FoverR = law.template forceOverDistance<Shifted, Magnitude>(
                    squaredLength(d.x(), d.y(), d.z()), R[i] + R[p], strength[k], on, force2, mag);
                A[4 * p] -= FoverR * d.x();
                A[4 * p + 1] -= FoverR * d.y();
                A[4 * p + 2] -= FoverR * d.z();
                if constexpr (Magnitude) A[4 * p + 3] -= mag;
            }
        }
    }

    CohesionLanes lanes;
    for (int l = 0; l < cohesionLaneCount; ++l) lanes.maxForce2[l] = lanes.activeCount[l] = 0;
    // The forces of i's pairs in the gap range, compacted in ascending partner order.
    CohesionCompacted own(std::size_t(ws.maxPairs));
    const CohesionInputs in{x, R, ws.packed.data(), lanePartner, shift, strength};
    for (std::size_t i = begin; i < end; ++i)
    {
        const int k0 = offset[i], k1 = offset[i + 1];
        if (k0 == k1) continue;
        const int nActive = cohesionPairsOf<Periodic, Shifted, Magnitude>(law, in, i, k0, k1, end, A, lanes, own);
        A[4 * i] += interleavedSum(own.fx.data(), nActive);
        A[4 * i + 1] += interleavedSum(own.fy.data(), nActive);
        A[4 * i + 2] += interleavedSum(own.fz.data(), nActive);
        if constexpr (Magnitude) A[4 * i + 3] -= interleavedSum(own.magnitude.data(), nActive);
    }
    // Out of the accumulators (-(-s) = s exactly), then the walls.
    vector* F = field.force.data();
    scalar* M = Magnitude ? field.magnitude.data() : nullptr;
    for (std::size_t p = begin; p < end; ++p)
    {
        F[p] = vector(A[4 * p], A[4 * p + 1], A[4 * p + 2]);
        if constexpr (Magnitude) M[p] = -A[4 * p + 3];
    }
    for (int l = 0; l < cohesionLaneCount; ++l)
    {
        active += long(lanes.activeCount[l]);
        maxF2 = std::max(maxF2, lanes.maxForce2[l]);
    }

    if (lj.walls)
    {
        scalar unused = 0;
        for (std::size_t p = begin; p < end; ++p)
            addWallCohesion(lj, table, c, box, g, p, F[p], Magnitude ? M[p] : unused, st);
    }
    st.activePairs += active;
    st.maxForce = std::max(st.maxForce, std::sqrt(maxF2));
}

template<bool Periodic, bool Shifted, bool Magnitude>
CohesionStatistics cohesionPass(const LennardJonesGap& lj, const CohesionTable& table, const ParticleCloud& c,
                                const NeighbourList& list, CohesionWorkspace& ws, const Box& box, scalar g,
                                int nThreads, CohesionField& field)
{
    const std::size_t n = c.size();
    CohesionStatistics s;
    long boundary = 0;
    packPositions(c.position(), c.radius(), ws.packed);
    ws.accumulator.assign(4 * n, 0);
    if (nThreads <= 1)
    {
        cohesionRange<Periodic, Shifted, Magnitude>(lj, table, c, list, ws, box, g, 0, n, field, s, boundary);
        ws.boundaryPairs = 0;
        return s;
    }
    std::vector<CohesionStatistics> perThread(static_cast<std::size_t>(nThreads));
    std::vector<long> boundaryPerThread(static_cast<std::size_t>(nThreads), 0);
    std::vector<double> pairs(static_cast<std::size_t>(nThreads), 0), seconds(static_cast<std::size_t>(nThreads), 0);
#pragma omp parallel num_threads(nThreads)
    {
#ifdef PACKFOAM_OPENMP
        const int tid = omp_get_thread_num();
        const int team = omp_get_num_threads();
#else
        const int tid = 0;
        const int team = 1;
#endif
        // Shares of the listed pairs (the particles at the top of a pile have fewer pairs),
        // balanced by the last pass's times (see below).
        const std::size_t m = list.nPairs();
        const auto splitAt = [&](int t) {
            if (t == team) return n;
            const int target = int(double(m) * ws.shareBefore(t, team));
            const auto& o = list.offset();
            return std::size_t(std::lower_bound(o.begin(), o.begin() + long(n), target) - o.begin());
        };
        // Counted on this thread's stack, stored once (false sharing: contactForces.H).
        CohesionStatistics local;
        long localBoundary = 0;
        const std::size_t b = splitAt(tid), e = splitAt(tid + 1);
#ifdef PACKFOAM_OPENMP
        const double t0 = omp_get_wtime();
#endif
        cohesionRange<Periodic, Shifted, Magnitude>(lj, table, c, list, ws, box, g, b, e, field, local, localBoundary);
#ifdef PACKFOAM_OPENMP
        seconds[std::size_t(tid)] = omp_get_wtime() - t0;
#endif
        pairs[std::size_t(tid)] = double(list.offset()[e] - list.offset()[b]);
        perThread[std::size_t(tid)] = local;
        boundaryPerThread[std::size_t(tid)] = localBoundary;
    }
    ws.balance(pairs, seconds);
    for (std::size_t t = 0; t < perThread.size(); ++t)
    {
        s.activePairs += perThread[t].activePairs;
        s.activeWalls += perThread[t].activeWalls;
        s.maxForce = std::max(s.maxForce, perThread[t].maxForce);
        boundary += boundaryPerThread[t];
    }
    ws.boundaryPairs = boundary;
    return s;
}

} // namespace detail

// Fills field.force (overwritten) for the current positions, and field.magnitude when
// `magnitude` is set (otherwise it is left empty).
inline CohesionStatistics computeCohesionForces(const LennardJonesGap& lj, const CohesionTable& table,
                                                const ParticleCloud& c, const NeighbourList& list, const Box& box,
                                                const vector& gravity, int nThreads, CohesionField& field,
                                                CohesionWorkspace& ws, bool magnitude)
{
    const std::size_t n = c.size();
    const scalar g = gravity.norm();
    detail::updateCohesionStrengths(table, c, list, g, ws);
    field.force.assign(n, vector::Zero());
    if (magnitude) field.magnitude.assign(n, 0);
    else field.magnitude.clear();
    const bool periodic = list.hasShift();
    const bool shifted = lj.cutoffTreatment == LennardJonesGap::CutoffTreatment::shiftedForce;
    // One instantiation per (periodic, shifted, magnitude): the pass pays only for what the
    // scene uses.
    auto run = [&](auto P, auto S, auto Mg) {
        return detail::cohesionPass<decltype(P)::value, decltype(S)::value, decltype(Mg)::value>(
            lj, table, c, list, ws, box, g, nThreads, field);
    };
    using T = std::true_type;
    using F = std::false_type;
    if (periodic)
    {
        if (shifted) return magnitude ? run(T(), T(), T()) : run(T(), T(), F());
        return magnitude ? run(T(), F(), T()) : run(T(), F(), F());
    }
    if (shifted) return magnitude ? run(F(), T(), T()) : run(F(), T(), F());
    return magnitude ? run(F(), F(), T()) : run(F(), F(), F());
}

// The same with the magnitudes and a workspace of its own (tests, after-the-fact use).
inline CohesionStatistics computeCohesionForces(const LennardJonesGap& lj, const CohesionTable& table,
                                                const ParticleCloud& c, const NeighbourList& list, const Box& box,
                                                const vector& gravity, int nThreads, CohesionField& field)
{
    CohesionWorkspace ws;
    return computeCohesionForces(lj, table, c, list, box, gravity, nThreads, field, ws, true);
}

// The cohesion field of a state evaluated from scratch (after the fact: packFoam -postProcess):
// its own cohesion list (skin 0.01 x the smallest radius), one thread.
inline void evaluateCohesionField(const LennardJonesGap& lj, const CohesionTable& table, const ParticleCloud& c,
                                  const Box& box, const vector& gravity, CohesionField& field)
{
    NeighbourList pairs(0.01 * smallestRadius(c), lj.cutoff, false);
    pairs.build(c, box);
    computeCohesionForces(lj, table, c, pairs, box, gravity, 1, field);
}

} // namespace packFoam
