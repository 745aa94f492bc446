// Internal: the calls of the analytic kernel (src/analytic_kernel.hpp) and of the exact
// model's integrands (src/exact_integrand.hpp) on double: an ordinary if/else for their
// masks, libm for their functions. The scalar instantiation of both.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

#define MIDAIR_SIMD_NS scalar_kernel
#include "analytic_kernel.hpp"
#include "exact_integrand.hpp"

namespace midair::detail {

struct ScalarMath {
    using mask = bool;
    static bool any(bool m) { return m; }
    static bool all(bool m) { return m; }
    static double sel(bool m, double a, double b) { return m ? a : b; }
    static double abs(double x) { return std::fabs(x); }
    static double max(double a, double b) { return std::max(a, b); }
    static double sqrt(double x) { return std::sqrt(x); }
    static std::pair<double, double> sincos(double x) { return {std::sin(x), std::cos(x)}; }
    static double log1p(double x) { return std::log1p(x); }
    static double log1p_fast(double x) { return std::log1p(x); }
    static double asinh(double x) { return std::asinh(x); }
    static double atan(double x) { return std::atan(x); }
    static double atanh(double x) { return std::atanh(x); }
    /// atan(y/x) for x > 0 (glibc's atan2 costs 16 ns here against 10 for the division and
    /// atan; half an ulp more, in the argument, whose condition in atan is below 1)
    static double atan2(double y, double x) { return x > 0 ? std::atan(y / x) : std::atan2(y, x); }
};

/// The analytic model on one launch (analytic.cpp).
using ScalarAnalytic = scalar_kernel::AnalyticKernel<double, ScalarMath>;

/// The exact model's integrands at one point (exact.cpp).
using ScalarExact = scalar_kernel::ExactIntegrand<double, ScalarMath>;

}  // namespace midair::detail
