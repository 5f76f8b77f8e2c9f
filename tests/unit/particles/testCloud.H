// Fixture for the particles tests: a cloud whose values exercise round-off (thirds, tiny and
// huge magnitudes, negative zero). Temporary directories: TemporaryCase (tests/common/testCase.H).
#pragma once

#include "particleCloud.H"

#include <random>

namespace packFoam::test
{

inline ParticleCloud awkwardCloud(std::size_t n, unsigned seed = 7)
{
    ParticleCloud c("particles");
    c.speciesNames() = {"large", "small"};
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t i = 0; i < n; ++i)
    {
        const vector p(160e-6 * (u(rng) + 1) / 2, 160e-6 / 3.0 * (u(rng) + 1), 200e-6 * (u(rng) + 1) / 2);
        const double R = (i % 2 ? 2e-6 : 4e-6) * (1 + 1e-3 * u(rng));
        const vector U(u(rng) / 3.0, -0.0, u(rng) * 1e-300);
        const vector w(u(rng) * 1e5, 1.0 / 7.0, u(rng) * 1e300);
        c.addParticle(p, R, std::int32_t(i % 2), label(1000 + 3 * i), U, w);
    }
    return c;
}

} // namespace packFoam::test
