#include "random.H"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <utility>

namespace packFoam
{

namespace
{
inline gsl_rng* engine(void* p) { return static_cast<gsl_rng*>(p); }
}

std::uint64_t splitmix64(std::uint64_t x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

Random::Random(std::uint64_t seed, std::uint64_t stream)
    : seed_(seed), stream_(stream),
      engineSeed_((unsigned long)(splitmix64(seed + stream * 0x9E3779B97F4A7C15ull) & 0xffffffffull)),
      rng_(gsl_rng_alloc(gsl_rng_mt19937))
{
    gsl_rng_set(engine(rng_), engineSeed_);
}

Random::~Random()
{
    if (rng_) gsl_rng_free(engine(rng_));
}

Random::Random(Random&& o) noexcept
    : seed_(o.seed_), stream_(o.stream_), engineSeed_(o.engineSeed_), rng_(o.rng_)
{
    o.rng_ = nullptr;
}

Random& Random::operator=(Random&& o) noexcept
{
    std::swap(seed_, o.seed_);
    std::swap(stream_, o.stream_);
    std::swap(engineSeed_, o.engineSeed_);
    std::swap(rng_, o.rng_);
    return *this;
}

double Random::uniform01() { return gsl_rng_uniform(engine(rng_)); }

std::uint64_t Random::integer(std::uint64_t n)
{
    return n <= 1 ? 0 : std::uint64_t(gsl_rng_uniform_int(engine(rng_), (unsigned long)n));
}

double Random::gaussian() { return gsl_ran_gaussian_ziggurat(engine(rng_), 1.0); }

} // namespace packFoam
