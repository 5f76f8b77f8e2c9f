#include "sphereGrid.H"

#include "error.H"

#include <algorithm>
#include <cmath>

namespace packFoam
{

namespace
{
constexpr int maxLevels = 12;
}

SphereGrid::SphereGrid(const Box& box, const std::vector<scalar>& radii, scalar gap)
    : box_(box), gap_(std::max(gap, 0.0)), rMax_(0)
{
    for (scalar r : radii) rMax_ = std::max(rMax_, r);
    if (!(rMax_ > 0)) throw FatalError("SphereGrid: no positive radius given");
    // Largest radius and count per level.
    std::vector<scalar> levelR(maxLevels, 0.0);
    std::vector<std::size_t> levelN(maxLevels, 0);
    int used = 1;
    for (scalar r : radii)
    {
        const int k = levelOf(r);
        levelR[std::size_t(k)] = std::max(levelR[std::size_t(k)], r);
        ++levelN[std::size_t(k)];
        used = std::max(used, k + 1);
    }
    levels_.resize(std::size_t(used));
    const vector span = box_.span();
    for (int k = 0; k < used; ++k)
    {
        Level& L = levels_[std::size_t(k)];
        L.rMax = levelR[std::size_t(k)];
        if (levelN[std::size_t(k)] == 0) { L.cell.assign(1, Node{}); L.width = span; continue; }
        scalar h = 2 * L.rMax + gap_;
        // Keep the cell count within a few per sphere (memory for a few spheres in a big box).
        const double cap = 4.0 * double(levelN[std::size_t(k)]) + 64.0;
        double cells = 1;
        for (int a = 0; a < 3; ++a) cells *= std::max(1.0, std::floor(span[a] / h));
        if (cells > cap) h *= std::cbrt(cells / cap);
        for (int a = 0; a < 3; ++a)
        {
            L.n[std::size_t(a)] = std::max(1, int(std::floor(span[a] / h)));
            L.width[a] = span[a] / L.n[std::size_t(a)];
        }
        L.cell.assign(std::size_t(L.n[0]) * std::size_t(L.n[1]) * std::size_t(L.n[2]), Node{});
    }
    overflow_.reserve(radii.size() / 4);
}

int SphereGrid::levelOf(scalar r) const
{
    if (r >= rMax_) return 0;
    const int k = int(std::floor(std::log2(rMax_ / r)));
    return std::clamp(k, 0, maxLevels - 1);
}

std::array<int, 3> SphereGrid::cellOf(const Level& L, const vector& c) const
{
    std::array<int, 3> i;
    for (int a = 0; a < 3; ++a)
    {
        const int v = int(std::floor((c[a] - box_.min()[a]) / L.width[a]));
        i[std::size_t(a)] = std::clamp(v, 0, L.n[std::size_t(a)] - 1);
    }
    return i;
}

bool SphereGrid::scanCell(const Level& L, std::size_t cell, const vector& c, scalar r,
                          const vector& span, const bool per[3]) const
{
    const Node* q = &L.cell[cell];
    if (q->r <= 0) return false;
    while (true)
    {
        ++pairChecks_;
        scalar d[3] = {c[0] - q->x, c[1] - q->y, c[2] - q->z};
        for (int a = 0; a < 3; ++a)
            if (per[a]) d[a] -= span[a] * std::round(d[a] / span[a]);
        const scalar contact = r + q->r + gap_;
        if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < contact * contact) return true;
        if (q->next < 0) break;
        q = &overflow_[std::size_t(q->next)];
    }
    return false;
}

bool SphereGrid::overlaps(const vector& c, scalar r) const
{
    const vector span = box_.span();
    const bool per[3] = {box_.periodic(0), box_.periodic(1), box_.periodic(2)};
    // Visit the level of the largest spheres first: they reject most trial positions.
    for (const Level& L : levels_)
    {
        if (L.count == 0) continue;
        const scalar reach = r + L.rMax + gap_;
        const std::array<int, 3> ic = cellOf(L, c);
        int lo[3], hi[3];
        bool all[3];
        for (int a = 0; a < 3; ++a)
        {
            const int n = L.n[std::size_t(a)];
            const int m = int(std::ceil(reach / L.width[a]));
            all[a] = per[a] && 2 * m + 1 >= n;
            if (all[a]) { lo[a] = 0; hi[a] = n - 1; }
            else if (per[a]) { lo[a] = ic[std::size_t(a)] - m; hi[a] = ic[std::size_t(a)] + m; }
            else
            {
                lo[a] = std::max(0, ic[std::size_t(a)] - m);
                hi[a] = std::min(n - 1, ic[std::size_t(a)] + m);
            }
        }
        // The candidate's own cell first: it holds the likeliest overlap.
        const std::size_t own =
            (std::size_t(ic[2]) * std::size_t(L.n[1]) + std::size_t(ic[1])) * std::size_t(L.n[0])
            + std::size_t(ic[0]);
        if (scanCell(L, own, c, r, span, per)) return true;
        for (int i = lo[0]; i <= hi[0]; ++i)
        {
            const int ci = per[0] && !all[0] ? ((i % L.n[0]) + L.n[0]) % L.n[0] : i;
            for (int j = lo[1]; j <= hi[1]; ++j)
            {
                const int cj = per[1] && !all[1] ? ((j % L.n[1]) + L.n[1]) % L.n[1] : j;
                for (int k = lo[2]; k <= hi[2]; ++k)
                {
                    const int ck = per[2] && !all[2] ? ((k % L.n[2]) + L.n[2]) % L.n[2] : k;
                    const std::size_t cell =
                        (std::size_t(ck) * std::size_t(L.n[1]) + std::size_t(cj)) * std::size_t(L.n[0])
                        + std::size_t(ci);
                    if (cell != own && scanCell(L, cell, c, r, span, per)) return true;
                }
            }
        }
    }
    return false;
}

void SphereGrid::insert(const vector& c, scalar r)
{
    Level& L = levels_[std::size_t(std::min(levelOf(r), nLevels() - 1))];
    if (r > L.rMax)
        throw FatalError("SphereGrid::insert: radius " + std::to_string(r)
                         + " m was not among the radii the grid was built for");
    const std::array<int, 3> ic = cellOf(L, c);
    const std::size_t cell =
        (std::size_t(ic[2]) * std::size_t(L.n[1]) + std::size_t(ic[1])) * std::size_t(L.n[0])
        + std::size_t(ic[0]);
    Node& first = L.cell[cell];
    if (first.r <= 0)
    {
        first = Node{c[0], c[1], c[2], r, -1};
    }
    else
    {
        overflow_.push_back(Node{c[0], c[1], c[2], r, first.next});
        first.next = std::int32_t(overflow_.size() - 1);
    }
    ++L.count;
    ++size_;
}

} // namespace packFoam
