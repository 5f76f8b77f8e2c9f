// Pass 2 of the contact pass evaluates contacts `contactLanes` at a time: a batch's inputs
// are gathered into lane rows (one row per scalar input, one column per contact), then the
// contact model runs over the lanes in one loop that the compiler vectorises (the sub-models
// are branch-free, see mindlinDeresiewicz.H). A lane's result is bitwise that of the
// contact evaluated alone (IEEE square roots and divisions, no contraction), so results do
// not depend on the batching.
// The rows of a pair's parameters are generated from the sub-models' field lists
// (subModel.H: Coeffs::fields()), so every parameter reaches the kernel.
#pragma once

#include "contactModel.H"
#include "contactStatistics.H"
#include "particleCloud.H"

#include <cstddef>
#include <tuple>
#include <utility>

namespace packFoam
{

constexpr int contactLanes = 8;

using LaneRow = scalar[contactLanes];

// The fields of one parameter struct C in rows first, first + 1, ... (in fields() order).
template<class C>
struct CoefficientRows
{
    static constexpr int size = int(fieldCount<C>());
    using Index = std::make_index_sequence<fieldCount<C>()>;

    template<std::size_t... K>
    static PACKFOAM_INLINE void put(LaneRow* rows, int first, int l, const C& c, std::index_sequence<K...>)
    {
        constexpr auto f = C::fields();
        ((rows[first + int(K)][l] = c.*std::get<K>(f)), ...);
        (void)f;
    }
    template<std::size_t... K>
    static PACKFOAM_INLINE void take(C& c, const LaneRow* rows, int first, int l, std::index_sequence<K...>)
    {
        constexpr auto f = C::fields();
        ((c.*std::get<K>(f) = rows[first + int(K)][l]), ...);
        (void)f;
    }
    static PACKFOAM_INLINE void put(LaneRow* rows, int first, int l, const C& c) { put(rows, first, l, c, Index()); }
    static PACKFOAM_INLINE void take(C& c, const LaneRow* rows, int first, int l) { take(c, rows, first, l, Index()); }
};

// The rows of a contact's geometry (contact.H) and history, and of its results.
struct LaneLayout
{
    // Inputs: the contact geometry of contact.H, the history; the pair's parameters follow.
    enum { nx, ny, nz, deltaN, Ri, Rj, leverI, leverJ, effectiveRadius, vx, vy, vz, wix, wiy, wiz, wjx, wjy, wjz,
           Ii, Ij, si, sj, tx, ty, tz, nGeometry };
    // Outputs: force and torques, the new history, overlap / R, sliding (1) or not (0).
    enum { fx, fy, fz, tix, tiy, tiz, tjx, tjy, tjz, ox, oy, oz, ratio, slides, nOut };
};

// Lane rows of a model combination's contacts: the geometry rows, then the normal, tangential
// and rolling parameters of ContactCoefficients (contactModel.H).
template<class Coefficients>
struct LaneRows;

template<class Normal, class Tangential, class Rolling>
struct LaneRows<ContactCoefficients<Normal, Tangential, Rolling>> : LaneLayout
{
    using Coefficients = ContactCoefficients<Normal, Tangential, Rolling>;
    using NormalRows = CoefficientRows<typename Normal::Coeffs>;
    using TangentialRows = CoefficientRows<typename Tangential::Coeffs>;
    using RollingRows = CoefficientRows<typename Rolling::Coeffs>;
    static constexpr int normalRow = nGeometry;
    static constexpr int tangentialRow = normalRow + NormalRows::size;
    static constexpr int rollingRow = tangentialRow + TangentialRows::size;
    static constexpr int nIn = rollingRow + RollingRows::size;

    alignas(64) scalar in[nIn][contactLanes];
    alignas(64) scalar out[nOut][contactLanes];

