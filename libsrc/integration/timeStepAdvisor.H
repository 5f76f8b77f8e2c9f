// The time-step advisor (PHYSICS.md section 3): the largest stable dt over every species
// pair and every species-wall contact, from
//   Rayleigh   dt <= cRayleigh t_R,  t_R = pi R sqrt(rho/G) / (0.1631 xi + 0.8766)
//   Hertz      dt <= t_c / stepsPerContact, t_c = 2.943 deltaMax / v the elastic contact
//              time at the largest expected impact speed v (free fall over the box height,
//              or the current maximum speed if larger)
//   damping    dt <= 2/omega (sqrt(1 + zeta^2) - zeta), the explicit limit of a damped
//              oscillator, omega^2 = k/m, k = E sqrt(R deltaMax), zeta = gammaN omega / 2
//              (the viscous term of Eq 3 is gammaN k)
//   rolling    (viscous rolling) dt <= I / (gammaR R Fmax), the spin decay rate
// The cohesion stiffness joins in with the cohesion model (a later issue adds it).
#pragma once

#include "coefficientTable.H"
#include "material.H"

#include <string>
#include <vector>

namespace packFoam
{

struct TimeStepAdvice
{
    scalar rayleigh = 0;
    scalar hertz = 0;
    scalar damping = 0;
    scalar rolling = 0;
    scalar dtMax = 0;
    std::string limitedBy; // "Rayleigh time of small", "Hertz contact time of small-large", ...
    std::string report() const; // several lines for the log
};

struct TimeStepAdvisorSettings
{
    scalar cRayleigh = 0.2;
    scalar stepsPerContact = 50;
    bool viscousRolling = false;
};

TimeStepAdvice adviseTimeStep(const std::vector<SpeciesProperties>& species, const CoefficientTable& coeffs,
                              bool walls, scalar impactSpeed, const TimeStepAdvisorSettings& settings = {});

} // namespace packFoam
