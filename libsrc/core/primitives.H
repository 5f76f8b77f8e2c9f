// packFoam primitive types.
// scalar is always double: positions and overlaps need it (overlaps ~1e-10 m next to
// positions ~1e-4 m, doc/physics.md "Precision").
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry> // cross products
#include <cstddef>
#include <cstdint>

// Force inlining of the per-contact kernels (the compiler otherwise keeps the tangential
// model out of line in the pair loop: measured 48% of the contact pass in a call).
#if defined(__GNUC__)
#define PACKFOAM_INLINE inline __attribute__((always_inline))
#else
#define PACKFOAM_INLINE inline
#endif

namespace packFoam
{

using scalar = double;
using label = std::int64_t;
using vector = Eigen::Matrix<double, 3, 1>;

constexpr scalar pi = 3.14159265358979323846;

// Fewest particles for which a cheap per-particle loop (a kick, the drift, the rebuild test:
// a few ns per particle) gets its own OpenMP parallel region. Opening one costs 2-30 us
// (spinning or sleeping threads); at 5000 particles the loop is ~5 us of work, and seven such
// regions per step made two threads slower than one (doc/performance.md).
constexpr std::size_t cheapLoopThreshold = 100000;

} // namespace packFoam
