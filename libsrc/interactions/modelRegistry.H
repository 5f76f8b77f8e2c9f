// The registry of contact sub-models: one row per model. Selecting by `type` gives a
// std::variant; withContactModel.H visits the three variants and instantiates the pair loop
// for the chosen combination only (contactForces.H), so `none` costs nothing. Each family's
// parameter tables are a variant of the models' TypePairTable<Coeffs> (ModelTables).
// Adding a model is its folder (its header and source, subModel.H says what they provide),
// its test and one entry in a list below.
#pragma once

#include "contactModel.H"
#include "dictionary.H"
#include "hookeSpringDashpot.H"
#include "lennardJonesGap.H"

#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace packFoam
{

using NormalModel = std::variant<HertzViscoelastic, HookeSpringDashpot>;
using TangentialModel = std::variant<MindlinDeresiewicz, NoTangential>;
using RollingModel = std::variant<ConstantTorqueRolling, ViscousRolling, NoRolling>;
// Cohesion is not part of the contact-model dispatch: the stepper runs its pass when one is
// selected (one branch per step), so it adds no instantiations.
using CohesionModel = std::variant<NoCohesion, LennardJonesGap>;

// The parameter tables of a family: std::variant<TypePairTable<M::Coeffs>...> in the order
// of the models.
template<class Variant>
struct ModelTablesOf;
template<class... M>
struct ModelTablesOf<std::variant<M...>>
{
    using type = std::variant<TypePairTable<typename M::Coeffs>...>;
};
template<class Variant>
using ModelTables = typename ModelTablesOf<Variant>::type;

// A sub-model's parameters for every species pair and species-wall contact.
template<class M>
TypePairTable<typename M::Coeffs> buildTable(const M& model, const ContactPairs& species, Notes& notes)
{
    const int n = species.nTypes();
    TypePairTable<typename M::Coeffs> t;
    t.nTypes = n;
    t.pair.resize(std::size_t(n * n));
    t.wall.resize(std::size_t(n));
    for (int i = 0; i < n; ++i)
    {
        for (int j = i; j < n; ++j)
            t.pair[std::size_t(i * n + j)] = t.pair[std::size_t(j * n + i)] =
                model.coefficients(species.between(i, j), species, notes);
        t.wall[std::size_t(i)] = model.coefficients(species.withWall(i), species, notes);
    }
    return t;
}

// The selected model of a family read from its <type>Coeffs dictionary, and its table.
template<class Variant>
ModelTables<Variant> readModel(Variant& model, const Dictionary& modelDict, const ContactPairs& species, Notes& notes)
{
    return std::visit(
        [&](auto& m) -> ModelTables<Variant> {
            m.read(modelDict.optionalSubDict(std::string(m.typeName) + "Coeffs"), species, notes);
            return buildTable(m, species, notes);
        },
        model);
}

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
