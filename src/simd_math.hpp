// Internal: the elementary functions of the SIMD kernels (the analytic lanes and the exact
// model's integrands), one policy for every instruction set, so that the choice of a
// function source is made in one place. Included inside the including file's own
// namespace (MIDAIR_SIMD_NS, see batch_isa.inc).
//
// Sources, per function (docs/performance.md has the measurements behind the choice):
//  * xsimd 8.1: sqrt, sincos, the analytic lanes' log1p (0.8 ulp against libmvec's 1.9),
//    and everything when built without libmvec (-DMIDAIR_LIBMVEC=OFF or an older glibc);
//  * glibc's vector math library libmvec (glibc >= 2.35: _ZGVbN2v_ names for SSE2,
//    _ZGVdN4v_ for AVX2, _ZGVeN8v_ for AVX-512): atan, atanh, atan2, asinh, and log1p_fast
//    (the exact model's integrands, two rare branches of the analytic lanes), each
//    1.8-2.7x faster than xsimd's
//    (bench/simd_functions.cpp; docs/performance.md has the table);
//  * lookup16, a table row's entry per lane for the analytic kernel's tabled F(m): one
//    vpermt2pd on AVX-512. Without AVX-512 it would be a gather (AVX2: measured 0.99x on
//    mixed lanes, 1.03-1.05x on coherent ones), so SSE2 and AVX2 keep F's branches.
// tests/test_batch.cpp and tests/test_exact.cpp hold every lane against the scalar code
// and the high-precision references on every instruction set.
#pragma once

#include <xsimd/xsimd.hpp>

#include <immintrin.h>

#include <utility>

namespace midair::detail::MIDAIR_SIMD_NS {

#if defined(MIDAIR_HAVE_LIBMVEC)
// The vector-ABI names of glibc's libmvec for this translation unit's vector width.
#if defined(__AVX512F__)
#define MIDAIR_MVEC(name, n) _ZGVeN8##n##_##name
using mvec_reg = __m512d;
#elif defined(__AVX2__)
#define MIDAIR_MVEC(name, n) _ZGVdN4##n##_##name
using mvec_reg = __m256d;
#else
#define MIDAIR_MVEC(name, n) _ZGVbN2##n##_##name
using mvec_reg = __m128d;
#endif
extern "C" {
mvec_reg MIDAIR_MVEC(log1p, v)(mvec_reg);
mvec_reg MIDAIR_MVEC(atan, v)(mvec_reg);
mvec_reg MIDAIR_MVEC(atanh, v)(mvec_reg);
mvec_reg MIDAIR_MVEC(asinh, v)(mvec_reg);
mvec_reg MIDAIR_MVEC(atan2, vv)(mvec_reg, mvec_reg);
}
#endif

/// The kernels' calls on a batch B: masks are batch_bool, a switch is select().
template <class B>
struct SimdMath {
    using mask = typename B::batch_bool_type;
    static bool any(const mask& m) { return xsimd::any(m); }
    static bool all(const mask& m) { return xsimd::all(m); }
    static B sel(const mask& m, const B& a, const B& b) { return xsimd::select(m, a, b); }
    static B abs(const B& x) { return xsimd::abs(x); }
    static B max(const B& a, const B& b) { return xsimd::max(a, b); }
    static B min(const B& a, const B& b) { return xsimd::min(a, b); }
    static B sqrt(const B& x) { return xsimd::sqrt(x); }
#if defined(__AVX512F__)
    /// row[i] on each lane, i the low four bits of yi's representation (yi = 2^52 + i): one
    /// vpermt2pd from the row's 16 entries, so the analytic kernel's F takes its tabled form
    static constexpr bool per_lane_tables = B::size == 8;
    static B lookup16(const double* row, const B& yi) {
        return B(_mm512_permutex2var_pd(_mm512_load_pd(row), _mm512_castpd_si512(yi), _mm512_load_pd(row + 8)));
    }
#else
    static constexpr bool per_lane_tables = false;
    static B lookup16(const double*, const B&);  // not used without AVX-512
#endif
    static std::pair<B, B> sincos(const B& x) { return xsimd::sincos(x); }
    /// xsimd's log1p (0.8 ulp) where a result inherits the call's ulps (the analytic lanes)
    static B log1p(const B& x) { return xsimd::log1p(x); }
#if defined(MIDAIR_HAVE_LIBMVEC)
    /// libmvec's log1p (up to 2 ulp, about 2.7x as fast) where no result inherits the call's
    /// ulps: inside a quadrature's integrand, where the rule averages the calls' rounding
    /// (the exact model), and the analytic lanes' rarer branches whose every output's worst
    /// error against scalar and the 80-digit reference was measured unchanged with it (the
    /// realR roots' G and F near m = -1; tests/test_batch.cpp)
    static B log1p_fast(const B& x) { return B(MIDAIR_MVEC(log1p, v)(x)); }
    static B atan(const B& x) { return B(MIDAIR_MVEC(atan, v)(x)); }
    static B atanh(const B& x) { return B(MIDAIR_MVEC(atanh, v)(x)); }
    static B asinh(const B& x) { return B(MIDAIR_MVEC(asinh, v)(x)); }
    static B atan2(const B& y, const B& x) { return B(MIDAIR_MVEC(atan2, vv)(y, x)); }
#else
    static B log1p_fast(const B& x) { return xsimd::log1p(x); }
    static B atan(const B& x) { return xsimd::atan(x); }
    static B atanh(const B& x) { return xsimd::atanh(x); }
    static B asinh(const B& x) { return xsimd::asinh(x); }
    static B atan2(const B& y, const B& x) { return xsimd::atan2(y, x); }
#endif
};

}  // namespace midair::detail::MIDAIR_SIMD_NS
