#include "overlapCertificate.H"

#include <algorithm>
#include <cmath>

namespace packFoam
{

namespace
{

void wallGaps(OverlapCertificate& c, const std::vector<vector>& p, const std::vector<scalar>& r,
              const Box& box)
{
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        for (int f = 0; f < 6; ++f)
        {
            if (!box.isWall(f)) continue;
            const int a = f / 2;
            const scalar g = (f % 2 == 0 ? p[i][a] - box.min()[a] : box.max()[a] - p[i][a]) - r[i];
            if (g < c.minWallGap) { c.minWallGap = g; c.wallParticle = std::int64_t(i); c.wallFace = f; }
        }
    }
}

inline void consider(OverlapCertificate& c, std::size_t i, std::size_t j, scalar gap)
{
    if (gap < 0) ++c.overlaps;
    if (gap < c.minPairGap) { c.minPairGap = gap; c.pairI = std::int64_t(i); c.pairJ = std::int64_t(j); }
}

} // namespace

OverlapCertificate certifyAllPairs(const std::vector<vector>& p, const std::vector<scalar>& r,
                                   const Box& box)
{
    OverlapCertificate c;
    c.allPairs = true;
    c.reach = std::numeric_limits<scalar>::infinity();
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j)
            consider(c, i, j, box.minimumImage(p[i] - p[j]).norm() - r[i] - r[j]);
    wallGaps(c, p, r, box);
    return c;
}

OverlapCertificate certifyCells(const std::vector<vector>& p, const std::vector<scalar>& r,
                                const Box& box)
{
    OverlapCertificate c;
    wallGaps(c, p, r, box);
    if (p.empty()) return c;
    const scalar rMax = *std::max_element(r.begin(), r.end());
    const vector span = box.span();
    scalar w = 2.5 * rMax;
    double cells = 1;
    for (int a = 0; a < 3; ++a) cells *= std::max(1.0, std::floor(span[a] / w));
    const double cap = 4.0 * double(p.size()) + 27.0;
    if (cells > cap) w *= std::cbrt(cells / cap);
    int n[3];
    vector width;
    for (int a = 0; a < 3; ++a)
    {
        n[a] = std::max(1, int(std::floor(span[a] / w)));
        width[a] = span[a] / n[a];
    }
    c.reach = width.minCoeff() - 2 * rMax;
    auto cellIndex = [&](int i, int j, int k) {
        return (std::size_t(k) * std::size_t(n[1]) + std::size_t(j)) * std::size_t(n[0]) + std::size_t(i);
    };
    auto coord = [&](const vector& x, int a) {
        return std::clamp(int(std::floor((x[a] - box.min()[a]) / width[a])), 0, n[a] - 1);
    };
    // Counting sort of particles by cell.
    const std::size_t nCells = std::size_t(n[0]) * std::size_t(n[1]) * std::size_t(n[2]);
    std::vector<std::size_t> start(nCells + 1, 0), cellOf(p.size()), sorted(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        cellOf[i] = cellIndex(coord(p[i], 0), coord(p[i], 1), coord(p[i], 2));
        ++start[cellOf[i] + 1];
    }
    for (std::size_t k = 0; k < nCells; ++k) start[k + 1] += start[k];
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < p.size(); ++i) sorted[fill[cellOf[i]]++] = i;

    std::vector<std::size_t> neighbours;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const int ci[3] = {coord(p[i], 0), coord(p[i], 1), coord(p[i], 2)};
        neighbours.clear();
        for (int di = -1; di <= 1; ++di)
            for (int dj = -1; dj <= 1; ++dj)
                for (int dk = -1; dk <= 1; ++dk)
                {
                    int q[3] = {ci[0] + di, ci[1] + dj, ci[2] + dk};
                    bool inside = true;
                    for (int a = 0; a < 3; ++a)
                    {
                        if (q[a] < 0 || q[a] >= n[a])
                        {
                            if (box.periodic(a)) q[a] = (q[a] + n[a]) % n[a];
                            else inside = false;
                        }
                    }
                    if (inside) neighbours.push_back(cellIndex(q[0], q[1], q[2]));
                }
        std::sort(neighbours.begin(), neighbours.end());
        neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
        for (std::size_t cell : neighbours)
        {
            for (std::size_t k = start[cell]; k < start[cell + 1]; ++k)
            {
                const std::size_t j = sorted[k];
                if (j <= i) continue;
                const scalar d = box.minimumImage(p[i] - p[j]).norm();
                if (d - r[i] - r[j] < c.reach) consider(c, i, j, d - r[i] - r[j]);
            }
        }
    }
    return c;
}

OverlapCertificate certify(const std::vector<vector>& p, const std::vector<scalar>& r, const Box& box,
                           std::size_t maxAllPairs)
{
    return p.size() <= maxAllPairs ? certifyAllPairs(p, r, box) : certifyCells(p, r, box);
}

} // namespace packFoam
