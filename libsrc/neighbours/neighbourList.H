// Verlet neighbour list with a skin: each pair (i, j) with |ri - rj| < rangeFactor (Ri + Rj)
// + skin is listed once, under the lower index i (a half list: Newton's third law applies
// each pair's force to both). Rebuilt only when some particle has moved more than half the
// skin since the last build (two particles each moving less than skin/2 cannot close a gap
// larger than the skin). Periodic sides by the minimum image, stored as a per-pair shift.
//
// Each particle's partners are sorted by index, so the order in which contact forces are
// summed does not depend on when the list was built: a restarted run sums exactly as an
// uninterrupted one (bitwise restart), and the parallel accumulation (reverse list below)
// reproduces the serial order (identical results for any thread count).
//
// Contact history (the tangential spring deltaT of Mindlin-Deresiewicz) lives in a slot per
// listed pair, and is carried across rebuilds and re-sorting by global id pairs
// (origId_i, origId_j); its sign is kept relative to the lower origId.
// Contact (rangeFactor 1) and cohesion (rangeFactor = cutoff) use separate lists.
#pragma once

#include "box.H"
#include "contactHistory.H"
#include "particleCloud.H"

#include <cstdint>
#include <vector>

namespace packFoam
{

class NeighbourList
{
public:
    NeighbourList(scalar skin, scalar rangeFactor = 1, bool keepHistory = true);

    // Build from the current positions (already wrapped into the box on periodic axes).
    void build(const ParticleCloud& cloud, const Box& box);
    // Some particle moved more than skin/2 since the last build (or never built).
    bool needsRebuild(const std::vector<vector>& positions) const;

    std::size_t nPairs() const { return partner_.size(); }
    scalar skin() const { return skin_; }
    scalar rangeFactor() const { return rangeFactor_; }
    long nBuilds() const { return nBuilds_; }
    // A number no other build in this process has had (0: never built): per-pair data
    // derived from the list (the cohesion strengths, cohesionForces.H) is keyed on it.
    std::uint64_t buildStamp() const { return buildStamp_; }

    // CSR: pairs of particle i are k in [offset[i], offset[i+1]), partner j = partner[k] > i.
    const std::vector<int>& offset() const { return offset_; }
    const std::vector<int>& partner() const { return partner_; }
    // ri - rj - shift[k] is the minimum-image separation (shift empty without periodic sides).
    const std::vector<vector>& shift() const { return shift_; }
    bool hasShift() const { return !shift_.empty(); }
    // Tangential history per pair (empty if keepHistory is false).
    std::vector<vector>& deltaT() { return deltaT_; }
    const std::vector<vector>& deltaT() const { return deltaT_; }

    // Reverse list: pairs in which p is the higher index j, by ascending i:
    // reversePair[reverseOffset[p] .. reverseOffset[p+1]) are pair indices k.
    const std::vector<int>& reverseOffset() const { return reverseOffset_; }
    const std::vector<int>& reversePair() const { return reversePair_; }

    // Open contacts' history as records (origIds; deltaT as seen from idI), sorted by
    // (idI, idJ) so the file does not depend on the list order.
    ContactHistory exportHistory(const ParticleCloud& cloud) const;
    // History to apply at the next build (a restart).
    void importHistory(const ContactHistory& records);

private:
    scalar skin_;
    scalar rangeFactor_;
    bool keepHistory_;
    long nBuilds_ = 0;
    std::uint64_t buildStamp_ = 0;
    std::vector<int> offset_;
    std::vector<int> partner_;
    std::vector<vector> shift_;
    std::vector<vector> deltaT_;
    std::vector<int> reverseOffset_;
    std::vector<int> reversePair_;
    std::vector<vector> positionAtBuild_;
    std::vector<label> origIdAtBuild_; // origIds of the pairs' ends at the last build
    ContactHistory pending_;
};

// Every listed pair (i < j by list order, k its list index) with its minimum-image
// separation d = ri - rj (the pair's periodic shift applied) and |d|^2:
//   visit(i, j, k, d, r2)
// The one loop over a list's pairs that the contact pass, the cohesion pass and the
// observers share; inlined, it costs what the hand-written loop cost.
template<class Visit>
PACKFOAM_INLINE void forEachListedPair(const ParticleCloud& c, const NeighbourList& list, std::size_t begin,
                                       std::size_t end, Visit&& visit)
{
    const vector* x = c.position().data();
    const int* offset = list.offset().data();
    const int* partner = list.partner().data();
    const vector* shift = list.hasShift() ? list.shift().data() : nullptr;
    for (std::size_t i = begin; i < end; ++i)
    {
        const vector xi = x[i];
        for (int k = offset[i]; k < offset[i + 1]; ++k)
        {
            const std::size_t j = std::size_t(partner[k]);
            vector d = xi - x[j];
            if (shift) d -= shift[k];
            visit(i, j, std::size_t(k), d, d.squaredNorm());
        }
    }
}

template<class Visit>
PACKFOAM_INLINE void forEachListedPair(const ParticleCloud& c, const NeighbourList& list, Visit&& visit)
{
    forEachListedPair(c, list, 0, c.size(), visit);
}

} // namespace packFoam
