#include "cellGrid.H"

#include <algorithm>
#include <cmath>

namespace packFoam
{

void CellGrid::build(const std::vector<vector>& positions, const Box& box, scalar cellSize)
{
    origin_ = box.min();
    const vector span = box.span();
    for (int a = 0; a < 3; ++a)
    {
        n_[a] = std::max(1, int(std::floor(span[a] / cellSize)));
        // Keep the grid modest for huge boxes with tiny particles.
        n_[a] = std::min(n_[a], 1 << 10);
        width_[a] = span[a] / n_[a];
    }
    const std::size_t nc = nCells();
    cellStart_.assign(nc + 1, 0);
    std::vector<int> cellOfParticle(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i)
    {
        const auto c = cellOf(positions[i]);
        cellOfParticle[i] = cellIndex(c[0], c[1], c[2]);
        ++cellStart_[std::size_t(cellOfParticle[i]) + 1];
    }
    for (std::size_t c = 0; c < nc; ++c) cellStart_[c + 1] += cellStart_[c];
    cellParticles_.resize(positions.size());
    std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < positions.size(); ++i)
        cellParticles_[std::size_t(fill[std::size_t(cellOfParticle[i])]++)] = int(i);
}

std::array<int, 3> CellGrid::cellOf(const vector& p) const
{
    std::array<int, 3> c;
    for (int a = 0; a < 3; ++a)
    {
        const scalar s = (p[a] - origin_[a]) / width_[a];
        const int k = std::isfinite(s) ? int(std::floor(s)) : 0;
        c[a] = std::clamp(k, 0, n_[a] - 1);
    }
    return c;
}

std::vector<std::size_t> spatialOrder(const std::vector<vector>& positions, const Box& box,
                                      scalar cellSize)
{
    CellGrid g;
    g.build(positions, box, cellSize);
    return std::vector<std::size_t>(g.cellParticles().begin(), g.cellParticles().end());
}

} // namespace packFoam
