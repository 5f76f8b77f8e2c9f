// The kernel of the cohesion pass (cohesionForces.H): Eq 9's force over distance for
// `cohesionLaneCount` listed pairs of one particle at a time, in one loop that GCC
// vectorises (the gathers of the partners' positions and radii included).
//
// With x^2 = sigma^2 / r^2 and the pair's strength C = 24 eps / sigma^2 (computed at list
// build),
//   F / r = C x^8 (2 x^6 - 1)                      (Eq 9 divided by r; lennardJonesGap.H)
// for Ri + Rj < r < rc, zero elsewhere; with cutoffTreatment shiftedForce F(rc) / r is
// subtracted, F(rc) = C sigma (sigma / rc)^7 (2 (sigma / rc)^6 - 1). The gap test is a
// select, not a branch, and a lane outside the range gives an exact zero (never a NaN: its
// r^2 is replaced by 1 before the division). One division per pair; a square root only for
// shiftedForce and for the |F| sums a sample asks for. IEEE division and square root, no
// contraction (CMakeLists.txt: -ffp-contract=off): each lane's result is bitwise that of the
// same pair evaluated alone (`CohesionLaw::forceOverDistance`), so results do not depend on
// the batching.
#pragma once

#include "lennardJonesGap.H"
#include "primitives.H"

#include <cmath>
#include <cstddef>
#include <vector>

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#define PACKFOAM_COHESION_AVX512 1
#endif

namespace packFoam
{

constexpr int cohesionLaneCount = 8;

// The constants of Eq 9's law shared by every pair.
struct CohesionLaw
{
    scalar sigmaFactor2;  // (sigma / (Ri + Rj))^2
    scalar cutoff;        // rc / (Ri + Rj)
    scalar shiftFactor;   // F(rc) / (C (Ri + Rj)) for shiftedForce

    explicit CohesionLaw(const LennardJonesGap& lj)
    : sigmaFactor2(LennardJonesGap::sigmaFactor() * LennardJonesGap::sigmaFactor()), cutoff(lj.cutoff)
    {
        const scalar xc = LennardJonesGap::sigmaFactor() / lj.cutoff; // sigma / rc
        const scalar xc6 = std::pow(xc, 6);
        shiftFactor = LennardJonesGap::sigmaFactor() * std::pow(xc, 7) * (2 * xc6 - 1);
    }

