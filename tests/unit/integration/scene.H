// Small hand-built scenes for the solver's validation tests: the paper's material
// (Table 1: rho = 2500/pi kg/m^3, Y = 1e8 Pa, xi = 0.3, mu = 0.3), one species.
#pragma once

#include "pairMaterial.H"
#include "restitution.H"
#include "stepper.H"
#include "timeStepAdvisor.H"

#include <gtest/gtest.h>
#include <cmath>

namespace packFoam::test
{

inline Material paperMaterial() { return Material{2500 / pi, 1e8, 0.3}; }

// Each sub-model's parameters of a pair of the paper's material (Table 1).
// Hertz: E of Eq 7 (pairMaterial.H), gammaN of Eq 3 [s].
inline HertzViscoelastic::Coeffs hertz(scalar gammaN)
{
    const Material m = paperMaterial();
    return {pairModulus(m, m), gammaN};
}

// Mindlin-Deresiewicz: friction mu (Eq 5) and its deltaMax factor (Eq 8).
inline MindlinDeresiewicz::Coeffs mindlin(scalar mu) { return {mu, deltaMaxFactor(mu, paperMaterial().xi)}; }

// Every species pair and species-wall contact of nTypes species with the parameters c.
template<class Model>
typename Model::Table table(const typename Model::Coefficients& c, int nTypes = 1)
{
    return Model::Table::uniform(nTypes, c);
}

inline Box box(scalar L, bool walls = true, scalar H = -1)
{
    const FaceType f = walls ? FaceType::wall : FaceType::periodic;
    return Box(vector::Zero(), vector(L, L, H > 0 ? H : L), {f, f, f, f, f, f});
}

inline void addSphere(ParticleCloud& c, const vector& x, scalar R, const vector& U = vector::Zero(),
                      const vector& omega = vector::Zero())
{
    c.addParticle(x, R, 0, label(c.size()), U, omega);
}

inline void setMass(ParticleCloud& c) { c.setMassFromDensity({paperMaterial().rho}); }

inline scalar sphereMass(scalar R) { return paperMaterial().rho * 4.0 / 3.0 * pi * R * R * R; }

} // namespace packFoam::test
