// The function object `packingDensity`: phi of the bulk region: solid volume (exact sphere-box intersection) / region volume.
// Columns and keys: functionObjects.H, doc/functionObjects.md.
#pragma once

#include "functionObject.H"
#include "bulkRegion.H"
#include "solidFraction.H"
#include "dictionary.H"

namespace packFoam
{

class PackingDensityFO : public FunctionObject
{
public:
    PackingDensityFO(const std::string& n, const Dictionary& d) : FunctionObject(n, d), region_(readRegionSettings(d)) {}
    static constexpr const char* typeName = "packingDensity";
    std::string type() const override { return typeName; }
    std::string description() const override
    {
        return "phi = solid volume (exact sphere-box intersection) / region volume; " + describeRegion(region_.settings());
    }
    std::vector<std::string> columns(const FunctionObjectState&) const override
    {
        return {"phi [-]", "solidVolume [m^3]", "regionVolume [m^3]", "regionTop [m]"};
    }
    std::vector<scalar> values(const FunctionObjectState& s) override
    {
        region_.compute(*s.cloud, *s.box, s.gravity);
        PackingDensity p;
        p.compute(*s.cloud, *s.box, region_.region());
        int up = 1;
        const int a = region_.settings().fixed ? 2 : gravityAxis(s.gravity, up);
        return {p.phi(), p.solidVolume(), p.regionVolume(), up > 0 ? region_.region().max[a] : region_.region().min[a]};
    }

private:
    BulkRegion region_;
};

} // namespace packFoam
