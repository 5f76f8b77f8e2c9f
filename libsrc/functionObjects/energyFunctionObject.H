// The function object `energy`: K (translational, rotational) and U_g per particle, K/U_g.
// Columns and keys: functionObjects.H, doc/functionObjects.md.
#pragma once

#include "functionObject.H"
#include "observables.H"

#include <cmath>

namespace packFoam
{

// K and U_g per particle, U_g from the floor (the box face gravity points at).
inline EnergyAnalysis energiesOf(const FunctionObjectState& s)
{
    int up = 1;
    const int a = gravityAxis(s.gravity, up);
    vector floor = vector::Zero();
    floor[a] = up > 0 ? s.box->min()[a] : s.box->max()[a];
    EnergyAnalysis e;
    e.compute(*s.cloud, s.gravity, floor);
    return e;
}

class EnergyFO : public FunctionObject
{
public:
    using FunctionObject::FunctionObject;
    static constexpr const char* typeName = "energy";
    std::string type() const override { return typeName; }
    std::string description() const override
    {
        return "per-particle means: K translational, K rotational, U_g = m |g| (height above the floor); K/U_g";
    }
    std::vector<std::string> columns(const FunctionObjectState&) const override
    {
        return {"Ktrans [J]", "Krot [J]", "Ug [J]", "K/Ug [-]"};
    }
    std::vector<scalar> values(const FunctionObjectState& s) override
    {
        const EnergyAnalysis e = energiesOf(s);
        return {e.translational(), e.rotational(), e.gravitational(), e.ratio()};
    }
};

} // namespace packFoam
