// No rolling resistance. Coefficients: rolling { type none; }
#pragma once

#include "contact.H"
#include "subModel.H"

#include <limits>
#include <string>

namespace packFoam
{

struct NoRolling
{
    using Coeffs = NoCoeffs;
    static constexpr const char* typeName = "none";
    static constexpr bool usesInverseSpin = false;
    static constexpr bool makesTorque = false;

    void read(const Dictionary&, const ContactPairs&, Notes&) {}
    Coeffs coefficients(const ContactPair&, const ContactPairs&, Notes&) const { return {}; }
    std::string describe(const Coeffs&) const { return {}; }
    scalar timeStepLimit(const Coeffs&, scalar, scalar, scalar) const { return std::numeric_limits<scalar>::infinity(); }

    PACKFOAM_INLINE void torque(const Coeffs&, const ContactGeometry&, scalar, scalar, ContactResult&) const {}
};

} // namespace packFoam
