#include "bulkRegion.H"
#include "dictionary.H"
#include "error.H"
#include "solidFraction.H"

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <vector>

namespace packFoam
{

int gravityAxis(const vector& g, int& upSign)
{
    int a = 0;
    for (int k = 1; k < 3; ++k)
        if (std::abs(g[k]) > std::abs(g[a])) a = k;
    if (g[a] == 0) throw FatalError("the bulk region needs gravity (its top follows the pile surface)");
    for (int k = 0; k < 3; ++k)
        if (k != a && std::abs(g[k]) > 1e-12 * std::abs(g[a]))
            throw FatalError("the bulk region needs gravity along an axis of the box");
    upSign = g[a] < 0 ? 1 : -1;
    return a;
}

void BulkRegion::compute(const ParticleCloud& c, const Box& box, const vector& gravity)
{
    if (s_.fixed)
    {
        region_ = s_.region;
        return;
    }
    int up = 1;
    axis_ = gravityAxis(gravity, up);
    std::array<scalar, 6> off{};
    for (int f = 0; f < 6; ++f) off[std::size_t(f)] = box.isWall(f) ? s_.wallOffset : 0;
    region_ = box.bounds();
    for (int a = 0; a < 3; ++a)
    {
        region_.min[a] += off[std::size_t(2 * a)];
        region_.max[a] -= off[std::size_t(2 * a + 1)];
    }
    // The surface: a quantile of the particle tops along up.
    std::vector<scalar> tops(c.size());
    for (std::size_t p = 0; p < c.size(); ++p) tops[p] = up * c.position()[p][axis_] + c.radius()[p];
    const scalar topOffset = s_.topOffset >= 0 ? s_.topOffset : s_.wallOffset;
    if (tops.empty())
    {
        surface_ = up > 0 ? box.min()[axis_] : box.max()[axis_];
    }
    else
    {
        const scalar q = std::clamp(s_.surfaceQuantile, scalar(0), scalar(1));
        const std::size_t k = std::size_t(std::floor(q * scalar(tops.size() - 1) + 0.5));
        std::nth_element(tops.begin(), tops.begin() + std::ptrdiff_t(k), tops.end());
        surface_ = up * tops[k];
    }
    if (up > 0) region_.max[axis_] = std::min(region_.max[axis_], surface_ - topOffset);
    else region_.min[axis_] = std::max(region_.min[axis_], surface_ + topOffset);
}

void PackingDensity::compute(const ParticleCloud& c, const Box& box, const AxisAlignedBox& region)
{
    phi_ = solid_ = volume_ = 0;
    if (region.empty()) return;
    solid_ = solidVolumeInRegion(box, region, c.position(), c.radius());
    volume_ = region.volume();
    phi_ = solid_ / volume_;
}

BulkRegionSettings readRegionSettings(const Dictionary& d)
{
    BulkRegionSettings s;
    s.wallOffset = d.getDimensionedOrDefault<scalar>("wallOffset", dimLength, 5e-6);
    s.topOffset = d.getDimensionedOrDefault<scalar>("topOffset", dimLength, -1);
    s.surfaceQuantile = d.getOrDefault<scalar>("surfaceQuantile", 1);
    if (!(s.surfaceQuantile > 0 && s.surfaceQuantile <= 1)) d.fail("surfaceQuantile", "surfaceQuantile must lie in (0, 1]");
    if (s.wallOffset < 0) d.fail("wallOffset", "wallOffset must be >= 0");
    if (const Dictionary* r = d.findDict("region"))
    {
        s.fixed = true;
        s.region.min = r->getDimensioned<vector>("min", dimLength);
        s.region.max = r->getDimensioned<vector>("max", dimLength);
        if (s.region.empty()) r->fail("max", "the region is empty (max must exceed min on every axis)");
    }
    return s;
}

std::string describeRegion(const BulkRegionSettings& s)
{
    if (s.fixed) return "fixed region " + s.region.str();
    char b[256];
    std::snprintf(b, sizeof b, "bulk region: box inset %g m from the walls, top %g m below the pile surface "
                               "(quantile %g of the particle tops)",
                  s.wallOffset, s.topOffset >= 0 ? s.topOffset : s.wallOffset, s.surfaceQuantile);
    return b;
}

} // namespace packFoam
