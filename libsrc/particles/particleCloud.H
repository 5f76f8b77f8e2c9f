// ParticleCloud: the state of N spheres as a structure of arrays (one std::vector per
// quantity, index i is particle i in every array).
//
// Quantities and units (SI): position [m], U velocity [m/s], omega angular velocity
// [rad/s], force [N], torque [N m], radius [m], mass [kg], inertia [kg m^2] with
// I = 2/5 m R^2 (solid sphere), typeId (species index into
// speciesNames), origId (global id, int64, stable across re-sorting and restarts: contact
// history is keyed by it).
//
// Layout choice: vector quantities are std::vector<vector> (Eigen 3-vectors, 24 bytes, x y z
// contiguous), not three separate x/y/z arrays. The DEM pair loop is a gather over a
// neighbour list: for each pair it loads position j (and U j, omega j) at a random index,
// and one 24-byte record usually sits in one cache line, where three arrays cost three
// cache misses. The loop over i is not the vectorised one (the neighbour count varies), so
// the SIMD advantage of split arrays does not apply; spatial re-sorting (permute) keeps j
// near i. The same layout is a contiguous double[3N] (data()->data()), which the binary
// writers and VTK use without a copy.
#pragma once

#include "primitives.H"

#include <cstdint>
#include <string>
#include <vector>

namespace packFoam
{

class ParticleCloud
{
public:
    explicit ParticleCloud(std::string name = "particles");

    const std::string& name() const { return name_; }
    void setName(const std::string& name) { name_ = name; }

    std::size_t size() const { return position_.size(); }
    bool empty() const { return position_.empty(); }

    // Resize every array (new particles: zero state, radius 0, typeId 0, origId -1).
    void resize(std::size_t n);
    void reserve(std::size_t n);
    void clear() { resize(0); }

    // Append one particle at rest (force and torque zero, mass and inertia 0 until
    // setMassFromDensity); returns its index.
    std::size_t addParticle(const vector& position, scalar radius, std::int32_t typeId,
                            label origId, const vector& U = vector::Zero(),
                            const vector& omega = vector::Zero());

    // -- Per-particle arrays -----------------------------------------------------------
    std::vector<vector>& position() { return position_; }
    const std::vector<vector>& position() const { return position_; }
    std::vector<vector>& U() { return U_; }
    const std::vector<vector>& U() const { return U_; }
    std::vector<vector>& omega() { return omega_; }
    const std::vector<vector>& omega() const { return omega_; }
    std::vector<vector>& force() { return force_; }
    const std::vector<vector>& force() const { return force_; }
    std::vector<vector>& torque() { return torque_; }
    const std::vector<vector>& torque() const { return torque_; }
    std::vector<scalar>& radius() { return radius_; }
    const std::vector<scalar>& radius() const { return radius_; }
    std::vector<scalar>& mass() { return mass_; }
    const std::vector<scalar>& mass() const { return mass_; }
    std::vector<scalar>& inertia() { return inertia_; }
    const std::vector<scalar>& inertia() const { return inertia_; }
    std::vector<std::int32_t>& typeId() { return typeId_; }
    const std::vector<std::int32_t>& typeId() const { return typeId_; }
    std::vector<label>& origId() { return origId_; }
    const std::vector<label>& origId() const { return origId_; }

    // -- Species -----------------------------------------------------------------------
    // Names indexed by typeId ("large", "small"); may be empty (species then unnamed).
    std::vector<std::string>& speciesNames() { return speciesNames_; }
    const std::vector<std::string>& speciesNames() const { return speciesNames_; }
    // typeId of `name`, or -1.
    int speciesIndex(const std::string& name) const;
    // Number of species: max(speciesNames.size(), max typeId + 1).
    std::size_t nSpecies() const;

    // -- Derived quantities ------------------------------------------------------------
    // mass = rho 4/3 pi R^3, inertia = 2/5 m R^2, rho taken per species from
    // densityPerType[typeId] [kg/m^3]. FatalError if a typeId has no density.
    void setMassFromDensity(const std::vector<scalar>& densityPerType);
    // diameter d = 2 R, as written to the lagrangian field `d` [m].
    std::vector<scalar> diameter() const;
    // Zero force and torque (start of a step).
    void clearForces();

    // -- Re-ordering -------------------------------------------------------------------
    // Reorder every array: new particle k is old particle order[k]. `order` must be a
    // permutation of 0..N-1 (FatalError otherwise). Used by spatial sorting.
    void permute(const std::vector<std::size_t>& order);

    // FatalError naming the first inconsistency: array sizes differ, radius <= 0 or not
    // finite, typeId < 0 or beyond a non-empty species table, duplicate origId.
    void check() const;

private:
    std::string name_;
    std::vector<vector> position_;
    std::vector<vector> U_;
    std::vector<vector> omega_;
    std::vector<vector> force_;
    std::vector<vector> torque_;
    std::vector<scalar> radius_;
    std::vector<scalar> mass_;
    std::vector<scalar> inertia_;
    std::vector<std::int32_t> typeId_;
    std::vector<label> origId_;
    std::vector<std::string> speciesNames_;
};

// The smallest radius of the cloud (0 for an empty cloud) [m]: the skin rules and the
// contact-range choices of the stepper and the observers start from it.
inline scalar smallestRadius(const ParticleCloud& c)
{
    scalar rmin = 0;
    for (scalar r : c.radius()) rmin = rmin == 0 ? r : (r < rmin ? r : rmin);
    return rmin;
}

} // namespace packFoam
