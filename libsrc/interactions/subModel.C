#include "subModel.H"
#include "dictionary.H"

#include <cmath>
#include <utility>

namespace packFoam
{

ContactPairs::ContactPairs(std::vector<std::string> names, std::vector<Material> materials,
                           std::vector<scalar> meanRadius, const Material* wallMaterial, const Dictionary* pairs)
: names_(std::move(names)), materials_(std::move(materials)), meanRadius_(std::move(meanRadius)),
  haveWallMaterial_(wallMaterial != nullptr), pairs_(pairs)
{
    if (wallMaterial) wallMaterial_ = *wallMaterial;
}

scalar ContactPairs::mass(int s) const
{
    return materials_[std::size_t(s)].rho * 4.0 / 3.0 * pi * std::pow(meanRadius_[std::size_t(s)], 3);
}

namespace
{
const Dictionary* pairOverride(const Dictionary* pairs, const std::string& a, const std::string& b)
{
    if (!pairs) return nullptr;
    if (const Dictionary* d = pairs->findDict(a + "-" + b)) return d;
    return pairs->findDict(b + "-" + a);
}
} // namespace

ContactPair ContactPairs::between(int i, int j) const
{
    ContactPair p;
    p.name = names_[std::size_t(i)] + "-" + names_[std::size_t(j)];
    p.a = &materials_[std::size_t(i)];
    p.b = &materials_[std::size_t(j)];
    const scalar Ri = meanRadius_[std::size_t(i)], Rj = meanRadius_[std::size_t(j)];
    const scalar mi = mass(i), mj = mass(j);
    p.R = Ri * Rj / (Ri + Rj);
    p.m = mi * mj / (mi + mj);
    p.override = pairOverride(pairs_, names_[std::size_t(i)], names_[std::size_t(j)]);
    return p;
}

ContactPair ContactPairs::withWall(int i) const
{
    ContactPair p;
    p.name = names_[std::size_t(i)] + "-wall";
    p.a = &materials_[std::size_t(i)];
    p.b = haveWallMaterial_ ? &wallMaterial_ : &materials_[std::size_t(i)];
    p.R = meanRadius_[std::size_t(i)];
    p.m = mass(i);
    p.wall = true;
    p.override = pairOverride(pairs_, names_[std::size_t(i)], "wall");
    return p;
}

ContactPair ContactPairs::reference(const Dictionary& r) const
{
    int a = 0, b = 0;
    if (r.found("pair"))
    {
        const auto pr = r.get<std::vector<std::string>>("pair");
        auto index = [&](const std::string& nm) {
            if (nm == "wall") return -1;
            for (int k = 0; k < nTypes(); ++k)
                if (names_[std::size_t(k)] == nm) return k;
            r.fail("pair", "unknown species '" + nm + "' in the reference pair");
        };
        if (pr.size() != 2) r.fail("pair", "expected two species, e.g. (large large) or (small wall)");
        a = index(pr[0]);
        b = index(pr[1]);
        if (a < 0) std::swap(a, b);
        if (a < 0) r.fail("pair", "a reference pair needs at least one species");
    }
    ContactPair p = b < 0 ? withWall(a) : between(a, b);
    p.override = nullptr;
    return p;
}

} // namespace packFoam
