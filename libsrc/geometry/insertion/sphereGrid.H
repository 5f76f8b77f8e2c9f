// SphereGrid: a multi-level cell grid of spheres for overlap queries during random
// sequential addition (insert-only; no removal).
//
// Level k holds the spheres with R in (Rmax / 2^(k+1), Rmax / 2^k]; its cells are at least
// 2 Rk + gap wide (Rk the largest radius stored in level k). A query for a sphere (c, r)
// visits, in every level, the cells within ceil((r + Rk + gap) / w) of c, so no level holds
// many spheres per cell and small spheres never scan a grid sized for the large ones: cost
// per query stays O(1) for size ratios 1/4 and below. Periodic axes wrap (minimum image);
// the cells of a periodic axis tile its period exactly.
// Units: metres.
#pragma once

#include "box.H"

#include <cstdint>
#include <vector>

namespace packFoam
{

class SphereGrid
{
public:
    // radii: every radius that may be inserted (sets the levels); gap: required surface gap.
    SphereGrid(const Box& box, const std::vector<scalar>& radii, scalar gap);

    // True if a sphere (c, r) would come closer than `gap` to a stored sphere.
    bool overlaps(const vector& c, scalar r) const;
    // Store sphere (c, r) (c inside the box; wrapped on periodic axes).
    void insert(const vector& c, scalar r);

    std::size_t size() const { return size_; }
    int nLevels() const { return int(levels_.size()); }
    // Pair distance checks done so far (for the log and the benchmark).
    std::uint64_t pairChecks() const { return pairChecks_; }

private:
    // One sphere: centre, radius and the next sphere of its cell (index into overflow_, or
    // -1). The first sphere of a cell is stored in the cell itself, so a query touches one
    // cache line per cell in the common case of at most one sphere per cell (measured: the
    // load of a separately stored sphere was 70% of the insertion time at 1e6 spheres).
    struct Node
    {
        scalar x = 0, y = 0, z = 0, r = 0;
        std::int32_t next = -1;
    };

    struct Level
    {
        scalar rMax = 0;                   // largest radius stored in this level
        std::array<int, 3> n{{1, 1, 1}};   // cells per axis
        vector width = vector::Ones();     // cell widths
        std::vector<Node> cell;        // first sphere of each cell inline (r = 0: empty)
        std::size_t count = 0;             // spheres stored (an empty level is skipped)
    };

    int levelOf(scalar r) const;
    bool scanCell(const Level& L, std::size_t cell, const vector& c, scalar r,
                  const vector& span, const bool per[3]) const;
    std::array<int, 3> cellOf(const Level& L, const vector& c) const;

    const Box& box_;
    scalar gap_;
    scalar rMax_;
    std::vector<Level> levels_;
    std::vector<Node> overflow_; // second and later spheres of a cell, chained by next
    std::size_t size_ = 0;
    mutable std::uint64_t pairChecks_ = 0;
};

} // namespace packFoam
