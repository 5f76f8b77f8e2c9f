// A value per species pair and per species-wall contact, precomputed at start-up so that a
// pair loop only indexes a table (typeI * nTypes + typeJ). One template for every table:
// the contact sub-models' parameters (contactModel.H) and the cohesion strengths
// (lennardJonesGap.H).
#pragma once

#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

namespace packFoam
{

template<class T>
struct TypePairTable
{
    int nTypes = 0;
    std::vector<T> pair; // nTypes x nTypes, symmetric
    std::vector<T> wall; // nTypes

    const T& between(int ti, int tj) const { return pair[std::size_t(ti * nTypes + tj)]; }
    const T& withWall(int ti) const { return wall[std::size_t(ti)]; }

    // Every entry `value` (n types).
    static TypePairTable uniform(int n, const T& value)
    {
        TypePairTable t;
        t.nTypes = n;
        t.pair.assign(std::size_t(n * n), value);
        t.wall.assign(std::size_t(n), value);
        return t;
    }
    // The table of f(entry), same layout.
    template<class F>
    auto map(F&& f) const
    {
        TypePairTable<std::decay_t<decltype(f(std::declval<const T&>()))>> t;
        t.nTypes = nTypes;
        for (const T& v : pair) t.pair.push_back(f(v));
        for (const T& v : wall) t.wall.push_back(f(v));
        return t;
    }
};

} // namespace packFoam