    // F / r of one pair at squared distance r2 (radius sum sumR, strength C); `active` 1 in
    // the gap range, `force2` |F|^2, `magnitude` |F| (if asked for).
    template<bool Shifted, bool Magnitude>
    PACKFOAM_INLINE scalar forceOverDistance(scalar r2, scalar sumR, scalar strength, scalar& active,
                                             scalar& force2, scalar& magnitude) const
    {
        const scalar rc = cutoff * sumR;
        const bool in = (r2 > sumR * sumR) & (r2 < rc * rc) & (strength > 0);
        const scalar r2s = in ? r2 : scalar(1);
        const scalar sigma2 = sigmaFactor2 * sumR * sumR;
        const scalar x2 = sigma2 / r2s, x6 = x2 * x2 * x2;
        scalar FoverR = strength * x6 * x2 * (2 * x6 - 1);
        if constexpr (Shifted) FoverR -= strength * shiftFactor * sumR / std::sqrt(r2s);
        FoverR = in ? FoverR : scalar(0);
        active = in ? scalar(1) : scalar(0);
        force2 = FoverR * FoverR * r2s;
        if constexpr (Magnitude) magnitude = std::abs(FoverR) * std::sqrt(r2s);
        else magnitude = 0;
        return FoverR;
    }
};

// |d|^2 associated as Eigen's squaredNorm of a 3-vector, x^2 + (y^2 + z^2), so that the
// lanes, the scalar path and the other passes give the same bits.
PACKFOAM_INLINE scalar squaredLength(scalar x, scalar y, scalar z) { return x * x + (y * y + z * z); }

// d = ri - rj, minus the pair's periodic shift.
template<bool Periodic>
PACKFOAM_INLINE vector separationOf(const vector* x, const vector* shift, std::size_t i, std::size_t j, std::size_t k)
{
    vector d = x[i] - x[j];
    if constexpr (Periodic) d -= shift[k];
    return d;
}

// The results of one batch: the force on the lower particle i (F/r d) per lane, |F|^2, |F|
// (Magnitude only) and 1 for a pair in the gap range.
struct CohesionLanes
{
    alignas(64) scalar fx[cohesionLaneCount];
    alignas(64) scalar fy[cohesionLaneCount];
    alignas(64) scalar fz[cohesionLaneCount];
    alignas(64) scalar force2[cohesionLaneCount];
    alignas(64) scalar magnitude[cohesionLaneCount];
    alignas(64) scalar active[cohesionLaneCount];
    // Across batches (order-free: a maximum and a count): the largest |F|^2 and the number of
    // pairs in range per lane.
    alignas(64) scalar maxForce2[cohesionLaneCount];
    alignas(64) scalar activeCount[cohesionLaneCount];
};

// The sum of a[0 .. n) in four interleaved partial sums (a[q] goes to sum q mod 4), then
// (s0 + s1) + (s2 + s3): a fixed order for given values, four adds in flight instead of one
// chain.
PACKFOAM_INLINE scalar interleavedSum(const scalar* a, int n)
{
    scalar s[4] = {0, 0, 0, 0};
    int q = 0;
    for (; q + 4 <= n; q += 4)
        for (int l = 0; l < 4; ++l) s[l] += a[q + l];
    for (int l = 0; q + l < n; ++l) s[l] += a[q + l];
    return (s[0] + s[1]) + (s[2] + s[3]);
}

// Pairs k0, k0 + 1, ..., k0 + used - 1 of particle i (used <= cohesionLaneCount). `partner`
// and `strength` are padded with cohesionLaneCount entries past the last pair
// (CohesionWorkspace), so all lanes load straight from them; a lane past `used` reads some
// valid particle and gets strength 0: outside the range, exact zeros.
template<bool Periodic, bool Shifted, bool Magnitude>
PACKFOAM_INLINE void evaluateCohesionLanes(const CohesionLaw& law, const vector* x, const scalar* R,
                                           const int* partner, const vector* shift, const scalar* strength,
                                           std::size_t i, std::size_t k0, int used, CohesionLanes& out)
{
    constexpr int lanes = cohesionLaneCount;
    alignas(64) scalar sx[lanes], sy[lanes], sz[lanes];
    if constexpr (Periodic)
    {
        for (int l = 0; l < lanes; ++l)
        {
            const std::size_t k = k0 + std::size_t(l < used ? l : 0);
            sx[l] = shift[k].x();
            sy[l] = shift[k].y();
            sz[l] = shift[k].z();
        }
    }
    const int* j = partner + k0;
    alignas(64) scalar C[lanes]; // the strengths, zero past `used` (loads are padded: no branch)
    for (int l = 0; l < lanes; ++l)
    {
        const scalar loaded = strength[k0 + std::size_t(l)];
        C[l] = l < used ? loaded : scalar(0);
    }
    const scalar xi = x[i].x(), yi = x[i].y(), zi = x[i].z(), Ri = R[i];
    // The positions as plain doubles (x, y, z per particle, packed): GCC gathers from a
    // double array, not through Eigen's coefficient access.
    static_assert(sizeof(vector) == 3 * sizeof(scalar), "vector must be three packed doubles");
    const scalar* X = x->data();
#pragma GCC ivdep
    for (int l = 0; l < lanes; ++l)
    {
        const int jl = j[l];
        scalar dx = xi - X[3 * jl];
        scalar dy = yi - X[3 * jl + 1];
        scalar dz = zi - X[3 * jl + 2];
        if constexpr (Periodic)
        {
            dx -= sx[l];
            dy -= sy[l];
            dz -= sz[l];
        }
        const scalar r2 = squaredLength(dx, dy, dz);
        scalar active, force2, magnitude;
        const scalar FoverR =
            law.forceOverDistance<Shifted, Magnitude>(r2, Ri + R[jl], C[l], active, force2, magnitude);
        out.fx[l] = FoverR * dx;
        out.fy[l] = FoverR * dy;
        out.fz[l] = FoverR * dz;
        out.force2[l] = force2;
        out.magnitude[l] = magnitude;
        out.active[l] = active;
        out.maxForce2[l] = out.maxForce2[l] > force2 ? out.maxForce2[l] : force2;
        out.activeCount[l] += active;
    }
}

// What the per-particle loop reads: the cloud's positions and radii, the same packed as
// x, y, z, R (packPositions), and the workspace's padded partners and strengths.
struct CohesionInputs
{
    const vector* x;
    const scalar* R;
    const scalar* packed;
    const int* partner;
    const vector* shift;
    const scalar* strength;
};

inline void packPositions(const std::vector<vector>& x, const std::vector<scalar>& R, std::vector<scalar>& packed)
{
    packed.resize(4 * x.size());
    for (std::size_t p = 0; p < x.size(); ++p)
    {
        packed[4 * p] = x[p].x();
        packed[4 * p + 1] = x[p].y();
        packed[4 * p + 2] = x[p].z();
        packed[4 * p + 3] = R[p];
    }
}

// A particle's pairs in the gap range, compacted in ascending partner order (room for the
// most pairs one particle holds, plus a batch).
struct CohesionCompacted
{
    std::vector<scalar> fx, fy, fz, magnitude;
    explicit CohesionCompacted(std::size_t maxPairs)
    : fx(maxPairs + 2 * cohesionLaneCount), fy(fx.size()), fz(fx.size()), magnitude(fx.size())
    {}
};

// Pairs [k0, k1) of particle i: each partner j < end gets -F at once in its accumulator
// A[4 j .. 4 j + 3] = (Fx, Fy, Fz, -sum |F|) (its sum runs one pair at a time, in ascending
// owner order); a partner beyond `end` is another thread's and is skipped. The
// pairs in the gap range are compacted into `own` for i's sum. Returns their number.
// Portable: the vectorised lanes above.
template<bool Periodic, bool Shifted, bool Magnitude>
PACKFOAM_INLINE int cohesionPairsOfPortable(const CohesionLaw& law, const CohesionInputs& in, std::size_t i, int k0,
                                            int k1, std::size_t end, scalar* A, CohesionLanes& lanes,
                                            CohesionCompacted& own)
{
    int nActive = 0;
    for (int kb = k0; kb < k1; kb += cohesionLaneCount)
    {
        const int used = k1 - kb < cohesionLaneCount ? k1 - kb : cohesionLaneCount;
        evaluateCohesionLanes<Periodic, Shifted, Magnitude>(law, in.x, in.R, in.partner, in.shift, in.strength, i,
                                                            std::size_t(kb), used, lanes);
        for (int l = 0; l < used; ++l)
        {
            const std::size_t j = std::size_t(in.partner[kb + l]);
            if (j < end) // beyond `end`: another thread's particle
            {
                scalar* a = A + 4 * j;
                a[0] -= lanes.fx[l];
                a[1] -= lanes.fy[l];
                a[2] -= lanes.fz[l];
                if constexpr (Magnitude) a[3] -= lanes.magnitude[l];
            }
            own.fx[std::size_t(nActive)] = lanes.fx[l]; // branch-free compaction
            own.fy[std::size_t(nActive)] = lanes.fy[l];
            own.fz[std::size_t(nActive)] = lanes.fz[l];
            if constexpr (Magnitude) own.magnitude[std::size_t(nActive)] = lanes.magnitude[l];
            nActive += int(lanes.active[l]);
        }
    }
    return nActive;
}

#ifdef PACKFOAM_COHESION_AVX512
// The same with AVX-512VL intrinsics on 4-lane (256-bit) vectors: a partner's x, y, z, R come
// in one load from the packed copy and are transposed (no emulated gather), the gap test is a
// mask, and the compaction is `vcompresspd` in a register. The arithmetic is CohesionLaw's,
// operation for operation (same association, IEEE division and square root), so the bits
// are the portable path's (tested).
struct CohesionAvx4
{
    __m256d Fx, Fy, Fz, Fm; // force on the first particle (F/r d), |F| (Magnitude only)
    __m256d force2;
    __mmask8 inRange;
};

// Particle i (x, y, z, R broadcast in xi..Ri) against the 4 particles j[0..3] with strengths
// C[0..used) (both padded past `used`).
template<bool Shifted, bool Magnitude>
PACKFOAM_INLINE CohesionAvx4 cohesionAvx4(const CohesionLaw& law, const scalar* P, __m256d xi, __m256d yi, __m256d zi,
                                          __m256d Ri, const int* j, const scalar* C4, int used)
{
    const __m256d one = _mm256_set1_pd(1), zero = _mm256_setzero_pd();
    const __m256d p0 = _mm256_loadu_pd(P + 4 * std::size_t(j[0]));
    const __m256d p1 = _mm256_loadu_pd(P + 4 * std::size_t(j[1]));
    const __m256d p2 = _mm256_loadu_pd(P + 4 * std::size_t(j[2]));
    const __m256d p3 = _mm256_loadu_pd(P + 4 * std::size_t(j[3]));
    const __m256d t0 = _mm256_unpacklo_pd(p0, p1), t1 = _mm256_unpackhi_pd(p0, p1); // x0 x1 z0 z1, y0 y1 R0 R1
    const __m256d t2 = _mm256_unpacklo_pd(p2, p3), t3 = _mm256_unpackhi_pd(p2, p3);
    const __m256d xj = _mm256_permute2f128_pd(t0, t2, 0x20), zj = _mm256_permute2f128_pd(t0, t2, 0x31);
    const __m256d yj = _mm256_permute2f128_pd(t1, t3, 0x20), Rj = _mm256_permute2f128_pd(t1, t3, 0x31);
    const __m256d dx = _mm256_sub_pd(xi, xj), dy = _mm256_sub_pd(yi, yj), dz = _mm256_sub_pd(zi, zj);
    // squaredLength: x^2 + (y^2 + z^2)
    const __m256d r2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_add_pd(_mm256_mul_pd(dy, dy), _mm256_mul_pd(dz, dz)));
    const __m256d sumR = _mm256_add_pd(Ri, Rj);
    const __m256d C = _mm256_maskz_loadu_pd(__mmask8((1u << used) - 1u), C4);
    const __m256d rc = _mm256_mul_pd(_mm256_set1_pd(law.cutoff), sumR);
    CohesionAvx4 out;
    out.inRange = _mm256_cmp_pd_mask(r2, _mm256_mul_pd(sumR, sumR), _CMP_GT_OQ) &
                  _mm256_cmp_pd_mask(r2, _mm256_mul_pd(rc, rc), _CMP_LT_OQ) & _mm256_cmp_pd_mask(C, zero, _CMP_GT_OQ);
    const __m256d r2s = _mm256_mask_blend_pd(out.inRange, one, r2);
    const __m256d sigma2 = _mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(law.sigmaFactor2), sumR), sumR);
    const __m256d x2 = _mm256_div_pd(sigma2, r2s);
    const __m256d x6 = _mm256_mul_pd(_mm256_mul_pd(x2, x2), x2);
    __m256d FoverR =
        _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(C, x6), x2), _mm256_sub_pd(_mm256_mul_pd(_mm256_set1_pd(2), x6), one));
    if constexpr (Shifted)
        FoverR = _mm256_sub_pd(FoverR, _mm256_div_pd(_mm256_mul_pd(_mm256_mul_pd(C, _mm256_set1_pd(law.shiftFactor)), sumR),
                                                     _mm256_sqrt_pd(r2s)));
    FoverR = _mm256_maskz_mov_pd(out.inRange, FoverR);
    out.force2 = _mm256_mul_pd(_mm256_mul_pd(FoverR, FoverR), r2s);
    out.Fx = _mm256_mul_pd(FoverR, dx);
    out.Fy = _mm256_mul_pd(FoverR, dy);
    out.Fz = _mm256_mul_pd(FoverR, dz);
    out.Fm = zero;
    if constexpr (Magnitude) out.Fm = _mm256_mul_pd(_mm256_andnot_pd(_mm256_set1_pd(-0.0), FoverR), _mm256_sqrt_pd(r2s));
    return out;
}

