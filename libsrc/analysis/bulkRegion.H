// The bulk region (doc/functionObjects.md; doc/physics.md, "Observables") and the packing
// density phi inside it.
//
// BulkRegion: the box inset by `wallOffset` from its wall faces (periodic sides are not
// inset), with its top (the face opposite gravity, which must point along an axis) at
// min(top wall - wallOffset, surface - topOffset). The pile surface is the `surfaceQuantile`
// quantile of the particle tops (x + R along -g): 1 (the default) is the highest top.
// A fixed region may be given instead. At t = 0 the pile fills the box, so the region is
// nearly the whole box and phi is the global solid fraction (the paper's initial phi).
//
// PackingDensity: phi = solid volume inside the region / region volume, with the exact
// sphere-box intersection (sphereBoxVolume.H; periodic images counted), not centre counting.
// Units: SI (m, m^3).
#pragma once

#include "box.H"
#include "particleCloud.H"

#include <string>

namespace packFoam
{

class Dictionary;

struct BulkRegionSettings
{
    scalar wallOffset = 5e-6;     // [m] (the paper's 5 um)
    scalar topOffset = -1;        // [m] below the surface; < 0: wallOffset
    scalar surfaceQuantile = 1;   // in (0, 1]
    bool fixed = false;           // use `region` as given
    AxisAlignedBox region;
};

class BulkRegion
{
public:
    explicit BulkRegion(BulkRegionSettings s = {}) : s_(s) {}
    void compute(const ParticleCloud& cloud, const Box& box, const vector& gravity);

    const AxisAlignedBox& region() const { return region_; }
    bool empty() const { return region_.empty(); }
    scalar surfaceHeight() const { return surface_; } // coordinate along the up axis [m]
    int upAxis() const { return axis_; }
    const BulkRegionSettings& settings() const { return s_; }

private:
    BulkRegionSettings s_;
    AxisAlignedBox region_;
    scalar surface_ = 0;
    int axis_ = 2;
};

class PackingDensity
{
public:
    void compute(const ParticleCloud& cloud, const Box& box, const AxisAlignedBox& region);
    scalar phi() const { return phi_; }                 // 0 for an empty region
    scalar solidVolume() const { return solid_; }       // [m^3]
    scalar regionVolume() const { return volume_; }     // [m^3]

private:
    scalar phi_ = 0, solid_ = 0, volume_ = 0;
};

// The axis gravity points along, and +1 if "up" (-g) is towards max of that axis.
// FatalError if gravity is zero or not along an axis.
int gravityAxis(const vector& gravity, int& upSign);

// The bulk-region keys of a dictionary (the function objects packingDensity and coordination,
// the structure utilities): wallOffset, topOffset, surfaceQuantile, or a fixed region { min; max; }.
BulkRegionSettings readRegionSettings(const Dictionary& dict);

// One line for a log or a file header: the fixed region, or the bulk rule's settings.
std::string describeRegion(const BulkRegionSettings& s);

} // namespace packFoam
