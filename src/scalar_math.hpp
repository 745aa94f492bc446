// Internal: the analytic kernel's calls on double (src/analytic_kernel.hpp): an ordinary
// if/else for its masks, libm for its functions. The scalar instantiation of the kernel.
#pragma once

#include <cmath>

#define MIDAIR_SIMD_NS scalar_kernel
#include "analytic_kernel.hpp"

namespace midair::detail {

struct ScalarMath {
    using mask = bool;
    static bool any(bool m) { return m; }
    static bool all(bool m) { return m; }
    static double sel(bool m, double a, double b) { return m ? a : b; }
    static double abs(double x) { return std::fabs(x); }
    static double sqrt(double x) { return std::sqrt(x); }
    static double log1p(double x) { return std::log1p(x); }
    static double atan(double x) { return std::atan(x); }
    static double atanh(double x) { return std::atanh(x); }
    static double atan2(double y, double x) { return std::atan2(y, x); }
};

/// The analytic model on one launch (analytic.cpp).
using ScalarAnalytic = scalar_kernel::AnalyticKernel<double, ScalarMath>;

}  // namespace midair::detail
