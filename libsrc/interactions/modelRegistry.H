// The registry of contact sub-models: one row per model. Selecting by `type` gives a
// std::variant; std::visit over the three variants instantiates the pair loop for the
// chosen combination only (contactForces.H), so `none` costs nothing. Adding a model is
// its file, its test and one entry in a list below.
#pragma once

#include "contactModel.H"
#include "dictionary.H"
#include "lennardJonesGap.H"

#include <string>
#include <variant>
#include <vector>

namespace packFoam
{

using NormalModel = std::variant<HertzViscoelastic>;
using TangentialModel = std::variant<MindlinDeresiewicz, NoTangential>;
using RollingModel = std::variant<ConstantTorqueRolling, ViscousRolling, NoRolling>;
// Cohesion is not part of the contact-model dispatch: the stepper runs its pass when one is
// selected (one branch per step), so it adds no instantiations.
using CohesionModel = std::variant<NoCohesion, LennardJonesGap>;

namespace detail
{
template<class Variant, std::size_t I = 0>
void collectNames(std::vector<std::string>& names)
{
    if constexpr (I < std::variant_size_v<Variant>)
    {
        names.push_back(std::variant_alternative_t<I, Variant>::typeName);
        collectNames<Variant, I + 1>(names);
    }
}
template<class Variant, std::size_t I = 0>
Variant byName(const std::string& name)
{
    if constexpr (I < std::variant_size_v<Variant>)
    {
        using Alt = std::variant_alternative_t<I, Variant>;
        if (name == Alt::typeName) return Variant(Alt());
        return byName<Variant, I + 1>(name);
    }
    else
    {
        throw FatalError("unknown model " + name);
    }
}
} // namespace detail

// Names a variant's models answer to (their typeName).
template<class Variant>
std::vector<std::string> modelNames()
{
    std::vector<std::string> n;
    detail::collectNames<Variant>(n);
    return n;
}

// `dict.type` selects the model (FatalIOError listing the valid ones).
template<class Variant>
Variant selectModel(const Dictionary& dict)
{
    return detail::byName<Variant>(dict.getWord("type", modelNames<Variant>()));
}

} // namespace packFoam
