// Random: a seeded GSL Mersenne Twister (gsl_rng_mt19937) for packFoam's stochastic
// set-up (radii, insertion positions, Maxwellian velocities).
//
// Reproducibility: MT19937 is specified bit for bit, and every draw is made in a fixed
// sequential order on one thread, so one seed gives the same radii and positions on every
// machine and for every OMP_NUM_THREADS. Independent streams (radii, positions, velocities)
// are separate engines seeded with splitmix64(seed + stream * 0x9E3779B97F4A7C15) truncated
// to 32 bits (MT19937's seed width), so adding a draw to one stream never shifts another.
// Units: none (uniform in [0, 1), standard normal with unit variance).
#pragma once

#include <cstdint>
#include <memory>

namespace packFoam
{

class Random
{
public:
    // Named streams used by initPack.
    enum Stream : std::uint64_t { radii = 1, positions = 2, velocities = 3, order = 4 };

    explicit Random(std::uint64_t seed, std::uint64_t stream = 0);
    ~Random();
    Random(Random&&) noexcept;
    Random& operator=(Random&&) noexcept;
    Random(const Random&) = delete;
    Random& operator=(const Random&) = delete;

    std::uint64_t seed() const { return seed_; }
    std::uint64_t stream() const { return stream_; }
    // The 32-bit value handed to gsl_rng_set.
    unsigned long engineSeed() const { return engineSeed_; }

    // Uniform in [0, 1) (gsl_rng_uniform: 32-bit resolution).
    double uniform01();
    // Uniform in [a, b).
    double uniform(double a, double b) { return a + (b - a) * uniform01(); }
    // Uniform integer in [0, n), n >= 1.
    std::uint64_t integer(std::uint64_t n);
    // Standard normal (gsl_ran_gaussian_ziggurat, sigma 1).
    double gaussian();

private:
    std::uint64_t seed_;
    std::uint64_t stream_;
    unsigned long engineSeed_;
    void* rng_ = nullptr; // gsl_rng* (an anonymous struct in GSL: not forward-declarable)
};

// splitmix64 finaliser (Steele et al. 2014), used to derive stream seeds.
std::uint64_t splitmix64(std::uint64_t x);

} // namespace packFoam
