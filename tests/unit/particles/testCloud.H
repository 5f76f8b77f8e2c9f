// Shared fixture for the particles tests: a temporary directory and a cloud whose values
// exercise round-off (thirds, tiny and huge magnitudes, negative zero).
#pragma once

#include "particleCloud.H"

#include <filesystem>
#include <random>
#include <string>
#include <unistd.h>

namespace packFoam::test
{

inline std::filesystem::path freshDir(const std::string& name)
{
    const std::filesystem::path p = std::filesystem::temp_directory_path()
        / ("packFoamTest_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    return p;
}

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
