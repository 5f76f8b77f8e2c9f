#include "hertzViscoelastic.H"

namespace packFoam
{

scalar HertzViscoelastic::peakOverlap(scalar E, scalar R, scalar m, scalar v)
{
    // 1/2 m v^2 = integral 2/3 E sqrt(R) d^(3/2) dd = 4/15 E sqrt(R) dmax^(5/2)
    return std::pow(15 * m * v * v / (8 * E * std::sqrt(R)), 0.4);
}

scalar HertzViscoelastic::contactTime(scalar E, scalar R, scalar m, scalar v)
{
    // t_c = 2 (deltaMax / v) integral_0^1 dx / sqrt(1 - x^(5/2)) = 2.94324 deltaMax / v
    constexpr scalar twiceIntegral = 2.943240; // 2 sqrt(pi) Gamma(7/5) / Gamma(9/10)
    return twiceIntegral * peakOverlap(E, R, m, v) / v;
}

} // namespace packFoam
