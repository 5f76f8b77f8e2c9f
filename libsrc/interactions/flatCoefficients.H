// The coefficients of the Hertz-Mindlin-rolling models in one flat struct, as callers
// written before the sub-models owned their parameters use them (a test scene's single
// table, an old call of adviseTimeStep or headOnCollision). New code takes the model's own
// table (ContactModel::Table, InteractionProperties::contactTable); fromFlat converts.
#pragma once

#include "contactModel.H"

#include <type_traits>

namespace packFoam
{

struct PairCoefficients
{
    scalar E = 0;              // pair elastic modulus (Eq 7, see pairMaterial.H)   [Pa]
    scalar gammaN = 0;         // normal dissipative constant (Eq 3)                 [s]
    scalar mu = 0;             // Coulomb friction coefficient gammaT (Eq 5)         [-]
    scalar deltaMaxFactor = 0; // mu (2 - xi) / (2 (1 - xi)) (Eq 8)                  [-]
    scalar rolling = 0;        // muR [-] (constantTorque) or gammaR [s] (viscous)
};

using CoefficientTable = TypePairTable<PairCoefficients>;

// One pair's flat coefficients as the parameters of sub-model M (one of the models above).
template<class M>
typename M::Coeffs fromFlat(const PairCoefficients& f)
{
    typename M::Coeffs c;
    if constexpr (std::is_same<M, HertzViscoelastic>::value) c = {f.E, f.gammaN};
    else if constexpr (std::is_same<M, MindlinDeresiewicz>::value) c = {f.mu, f.deltaMaxFactor};
    else if constexpr (std::is_same<M, ConstantTorqueRolling>::value) c = {f.rolling};
    else if constexpr (std::is_same<M, ViscousRolling>::value) c = {f.rolling};
    else static_assert(std::is_empty<typename M::Coeffs>::value, "no flat form of this sub-model's parameters");
    return c;
}

template<class Model>
typename Model::Table fromFlat(const CoefficientTable& f)
{
    return f.map([](const PairCoefficients& p) {
        return typename Model::Coefficients{fromFlat<typename Model::NormalModel>(p),
                                            fromFlat<typename Model::TangentialModel>(p),
                                            fromFlat<typename Model::RollingModel>(p)};
    });
}

} // namespace packFoam
