// Internal helpers of the exact model's scalar integrand (the analytic model's series are
// in analytic_kernel.hpp): asinh(z)/z accurate near 0.
//
// Tolerance: the series is summed until the next term is below eps/4 of the sum (eps =
// machine epsilon); beyond |z| = 1/8 asinh(z)/z loses nothing to cancellation.
#pragma once

#include <cmath>
#include <limits>

#include "analytic_constants.hpp"

namespace midair::detail {

inline constexpr double eps = std::numeric_limits<double>::epsilon();

/// asinh(z)/z, 1 at z = 0.
inline double asinh_ratio(double z) {
    if (std::fabs(z) < 0.125) {
        // asinh z / z = sum (-1)^n (2n)! / (4^n (n!)^2 (2n+1)) z^(2n)
        double z2 = z * z, coef = 1, sum = 1;
        for (int n = 1; n < 40; ++n) {
            coef *= -z2 * (2.0 * n - 1) * kernel_tables.inv[2 * n];
            double t = coef * kernel_tables.inv[2 * n + 1];
            sum += t;
            if (std::fabs(t) < 0.25 * eps * std::fabs(sum)) break;
        }
        return sum;
    }
    return std::asinh(z) / z;
}

}  // namespace midair::detail