    // A 3-vector in rows row, row + 1, row + 2 (x, y, z: consecutive above). Set component by
    // component: a whole-vector copy inside evaluateLanes is an aggregate copy, which stops GCC
    // from vectorising the loop.
    PACKFOAM_INLINE void put(int row, int l, const vector& v)
    {
        in[row][l] = v.x();
        in[row + 1][l] = v.y();
        in[row + 2][l] = v.z();
    }
    PACKFOAM_INLINE void take(vector& v, int row, int l) const
    {
        v.x() = in[row][l];
        v.y() = in[row + 1][l];
        v.z() = in[row + 2][l];
    }
    PACKFOAM_INLINE void give(int row, int l, const vector& v)
    {
        out[row][l] = v.x();
        out[row + 1][l] = v.y();
        out[row + 2][l] = v.z();
    }
    vector result(int row, int l) const { return vector(out[row][l], out[row + 1][l], out[row + 2][l]); }

    PACKFOAM_INLINE void setCoefficients(int l, const Coefficients& c)
    {
        NormalRows::put(in, normalRow, l, c.normal);
        TangentialRows::put(in, tangentialRow, l, c.tangential);
        RollingRows::put(in, rollingRow, l, c.rolling);
    }
    PACKFOAM_INLINE void takeCoefficients(Coefficients& c, int l) const
    {
        NormalRows::take(c.normal, in, normalRow, l);
        TangentialRows::take(c.tangential, in, tangentialRow, l);
        RollingRows::take(c.rolling, in, rollingRow, l);
    }
};

// The contact model on every lane. GCC vectorises this loop (8 lanes of AVX-512, or 2 x 4 of
// AVX2) with `-fno-math-errno` and EIGEN_UNALIGNED_VECTORIZE=0 (CMakeLists.txt). Not `omp
// simd`: it turns the Eigen locals into per-lane arrays that have no vector type.
template<class Model>
PACKFOAM_INLINE void evaluateLanes(const Model& model, LaneRows<typename Model::Coefficients>& rows, scalar dt)
{
    using L = LaneRows<typename Model::Coefficients>;
    auto& in = rows.in;
    auto& out = rows.out;
#pragma GCC ivdep
    for (int l = 0; l < contactLanes; ++l)
    {
        ContactGeometry g;
        rows.take(g.n, L::nx, l);
        g.deltaN = in[L::deltaN][l];
        g.Ri = in[L::Ri][l];
        g.Rj = in[L::Rj][l];
        g.leverI = in[L::leverI][l];
        g.leverJ = in[L::leverJ][l];
        g.effectiveRadius = in[L::effectiveRadius][l];
        rows.take(g.vij, L::vx, l);
        rows.take(g.omegaI, L::wix, l);
        rows.take(g.omegaJ, L::wjx, l);
        g.inertiaI = in[L::Ii][l];
        g.inertiaJ = in[L::Ij][l];
        g.inverseSpinI = in[L::si][l];
        g.inverseSpinJ = in[L::sj][l];
        typename Model::Coefficients pc;
        rows.takeCoefficients(pc, l);
        vector deltaT;
        rows.take(deltaT, L::tx, l);
        const ContactResult r = model.compute(pc, g, dt, deltaT);
        rows.give(L::ox, l, deltaT);
        rows.give(L::fx, l, r.forceOnI);
        rows.give(L::tix, l, r.torqueOnI);
        rows.give(L::tjx, l, r.torqueOnJ);
        // overlap over the smaller radius (a wall, Rj = 0: over Ri)
        const scalar smaller = g.Rj > 0 && g.Rj < g.Ri ? g.Rj : g.Ri;
        out[L::ratio][l] = g.deltaN / smaller;
        out[L::slides][l] = r.sliding ? 1 : 0;
    }
}

// Statistics of the used lanes; `particleOf(l)` is the particle to name for the largest overlap.
template<class Rows, class ParticleOf>
PACKFOAM_INLINE void countLanes(const Rows& rows, int used, const ParticleCloud& c, ContactStatistics& stats,
                                ParticleOf&& particleOf)
{
    for (int l = 0; l < used; ++l)
    {
        stats.sliding += rows.out[LaneLayout::slides][l] > 0 ? 1 : 0;
        if (rows.out[LaneLayout::ratio][l] > stats.maxOverlapRatio)
        {
            stats.maxOverlapRatio = rows.out[LaneLayout::ratio][l];
            stats.maxOverlapParticle = c.origId()[particleOf(l)];
        }
    }
}

} // namespace packFoam
