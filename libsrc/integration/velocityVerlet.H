// Velocity Verlet for translation and rotation (the paper's integrator, Rapaport 1995):
//   kick:  v(t + dt/2) = v(t) + F(t)/m dt/2,   omega(t + dt/2) = omega(t) + T(t)/I dt/2
//   drift: x(t + dt)   = x(t) + v(t + dt/2) dt
//   forces F(t + dt) at x(t + dt) with the half-step velocities: the velocity-dependent
//          forces (damping, Eq 6's tangential integrand) use v(t + dt/2)
//   kick:  v(t + dt)   = v(t + dt/2) + F(t + dt)/m dt/2
// Spheres need no orientation for the physics, so none is integrated. Rotation is
// skipped entirely when no model makes a torque.
#pragma once

#include "particleCloud.H"

namespace packFoam
{

inline void kick(ParticleCloud& c, scalar halfDt, bool rotation)
{
    const std::size_t n = c.size();
    auto& U = c.U();
    const auto& F = c.force();
    const auto& m = c.mass();
#pragma omp parallel for schedule(static) if (n > cheapLoopThreshold)
    for (std::size_t p = 0; p < n; ++p) U[p] += (halfDt / m[p]) * F[p];
    if (!rotation) return;
    auto& w = c.omega();
    const auto& T = c.torque();
    const auto& I = c.inertia();
#pragma omp parallel for schedule(static) if (n > cheapLoopThreshold)
    for (std::size_t p = 0; p < n; ++p) w[p] += (halfDt / I[p]) * T[p];
}

inline void drift(ParticleCloud& c, scalar dt)
{
    const std::size_t n = c.size();
    auto& x = c.position();
    const auto& U = c.U();
#pragma omp parallel for schedule(static) if (n > cheapLoopThreshold)
    for (std::size_t p = 0; p < n; ++p) x[p] += dt * U[p];
}

} // namespace packFoam