// The four lanes as (Fx, Fy, Fz, w) 4-vectors, w from W.
PACKFOAM_INLINE void transposeLanes(__m256d Fx, __m256d Fy, __m256d Fz, __m256d W, __m256d lane[4])
{
    const __m256d a0 = _mm256_unpacklo_pd(Fx, Fy), a1 = _mm256_unpackhi_pd(Fx, Fy); // x0 y0 x2 y2, x1 y1 x3 y3
    const __m256d b0 = _mm256_unpacklo_pd(Fz, W), b1 = _mm256_unpackhi_pd(Fz, W);
    lane[0] = _mm256_permute2f128_pd(a0, b0, 0x20);
    lane[1] = _mm256_permute2f128_pd(a1, b1, 0x20);
    lane[2] = _mm256_permute2f128_pd(a0, b0, 0x31);
    lane[3] = _mm256_permute2f128_pd(a1, b1, 0x31);
}

template<bool Shifted, bool Magnitude>
PACKFOAM_INLINE int cohesionPairsOfAvx512(const CohesionLaw& law, const CohesionInputs& in, std::size_t i, int k0,
                                          int k1, std::size_t end, scalar* A, CohesionLanes& lanes,
                                          CohesionCompacted& own)
{
    const scalar* P = in.packed;
    const __m256d xi = _mm256_set1_pd(P[4 * i]), yi = _mm256_set1_pd(P[4 * i + 1]);
    const __m256d zi = _mm256_set1_pd(P[4 * i + 2]), Ri = _mm256_set1_pd(P[4 * i + 3]);
    __m256d maxForce2 = _mm256_loadu_pd(lanes.maxForce2);
    __m256d count = _mm256_loadu_pd(lanes.activeCount);
    const __m256d one = _mm256_set1_pd(1);
    int nActive = 0;
    for (int kb = k0; kb < k1; kb += 4)
    {
        const int used = k1 - kb < 4 ? k1 - kb : 4;
        const int* j = in.partner + kb;
        const CohesionAvx4 f = cohesionAvx4<Shifted, Magnitude>(law, P, xi, yi, zi, Ri, j, in.strength + kb, used);
        maxForce2 = _mm256_max_pd(maxForce2, f.force2);
        count = _mm256_add_pd(count, _mm256_maskz_mov_pd(f.inRange, one));
        // The partners' sums: each lane's (Fx, Fy, Fz, |F|) as one 4-vector, subtracted from
        // the partner's accumulator in one operation (the 4th entry sums -|F|).
        __m256d lane[4];
        transposeLanes(f.Fx, f.Fy, f.Fz, f.Fm, lane);
        for (int l = 0; l < used; ++l)
        {
            const std::size_t jl = std::size_t(j[l]);
            // A partner beyond `end` is another thread's (a branch: a shared spare slot would
            // chain every such update through one memory location).
            if (jl >= end) continue;
            scalar* a = A + 4 * jl;
            _mm256_storeu_pd(a, _mm256_sub_pd(_mm256_loadu_pd(a), lane[l]));
        }
        _mm256_storeu_pd(own.fx.data() + nActive, _mm256_maskz_compress_pd(f.inRange, f.Fx));
        _mm256_storeu_pd(own.fy.data() + nActive, _mm256_maskz_compress_pd(f.inRange, f.Fy));
        _mm256_storeu_pd(own.fz.data() + nActive, _mm256_maskz_compress_pd(f.inRange, f.Fz));
        if constexpr (Magnitude)
            _mm256_storeu_pd(own.magnitude.data() + nActive, _mm256_maskz_compress_pd(f.inRange, f.Fm));
        nActive += __builtin_popcount(unsigned(f.inRange));
    }
    // The per-lane maxima and counts are order-free (lanes 0-3 of the 8).
    _mm256_storeu_pd(lanes.maxForce2, maxForce2);
    _mm256_storeu_pd(lanes.activeCount, count);
    return nActive;
}

