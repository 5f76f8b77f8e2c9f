// Restitution of the viscoelastic Hertz collision (Eq 3, 8a-8c; Schwager & Poeschel 2008).
//
// Two spheres (or a sphere and a wall) meeting head-on at speed v obey
//   d2(delta)/dt2 + k [delta^(3/2) + 3/2 gammaN sqrt(delta) d(delta)/dt] = 0,
//   k = (2/3) E sqrt(R) / m_eff,
// which in x = delta/D, s = t v/D with D = (v^2/k)^(2/5) is
//   x'' = -x^(3/2) - b sqrt(x) x',  x(0) = 0, x'(0) = 1,  b = beta v^(1/5),
//   beta = (3/2) gammaN k^(2/5)                                  [s^(1/5) m^(-1/5)]
// so e depends on b alone. restitution() integrates this with GSL's rk8pd to 1e-12 and
// ends the collision where delta returns to 0 or, with the no-attraction clamp, where the
// total force reaches zero (the spheres then separate at constant speed).
// gammaNForRestitution() inverts it (GSL Brent root finder): how a user gives damping as a
// restitution target `e` at a reference speed.
#pragma once

#include "primitives.H"

namespace packFoam
{

// k = (2/3) E sqrt(R) / m_eff                                   [m^(-1/2) s^(-2)]
scalar hertzRateConstant(scalar E, scalar effectiveRadius, scalar effectiveMass);

// beta = (3/2) gammaN k^(2/5)
scalar restitutionBeta(scalar gammaN, scalar E, scalar effectiveRadius, scalar effectiveMass);
scalar gammaNFromBeta(scalar beta, scalar E, scalar effectiveRadius, scalar effectiveMass);

// e(b) by integrating the dimensionless collision; b = beta v^(1/5).
scalar restitution(scalar b, bool noAttraction = true);

// e at impact speed v for a pair with these properties.
scalar restitutionAtSpeed(scalar gammaN, scalar E, scalar effectiveRadius, scalar effectiveMass,
                          scalar v, bool noAttraction = true);

// gammaN [s] giving restitution e at impact speed v (0 < e < 1).
scalar gammaNForRestitution(scalar e, scalar v, scalar E, scalar effectiveRadius,
                            scalar effectiveMass, bool noAttraction = true);

// First two coefficients of the series e = 1 - C1 b + C2 b^2 + ... (exact values).
scalar restitutionC1(); // sqrt(pi) Gamma(3/5) / (2^(1/5) 5^(2/5) Gamma(21/10)) = 1.15345
scalar restitutionC2(); // 3/5 C1^2

} // namespace packFoam
