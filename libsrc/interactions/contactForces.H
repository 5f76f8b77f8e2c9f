// The contact pass of a time step: gravity, every listed particle pair in contact, and
// every particle-wall contact, through one ContactModel. Written once, instantiated per
// model combination (withContactModel.H picks it at start-up). The driver: the pair search
// and its batches are pairContacts.H, the walls wallContactPass.H, the lane rows laneRows.H;
// this is the header to include.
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
#include "contactModel.H"
#include "contactStatistics.H"
#include "laneRows.H"
#include "neighbourList.H"
#include "pairContacts.H"
#include "particleCloud.H"
#include "wallContactPass.H"
#include "wallContacts.H"

#include <algorithm>
#include <cstdint>
#include <vector>

#ifdef PACKFOAM_OPENMP
#include <omp.h>
#endif

namespace packFoam
{

// The threaded pass sums per particle in the serial order (pairs as the higher index, as the
// lower, then walls by face): see the file comment.
// Forces and torques on every particle (overwritten), history updated.
template<class Model>
ContactStatistics computeContactForces(const Model& model, const typename Model::Table& coeffs,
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