// Particle p's pairs as the higher index with the `count` owners o[0..count) (ascending, padded
// with p itself: r = 0, outside the range), strengths C (padded with 0): added to p's
// accumulator one pair at a time, in that order. The force on p evaluated from p's side is
// bitwise minus the force on the owner (the separation's components are exact negatives), so
// this adds what the owner's thread subtracts in the one-thread order.
template<bool Shifted, bool Magnitude>
PACKFOAM_INLINE void cohesionReverseOfAvx512(const CohesionLaw& law, const scalar* P, std::size_t p, const int* o,
                                             const scalar* C, int count, scalar* A)
{
    const __m256d xi = _mm256_set1_pd(P[4 * p]), yi = _mm256_set1_pd(P[4 * p + 1]);
    const __m256d zi = _mm256_set1_pd(P[4 * p + 2]), Ri = _mm256_set1_pd(P[4 * p + 3]);
    const __m256d signMask = _mm256_set1_pd(-0.0);
    __m256d acc = _mm256_loadu_pd(A + 4 * p);
    for (int q = 0; q < count; q += 4)
    {
        const int used = count - q < 4 ? count - q : 4;
        const CohesionAvx4 f = cohesionAvx4<Shifted, Magnitude>(law, P, xi, yi, zi, Ri, o + q, C + q, used);
        __m256d lane[4];
        transposeLanes(f.Fx, f.Fy, f.Fz, _mm256_xor_pd(f.Fm, signMask), lane); // w: -|F|
        for (int l = 0; l < used; ++l) acc = _mm256_add_pd(acc, lane[l]);
    }
    _mm256_storeu_pd(A + 4 * p, acc);
}
#endif

template<bool Periodic, bool Shifted, bool Magnitude>
PACKFOAM_INLINE int cohesionPairsOf(const CohesionLaw& law, const CohesionInputs& in, std::size_t i, int k0, int k1,
                                    std::size_t end, scalar* A, CohesionLanes& lanes, CohesionCompacted& own)
{
#ifdef PACKFOAM_COHESION_AVX512
    if constexpr (!Periodic) return cohesionPairsOfAvx512<Shifted, Magnitude>(law, in, i, k0, k1, end, A, lanes, own);
#endif
    return cohesionPairsOfPortable<Periodic, Shifted, Magnitude>(law, in, i, k0, k1, end, A, lanes, own);
}

} // namespace packFoam
