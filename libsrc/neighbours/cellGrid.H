// A uniform cell grid over the box (cells at least `cellSize` wide), filled by counting
// sort: cellStart[c]..cellStart[c+1] index cellParticles. Particles outside the box (a
// periodic particle between wraps, or one escaping a wall) are clamped into the edge cells.
// Used to build neighbour lists and to sort particles spatially for cache locality.
#pragma once

#include "box.H"
#include "primitives.H"

#include <array>
#include <vector>

namespace packFoam
{

class CellGrid
{
public:
    void build(const std::vector<vector>& positions, const Box& box, scalar cellSize);

    const std::array<int, 3>& dims() const { return n_; }
    int cellIndex(int ix, int iy, int iz) const { return (iz * n_[1] + iy) * n_[0] + ix; }
    std::array<int, 3> cellOf(const vector& p) const;
    std::size_t nCells() const { return std::size_t(n_[0]) * n_[1] * n_[2]; }

    const std::vector<int>& cellStart() const { return cellStart_; }
    const std::vector<int>& cellParticles() const { return cellParticles_; }
    const vector& cellWidth() const { return width_; }

private:
    vector origin_ = vector::Zero();
    vector width_ = vector::Ones();
    std::array<int, 3> n_{1, 1, 1};
    std::vector<int> cellStart_;
    std::vector<int> cellParticles_;
};

// Permutation that orders particles cell by cell (the grid's counting-sort order).
std::vector<std::size_t> spatialOrder(const std::vector<vector>& positions, const Box& box,
                                      scalar cellSize);

} // namespace packFoam
