// No tangential force; no history kept. Coefficients: tangential { type none; }
#pragma once

#include "contact.H"
#include "subModel.H"

#include <string>

namespace packFoam
{

struct NoTangential
{
    using Coeffs = NoCoeffs;
    static constexpr const char* typeName = "none";
    static constexpr bool needsHistory = false;
    static constexpr bool makesTorque = false;

    void read(const Dictionary&, const ContactPairs&, Notes&) {}
    Coeffs coefficients(const ContactPair&, const ContactPairs&, Notes&) const { return {}; }
    std::string describe(const Coeffs&) const { return {}; }

    PACKFOAM_INLINE vector force(const Coeffs&, const ContactGeometry&, scalar, scalar, vector&, bool& sliding) const
    {
        sliding = false;
        return vector::Zero();
    }
};

} // namespace packFoam
