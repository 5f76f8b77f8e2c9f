// The cohesion pass: the gap-activated Lennard-Jones force (lennardJonesGap.H) of every
// pair on the cohesion neighbour list (its own list, rangeFactor = cutoff, built only when
// cohesion is on) and, behind the `walls` switch, of every wall face.
//
// Pairs in contact (r <= Ri + Rj) are on this list too (it is a superset of the contact
// list) but get no force here: Eq 9 is zero inside contact, so no contact is handled twice.
//
// Order of summation (bitwise reproducibility, as in contactForces.H): each particle's
// cohesive force starts at zero and receives its pairs as the higher index (ascending
// partner), then as the lower index (ascending partner), then its walls (ascending face).
// The serial path sums in place; the threaded path stores each pair's force and sums per
// particle in that same order. The result is a separate per-particle array (the stepper
// adds it to the contact forces in one operation, so any thread count gives identical bits).
#pragma once

#include "box.H"
#include "cohesionField.H"
#include "lennardJonesGap.H"
#include "neighbourList.H"
#include "particleCloud.H"

#include <algorithm>
#include <cmath>
#include <vector>

#ifdef PACKFOAM_OPENMP
#include <omp.h>
#endif

namespace packFoam
{

namespace detail
{

// The force on i of pair k (zero outside the gap range).
inline vector cohesionPairForce(const LennardJonesGap& lj, const CohesionTable& table, const ParticleCloud& c,
                                const NeighbourList& list, std::size_t i, std::size_t k, scalar g)
{
    const std::size_t j = std::size_t(list.partner()[k]);
    vector d = c.position()[i] - c.position()[j];
    if (list.hasShift()) d -= list.shift()[k];
    const scalar sumR = c.radius()[i] + c.radius()[j];
    const scalar r2 = d.squaredNorm();
    const scalar rc = lj.cutoff * sumR;
    if (r2 <= sumR * sumR || r2 >= rc * rc) return vector::Zero();
    const CohesionCoefficients& cc = table.between(c.typeId()[i], c.typeId()[j]);
    if (!cc.active()) return vector::Zero();
    const scalar eps = LennardJonesGap::epsilonOf(cc, sumR, std::min(c.mass()[i], c.mass()[j]), g);
    return lj.forceOverDistance(r2, sumR, eps) * d; // F(r)/r d: no square root
}

} // namespace detail

// Fills field.force / field.magnitude (overwritten) for the current positions.
inline CohesionStatistics computeCohesionForces(const LennardJonesGap& lj, const CohesionTable& table,
                                                const ParticleCloud& c, const NeighbourList& list, const Box& box,
                                                const vector& gravity, int nThreads, CohesionField& field)
{
    const std::size_t n = c.size();
    const scalar g = gravity.norm();
    field.force.assign(n, vector::Zero());
    field.magnitude.assign(n, 0);
    CohesionStatistics s;

    auto walls = [&](std::size_t p, vector& f, scalar& mag, CohesionStatistics& st) {
        if (!lj.walls) return;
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
    };

    if (nThreads <= 1)
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            for (int kk = list.offset()[i]; kk < list.offset()[i + 1]; ++kk)
            {
                const std::size_t k = std::size_t(kk);
                const vector F = detail::cohesionPairForce(lj, table, c, list, i, k, g);
                if (F.isZero(0)) continue;
                const std::size_t j = std::size_t(list.partner()[k]);
                const scalar m = F.norm();
                field.force[i] += F;
                field.force[j] -= F;
                field.magnitude[i] += m;
                field.magnitude[j] += m;
                ++s.activePairs;
                s.maxForce = std::max(s.maxForce, m);
            }
        }
        for (std::size_t p = 0; p < n; ++p) walls(p, field.force[p], field.magnitude[p], s);
        return s;
    }

    const std::size_t m = list.nPairs();
    field.pairForce.resize(m);
    field.pairMagnitude.resize(m);
    long active = 0, activeWalls = 0;
    std::vector<scalar> maxPerThread(std::size_t(std::max(1, nThreads)), 0);
#pragma omp parallel num_threads(nThreads) reduction(+ : active, activeWalls)
    {
#ifdef PACKFOAM_OPENMP
        const int tid = omp_get_thread_num();
#else
        const int tid = 0;
#endif
        scalar& localMax = maxPerThread[std::size_t(tid)];
#pragma omp for schedule(dynamic, 128)
        for (std::size_t i = 0; i < n; ++i)
        {
            for (int kk = list.offset()[i]; kk < list.offset()[i + 1]; ++kk)
            {
                const std::size_t k = std::size_t(kk);
                const vector F = detail::cohesionPairForce(lj, table, c, list, i, k, g);
                field.pairForce[k] = F;
                const scalar mag = F.norm();
                field.pairMagnitude[k] = mag;
                if (mag > 0)
                {
                    ++active;
                    localMax = std::max(localMax, mag);
                }
            }
        }
#pragma omp for schedule(static)
        for (std::size_t p = 0; p < n; ++p)
        {
            vector f = vector::Zero();
            scalar mag = 0;
            for (int q = list.reverseOffset()[p]; q < list.reverseOffset()[p + 1]; ++q)
            {
                const std::size_t k = std::size_t(list.reversePair()[std::size_t(q)]);
                if (field.pairMagnitude[k] == 0) continue;
                f -= field.pairForce[k];
                mag += field.pairMagnitude[k];
            }
            for (int kk = list.offset()[p]; kk < list.offset()[p + 1]; ++kk)
            {
                if (field.pairMagnitude[std::size_t(kk)] == 0) continue;
                f += field.pairForce[std::size_t(kk)];
                mag += field.pairMagnitude[std::size_t(kk)];
            }
            CohesionStatistics w;
            walls(p, f, mag, w);
            activeWalls += w.activeWalls;
            localMax = std::max(localMax, w.maxForce);
            field.force[p] = f;
            field.magnitude[p] = mag;
        }
    }
    s.activePairs = active;
    s.activeWalls = activeWalls;
    for (scalar x : maxPerThread) s.maxForce = std::max(s.maxForce, x);
    return s;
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
