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

inline PairCoefficients coefficients(scalar gammaN, scalar mu, scalar rolling = 0)
{
    const Material m = paperMaterial();
    PairCoefficients c;
    c.E = pairModulus(m, m);
    c.gammaN = gammaN;
    c.mu = mu;
    c.deltaMaxFactor = deltaMaxFactor(mu, m.xi);
    c.rolling = rolling;
    return c;
}

inline CoefficientTable table(const PairCoefficients& c, int nTypes = 1)
{
    CoefficientTable t;
    t.nTypes = nTypes;
    t.pair.assign(std::size_t(nTypes * nTypes), c);
    t.wall.assign(std::size_t(nTypes), c);
    return t;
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
