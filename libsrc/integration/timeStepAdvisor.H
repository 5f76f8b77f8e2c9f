// The time-step advisor (doc/physics.md): the largest stable dt over every species
// pair and every species-wall contact, from
//   Rayleigh   dt <= cRayleigh t_R,  t_R = pi R sqrt(rho/G) / (0.1631 xi + 0.8766)
//   contact    dt <= t_c / stepsPerContact, t_c the normal model's contact time at the
//              largest expected impact speed v (free fall over the box height, or
//              solver.impactSpeed; packFoam warns when particles already move faster):
//              Hertz's 2.943 deltaMax / v, hooke's pi / omega_d (NormalLimits, subModel.H)
//   damping    the normal model's explicit limit of its damped oscillator,
//              2/omega (sqrt(1 + zeta^2) - zeta)
//   rolling    the rolling model's limit (viscous: dt <= I / (gammaR R Fmax), the spin
//              decay rate, Fmax the normal model's peak force)
//   cohesion   (lennardJonesGap on) dt <= T_well / stepsPerContact, T_well = 2 pi sqrt(m/k)
//              with k = 72 eps/(Ri + Rj)^2 the steepest slope of the well (at contact); and
//              the impact speed of each pair is raised to sqrt(v^2 + 2 D/m), D the well
//              depth, the speed a pair gains falling into the well (used by Hertz and damping)
#pragma once

#include "contactModel.H"
#include "lennardJonesGap.H"
#include "material.H"

#include <functional>
#include <string>
#include <vector>

namespace packFoam
{

class InteractionProperties;

struct TimeStepAdvice
{
    scalar rayleigh = 0;
    scalar contact = 0;       // the normal model's contact time / stepsPerContact (Hertz's, or hooke's)
    scalar damping = 0;
    scalar rolling = 0;
    scalar cohesion = 0;      // the well's limit (infinite without cohesion)
    scalar cohesionSpeed = 0; // largest speed gained falling into a well [m/s]
    scalar dtMax = 0;
    std::string contactLabel = "Hertz"; // whose contact time `contact` is
    std::string limitedBy; // "Rayleigh time of small", "Hertz contact time of small-large", ...
    std::string report() const; // several lines for the log
};

struct TimeStepAdvisorSettings
{
    scalar cRayleigh = 0.2;
    scalar stepsPerContact = 50;
    // Cohesion (off unless `cohesion` is set): model, strengths, |g| for bond numbers.
    bool cohesion = false;
    LennardJonesGap cohesionModel;
    CohesionTable cohesionTable;
    scalar gravity = 9.81;
};

// The contact models' limits of one pair: contact time, damping and rolling limit [s].
struct PairLimits
{
    scalar contactTime, damping, rolling;
};
// (i, j or -1 for the wall, effective R, effective m, impact speed, smaller R, smaller I).
using PairLimitsOf = std::function<PairLimits(int, int, scalar, scalar, scalar, scalar, scalar)>;

TimeStepAdvice adviseTimeStep(const std::vector<SpeciesProperties>& species, const PairLimitsOf& limits,
                              const std::string& contactLabel, bool walls, scalar impactSpeed,
                              const TimeStepAdvisorSettings& settings = {});

// The limits of a model and its parameter table: the normal model's (NormalLimits) and the
// rolling model's (timeStepLimit, with the normal model's peak force).
template<class Model>
PairLimitsOf contactLimits(const Model& model, const typename Model::Table& table)
{
    return [model, &table](int i, int j, scalar R, scalar m, scalar v, scalar Rmin, scalar Imin) {
        const auto& c = j < 0 ? table.withWall(i) : table.between(i, j);
        const NormalLimits n = model.normal.limits(c.normal, R, m, v);
        return PairLimits{n.contactTime, n.damping, model.rolling.timeStepLimit(c.rolling, Rmin, Imin, n.peakForce)};
    };
}

template<class Model>
TimeStepAdvice adviseTimeStep(const std::vector<SpeciesProperties>& species, const Model& model,
                              const typename Model::Table& table, bool walls, scalar impactSpeed,
                              const TimeStepAdvisorSettings& settings = {})
{
    return adviseTimeStep(species, contactLimits(model, table), Model::NormalModel::contactLabel, walls, impactSpeed,
                          settings);
}

// With the case's selected models (withContactModel.H).
TimeStepAdvice adviseTimeStep(const InteractionProperties& interactions, bool walls, scalar impactSpeed,
                              const TimeStepAdvisorSettings& settings = {});

} // namespace packFoam
