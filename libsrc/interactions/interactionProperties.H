// What constant/particleProperties and constant/interactionProperties say, turned into the
// contact models and the per-pair coefficient table.
//
// constant/particleProperties:
//     species
//     {
//         large { rho 795.775 [kg/m^3]; Y 1e8 [Pa]; nu 0.3; }
//         small { $large; }              // or "(large|small)" { ... } for all
//     }
// constant/interactionProperties: one sub-dictionary per family, `type` from the registry
// (modelRegistry.H), the model's keys in its <type>Coeffs (each model's header says which;
// doc/physics.md has them all), e.g.
//     normal     { type hertzViscoelastic;
//                  hertzViscoelasticCoeffs { gammaN 5e-9 [s]; noAttraction yes; } }
//                  (or restitution { e 0.9; speed 0.06 [m/s]; pair (large large); } or { beta 0.12; })
//     tangential { type mindlinDeresiewicz; mindlinDeresiewiczCoeffs { mu 0.3; } }   | none
//     rolling    { type constantTorque; constantTorqueCoeffs { muR 0.002; } }        |
//                { type viscous; viscousCoeffs { gammaR 2e-3 [s]; } }                | none
//     walls      { Y 1e8 [Pa]; nu 0.3; }      // optional: default, each species' own material
//     pairs      { small-large { mu 0.25; } large-wall { gammaN 4e-9 [s]; } }   // optional: any
//                model's per-pair keys (ContactPair::override, subModel.H)
//     cohesion   { type lennardJonesGap; lennardJonesGapCoeffs { epsilon 10 [uJ]; cutoff 3; } } | none
//                (optional, default none; keys in lennardJonesGap.H; pairs may set epsilon or
//                bondNumber per species pair or species-wall)
// Units: SI after reading.
#pragma once

#include "modelRegistry.H"
#include "pairMaterial.H"

#include <filesystem>
#include <string>
#include <vector>

namespace packFoam
{

class InteractionProperties
{
public:
    // speciesNames and each species' representative and smallest radius (from the cloud).
    InteractionProperties(const Dictionary& particleProperties, const Dictionary& interactionProperties,
                          const std::vector<std::string>& speciesNames,
                          const std::vector<scalar>& meanRadius, const std::vector<scalar>& minRadius);

    static InteractionProperties read(const std::filesystem::path& caseDir,
                                      const std::vector<std::string>& speciesNames,
                                      const std::vector<scalar>& meanRadius,
                                      const std::vector<scalar>& minRadius);

    const NormalModel& normal() const { return normal_; }
    const TangentialModel& tangential() const { return tangential_; }
    const RollingModel& rolling() const { return rolling_; }
    // Each family's parameter table (the selected model's TypePairTable<Coeffs>).
    const ModelTables<NormalModel>& normalTable() const { return normalTable_; }
    const ModelTables<TangentialModel>& tangentialTable() const { return tangentialTable_; }
    const ModelTables<RollingModel>& rollingTable() const { return rollingTable_; }
    // The parameter table of Model, the combination selected (withContactModel.H).
    template<class Model>
    typename Model::Table contactTable() const
    {
        using N = typename Model::NormalModel;
        using T = typename Model::TangentialModel;
        using R = typename Model::RollingModel;
        return Model::combine(std::get<TypePairTable<typename N::Coeffs>>(normalTable_),
                              std::get<TypePairTable<typename T::Coeffs>>(tangentialTable_),
                              std::get<TypePairTable<typename R::Coeffs>>(rollingTable_));
    }
    const std::vector<Material>& materials() const { return materials_; }
    const std::vector<std::string>& speciesNames() const { return names_; }
    // For the time-step advisor (smallest radius of each species).
    std::vector<SpeciesProperties> species() const;
    // Cohesion (lennardJonesGap.H): selected model, its switches and per-pair strengths.
    const CohesionModel& cohesion() const { return cohesion_; }
    bool hasCohesion() const { return std::holds_alternative<LennardJonesGap>(cohesion_); }
    const LennardJonesGap& cohesionModel() const { return std::get<LennardJonesGap>(cohesion_); }
    const CohesionTable& cohesionTable() const { return cohesionTable_; }
    std::string describe() const; // a few lines for the log
    // Why a selected cohesion model is off (zero strength everywhere); empty otherwise.
    const std::string& cohesionNote() const { return cohesionNote_; }

private:
    NormalModel normal_;
    TangentialModel tangential_;
    RollingModel rolling_;
    ModelTables<NormalModel> normalTable_;
    ModelTables<TangentialModel> tangentialTable_;
    ModelTables<RollingModel> rollingTable_;
    CohesionModel cohesion_;
    CohesionTable cohesionTable_;
    std::string cohesionNote_;
    std::vector<Material> materials_;
    std::vector<std::string> names_;
    std::vector<scalar> minRadius_;
    std::vector<std::string> notes_;
};

} // namespace packFoam
