#include "particleCloud.H"
#include "error.H"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace packFoam
{

ParticleCloud::ParticleCloud(std::string name) : name_(std::move(name)) {}

void ParticleCloud::resize(std::size_t n)
{
    position_.resize(n, vector::Zero());
    U_.resize(n, vector::Zero());
    omega_.resize(n, vector::Zero());
    force_.resize(n, vector::Zero());
    torque_.resize(n, vector::Zero());
    radius_.resize(n, 0.0);
    mass_.resize(n, 0.0);
    inertia_.resize(n, 0.0);
    typeId_.resize(n, 0);
    origId_.resize(n, -1);
}

void ParticleCloud::reserve(std::size_t n)
{
    position_.reserve(n);
    U_.reserve(n);
    omega_.reserve(n);
    force_.reserve(n);
    torque_.reserve(n);
    radius_.reserve(n);
    mass_.reserve(n);
    inertia_.reserve(n);
    typeId_.reserve(n);
    origId_.reserve(n);
}

std::size_t ParticleCloud::addParticle(const vector& position, scalar radius,
                                       std::int32_t typeId, label origId, const vector& U,
                                       const vector& omega)
{
    position_.push_back(position);
    U_.push_back(U);
    omega_.push_back(omega);
    force_.push_back(vector::Zero());
    torque_.push_back(vector::Zero());
    radius_.push_back(radius);
    mass_.push_back(0.0);
    inertia_.push_back(0.0);
    typeId_.push_back(typeId);
    origId_.push_back(origId);
    return position_.size() - 1;
}

int ParticleCloud::speciesIndex(const std::string& name) const
{
    for (std::size_t i = 0; i < speciesNames_.size(); ++i)
        if (speciesNames_[i] == name) return int(i);
    return -1;
}

std::size_t ParticleCloud::nSpecies() const
{
    std::size_t n = speciesNames_.size();
    for (std::int32_t t : typeId_)
        if (t >= 0) n = std::max(n, std::size_t(t) + 1);
    return n;
}

void ParticleCloud::setMassFromDensity(const std::vector<scalar>& densityPerType)
{
    for (std::size_t i = 0; i < size(); ++i)
    {
        const std::int32_t t = typeId_[i];
        if (t < 0 || std::size_t(t) >= densityPerType.size())
        {
            throw FatalError("cloud " + name_ + ": particle " + std::to_string(i)
                             + " has typeId " + std::to_string(t) + " but densities are given for "
                             + std::to_string(densityPerType.size()) + " species");
        }
        const scalar R = radius_[i];
        mass_[i] = densityPerType[std::size_t(t)] * (4.0 / 3.0) * pi * R * R * R;
        inertia_[i] = 0.4 * mass_[i] * R * R;
    }
}

std::vector<scalar> ParticleCloud::diameter() const
{
    std::vector<scalar> d(radius_.size());
    for (std::size_t i = 0; i < d.size(); ++i) d[i] = 2.0 * radius_[i];
    return d;
}

void ParticleCloud::clearForces()
{
    std::fill(force_.begin(), force_.end(), vector::Zero());
    std::fill(torque_.begin(), torque_.end(), vector::Zero());
}

namespace
{
template<class T>
void applyOrder(std::vector<T>& a, const std::vector<std::size_t>& order)
{
    std::vector<T> out;
    out.reserve(a.size());
    for (std::size_t k : order) out.push_back(a[k]);
    a.swap(out);
}
} // namespace

void ParticleCloud::permute(const std::vector<std::size_t>& order)
{
    const std::size_t n = size();
    if (order.size() != n)
        throw FatalError("ParticleCloud::permute: order has " + std::to_string(order.size())
                         + " entries for " + std::to_string(n) + " particles");
    std::vector<char> seen(n, 0);
    for (std::size_t k : order)
    {
        if (k >= n || seen[k])
            throw FatalError("ParticleCloud::permute: order is not a permutation (index "
                             + std::to_string(k) + ")");
        seen[k] = 1;
    }
    applyOrder(position_, order);
    applyOrder(U_, order);
    applyOrder(omega_, order);
    applyOrder(force_, order);
    applyOrder(torque_, order);
    applyOrder(radius_, order);
    applyOrder(mass_, order);
    applyOrder(inertia_, order);
    applyOrder(typeId_, order);
    applyOrder(origId_, order);
}

void ParticleCloud::check() const
{
    const std::size_t n = position_.size();
    auto sizeCheck = [&](std::size_t s, const char* what)
    {
        if (s != n)
            throw FatalError("cloud " + name_ + ": " + what + " has " + std::to_string(s)
                             + " entries for " + std::to_string(n) + " particles");
    };
    sizeCheck(U_.size(), "U");
    sizeCheck(omega_.size(), "omega");
    sizeCheck(force_.size(), "force");
    sizeCheck(torque_.size(), "torque");
    sizeCheck(radius_.size(), "radius");
    sizeCheck(mass_.size(), "mass");
    sizeCheck(inertia_.size(), "inertia");
    sizeCheck(typeId_.size(), "typeId");
    sizeCheck(origId_.size(), "origId");

    std::unordered_set<label> ids;
    ids.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!(radius_[i] > 0) || !std::isfinite(radius_[i]))
            throw FatalError("cloud " + name_ + ": particle " + std::to_string(i)
                             + " has radius " + std::to_string(radius_[i]) + " (must be > 0)");
        if (typeId_[i] < 0
            || (!speciesNames_.empty() && std::size_t(typeId_[i]) >= speciesNames_.size()))
            throw FatalError("cloud " + name_ + ": particle " + std::to_string(i)
                             + " has typeId " + std::to_string(typeId_[i]) + " outside the "
                             + std::to_string(speciesNames_.size()) + " species");
        if (!ids.insert(origId_[i]).second)
            throw FatalError("cloud " + name_ + ": origId " + std::to_string(origId_[i])
                             + " appears twice");
    }
}

} // namespace packFoam
