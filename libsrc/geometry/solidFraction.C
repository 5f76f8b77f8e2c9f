#include "solidFraction.H"

#include "sphereBoxVolume.H"

namespace packFoam
{

scalar solidVolumeInRegion(const Box& box, const AxisAlignedBox& region,
                           const std::vector<vector>& position, const std::vector<scalar>& radius)
{
    const vector L = box.span();
    scalar v = 0;
    for (std::size_t i = 0; i < position.size(); ++i)
    {
        const scalar r = radius[i];
        // Images at -L, 0, +L on periodic axes, only those that can reach the region.
        int lo[3], hi[3];
        for (int a = 0; a < 3; ++a)
        {
            lo[a] = hi[a] = 0;
            if (box.periodic(a))
            {
                if (position[i][a] - r < box.min()[a]) hi[a] = 1;
                if (position[i][a] + r > box.max()[a]) lo[a] = -1;
            }
        }
        for (int sx = lo[0]; sx <= hi[0]; ++sx)
            for (int sy = lo[1]; sy <= hi[1]; ++sy)
                for (int sz = lo[2]; sz <= hi[2]; ++sz)
                {
                    const vector c = position[i] + vector(sx * L.x(), sy * L.y(), sz * L.z());
                    v += sphereBoxVolume(c, r, region.min, region.max);
                }
    }
    return v;
}

scalar solidFraction(const Box& box, const AxisAlignedBox& region,
                     const std::vector<vector>& position, const std::vector<scalar>& radius)
{
    return solidVolumeInRegion(box, region, position, radius) / region.volume();
}

} // namespace packFoam
