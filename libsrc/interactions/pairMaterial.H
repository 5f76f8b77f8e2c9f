// The modulus and Poisson ratio of a pair of materials (material.H).
//
// The paper's Eq 3 writes Fn = 2/3 E sqrt(R) deltaN^(3/2) with E = Y/(1 - xi^2) (Eq 7)
// for two like spheres. Hertz's law is Fn = 4/3 E* sqrt(R) deltaN^(3/2) with
// 1/E* = (1 - xi_i^2)/Y_i + (1 - xi_j^2)/Y_j, so E = 2 E*; for unlike materials packFoam
// uses E = 2 E*, which reduces to Eq 7 for like ones. A wall of the same material gives
// the same E (the paper's Table note a: walls share the particles' parameters).
#pragma once

#include "material.H"

namespace packFoam
{

// E of Eq 3 for the pair (2 E*; = Y/(1 - xi^2) for like materials).
scalar pairModulus(const Material& a, const Material& b);

// Poisson ratio used in Eq 8 for the pair: the mean of the two (exact for like materials).
scalar pairPoisson(const Material& a, const Material& b);

// deltaMax / deltaN of Eq 8: mu (2 - xi) / (2 (1 - xi)).
scalar deltaMaxFactor(scalar mu, scalar xi);

} // namespace packFoam
