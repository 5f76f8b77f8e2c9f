// The function object `coordination`: z of the bulk region, and per species pair.
// Columns and keys: functionObjects.H, doc/functionObjects.md.
#pragma once

#include "functionObject.H"
#include "bulkRegion.H"
#include "observables.H"
#include "dictionary.H"

namespace packFoam
{

class CoordinationFO : public FunctionObject
{
public:
    CoordinationFO(const std::string& n, const Dictionary& d) : FunctionObject(n, d), region_(readRegionSettings(d)) {}
    static constexpr const char* typeName = "coordination";
    std::string type() const override { return typeName; }
    std::string description() const override
    {
        return "z = particle-particle contacts (deltaN > 0) per particle with its centre in the region; "
               "z_a-b = contacts with species b per particle of species a; " + describeRegion(region_.settings());
    }
    std::vector<std::string> columns(const FunctionObjectState& s) const override
    {
        std::vector<std::string> c{"z [-]", "N [-]"};
        for (const auto& a : s.speciesNames)
            for (const auto& b : s.speciesNames) c.push_back("z_" + a + "-" + b + " [-]");
        return c;
    }
    std::vector<scalar> values(const FunctionObjectState& s) override
    {
        region_.compute(*s.cloud, *s.box, s.gravity);
        Coordination z;
        if (s.contactList) z.compute(*s.cloud, region_.region(), *s.contactList);
        else z.compute(*s.cloud, *s.box, region_.region());
        std::vector<scalar> v{z.z(), scalar(z.particlesInRegion())};
        const int S = int(s.speciesNames.size());
        for (int a = 0; a < S; ++a)
            for (int b = 0; b < S; ++b) v.push_back(a < z.nSpecies() && b < z.nSpecies() ? z.z(a, b) : 0);
        return v;
    }

private:
    BulkRegion region_;
};

} // namespace packFoam
