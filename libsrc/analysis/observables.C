#include "observables.H"

#include <algorithm>
#include <cmath>

namespace packFoam
{

namespace
{

NeighbourList contactList(const ParticleCloud& c, const Box& box)
{
    NeighbourList list(0.01 * smallestRadius(c), 1.0, false);
    list.build(c, box);
    return list;
}

// Visits every listed pair with deltaN > 0: f(i, j, deltaN).
template<class F>
void forContacts(const ParticleCloud& c, const NeighbourList& list, F f)
{
    forEachListedPair(c, list, [&](std::size_t i, std::size_t j, std::size_t, const vector&, scalar r2) {
        const scalar s = c.radius()[i] + c.radius()[j];
        if (r2 < s * s) f(i, j, s - std::sqrt(r2));
    });
}

} // namespace

void Coordination::compute(const ParticleCloud& c, const AxisAlignedBox& region, const NeighbourList& list)
{
    const std::size_t n = c.size();
    nSpecies_ = std::max(1, int(c.nSpecies()));
    for (std::size_t p = 0; p < n; ++p) nSpecies_ = std::max(nSpecies_, int(c.typeId()[p]) + 1);
    const std::size_t S = std::size_t(nSpecies_);
    count_.assign(n, 0);
    std::vector<long> bySpecies(n * S, 0);
    forContacts(c, list, [&](std::size_t i, std::size_t j, scalar) {
        ++count_[i];
        ++count_[j];
        ++bySpecies[i * S + std::size_t(c.typeId()[j])];
        ++bySpecies[j * S + std::size_t(c.typeId()[i])];
    });
    n_ = ends_ = 0;
    na_.assign(S, 0);
    std::vector<long> sumAB(S * S, 0);
    for (std::size_t p = 0; p < n; ++p)
    {
        if (!region.contains(c.position()[p])) continue;
        const std::size_t a = std::size_t(c.typeId()[p]);
        ++n_;
        ++na_[a];
        ends_ += count_[p];
        for (std::size_t b = 0; b < S; ++b) sumAB[a * S + b] += bySpecies[p * S + b];
    }
    z_ = n_ > 0 ? scalar(ends_) / scalar(n_) : 0;
    zab_.assign(S * S, 0);
    for (std::size_t a = 0; a < S; ++a)
        for (std::size_t b = 0; b < S; ++b)
            zab_[a * S + b] = na_[a] > 0 ? scalar(sumAB[a * S + b]) / scalar(na_[a]) : 0;
}

void Coordination::compute(const ParticleCloud& c, const Box& box, const AxisAlignedBox& region)
{
    compute(c, region, contactList(c, box));
}

void EnergyAnalysis::compute(const ParticleCloud& c, const vector& gravity, const vector& floorPoint)
{
    Kt_ = Kr_ = Ug_ = 0;
    const std::size_t n = c.size();
    if (n == 0) return;
    const scalar g = gravity.norm();
    const vector up = g > 0 ? vector(-gravity / g) : vector::Zero();
    for (std::size_t p = 0; p < n; ++p)
    {
        const scalar m = c.mass()[p];
        Kt_ += 0.5 * m * c.U()[p].squaredNorm();
        Kr_ += 0.5 * c.inertia()[p] * c.omega()[p].squaredNorm();
        Ug_ += m * g * (c.position()[p] - floorPoint).dot(up);
    }
    Kt_ /= scalar(n);
    Kr_ /= scalar(n);
    Ug_ /= scalar(n);
}

void CohesionRatio::compute(const ParticleCloud& c, const vector& gravity, const CohesionField& field)
{
    zeta_ = zetaSum_ = meanF_ = meanW_ = 0;
    bonded_ = 0;
    const std::size_t n = c.size();
    if (n == 0 || field.force.size() != n) return;
    const scalar g = gravity.norm();
    scalar sumF = 0, sumM = 0, sumW = 0;
    for (std::size_t p = 0; p < n; ++p)
    {
        sumF += field.force[p].norm();
        sumM += field.magnitude[p];
        sumW += c.mass()[p] * g;
        if (field.magnitude[p] > 0) ++bonded_;
    }
    meanF_ = sumF / scalar(n);
    meanW_ = sumW / scalar(n);
    if (sumW > 0)
    {
        zeta_ = sumF / sumW;
        zetaSum_ = sumM / sumW;
    }
}

void ContactAnalysis::compute(const ParticleCloud& c, const Box& box, const NeighbourList& list)
{
    contacts_ = walls_ = 0;
    maxOverlap_ = 0;
    forContacts(c, list, [&](std::size_t i, std::size_t j, scalar d) {
        ++contacts_;
        maxOverlap_ = std::max(maxOverlap_, d / std::min(c.radius()[i], c.radius()[j]));
    });
    for (std::size_t p = 0; p < c.size(); ++p)
        for (int f = 0; f < 6; ++f)
        {
            if (!box.isWall(f)) continue;
            const int a = f / 2;
            const scalar h = f % 2 == 0 ? c.position()[p][a] - box.min()[a] : box.max()[a] - c.position()[p][a];
            const scalar R = c.radius()[p];
            if (h < R)
            {
                ++walls_;
                maxOverlap_ = std::max(maxOverlap_, (R - h) / R);
            }
        }
}

void ContactAnalysis::compute(const ParticleCloud& c, const Box& box) { compute(c, box, contactList(c, box)); }

} // namespace packFoam
