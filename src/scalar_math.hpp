// Internal: the calls of the analytic kernel (src/analytic_kernel.hpp) and of the exact
// model's integrands (src/exact_integrand.hpp) on double: an ordinary if/else for their
// masks, libm for their functions. The scalar instantiation of both.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#define MIDAIR_SIMD_NS scalar_kernel
#include "analytic_kernel.hpp"
#include "exact_integrand.hpp"

namespace midair::detail {

/// On any floating type T (double for the library; tests/test_analytic_reference.cpp runs
/// the analytic kernel on long double as a higher-precision evaluation of the same formulas).
template <class T>
struct ScalarMathOf {
    using mask = bool;
    static bool any(bool m) { return m; }
    static bool all(bool m) { return m; }
    static T sel(bool m, T a, T b) { return m ? a : b; }
    static T abs(T x) { return std::fabs(x); }
    static T max(T a, T b) { return std::max(a, b); }
    static T min(T a, T b) { return std::min(a, b); }
    /// F(m) of the analytic kernel by its table on double (0.97-0.98x the scalar kernel's
    /// time against the branches, bench/kernel_ab_scalar.cpp); by the branches on long
    /// double, whose closed forms keep its extra bits (the tests' reference evaluation)
    static constexpr bool per_lane_tables = std::is_same_v<T, double>;
    static T lookup16(const double* row, T yi) {  // row[i], i the low four bits of yi = 2^52 + i
        const double d = double(yi);
        std::uint64_t bits;
        std::memcpy(&bits, &d, sizeof bits);  // (no std::bit_cast in the web build's libc++ 14)
        return row[bits & 15];
    }
    static T sqrt(T x) { return std::sqrt(x); }
    static std::pair<T, T> sincos(T x) { return {std::sin(x), std::cos(x)}; }
    static T log1p(T x) { return std::log1p(x); }
    static T log1p_fast(T x) { return std::log1p(x); }
    static T asinh(T x) { return std::asinh(x); }
    static T atan(T x) { return std::atan(x); }
    static T atanh(T x) { return std::atanh(x); }
    /// atan(y/x) for x > 0 (glibc's atan2 costs 16 ns here against 10 for the division and
    /// atan; half an ulp more, in the argument, whose condition in atan is below 1)
    static T atan2(T y, T x) { return x > 0 ? std::atan(y / x) : std::atan2(y, x); }
};
using ScalarMath = ScalarMathOf<double>;

/// The analytic model on one launch (analytic.cpp).
using ScalarAnalytic = scalar_kernel::AnalyticKernel<double, ScalarMath>;

/// The exact model's integrands at one point (exact.cpp).
using ScalarExact = scalar_kernel::ExactIntegrand<double, ScalarMath>;

}  // namespace midair::detail
