// Internal helpers of the analytic model: real-arithmetic forms of the paper's
// arctan(b z)/b with b possibly imaginary, and of log ratios, each accurate near 0.
//
// Tolerances: every series is summed until the next term is below eps/4 of the sum (eps
// = machine epsilon); the switch points (|m| < 1/16 and so on) are chosen so that the
// direct formula beyond them loses at most a few ulps to cancellation.
#pragma once

#include <cmath>
#include <limits>

namespace midair::detail {

inline constexpr double eps = std::numeric_limits<double>::epsilon();

/// 1/n for n < 128, so that the series below multiply instead of dividing (a division
/// costs several multiplications of throughput; the product differs by at most an ulp)
struct Reciprocals {
    double r[128];
    constexpr Reciprocals() : r{} {
        r[0] = 0;
        for (int n = 1; n < 128; ++n) r[n] = 1.0 / n;
    }
};
inline constexpr Reciprocals recip{};

/// F(m) = arctan(sqrt(m))/sqrt(m) for m > 0, atanh(sqrt(-m))/sqrt(-m) for -1 < m < 0,
/// and 1 at m = 0. So arctan(b z)/b = z F(b^2 z^2) for b real or imaginary.
inline double atan_ratio(double m) {
    if (std::fabs(m) < 0.0625) {
        // sum (-m)^n / (2n + 1): terms fall by 1/16 at least, 14 terms reach eps/4
        double term = 1, sum = 1;
        for (int n = 1; n < 40; ++n) {
            term *= -m;
            double t = term * recip.r[2 * n + 1];
            sum += t;
            if (std::fabs(t) < 0.25 * eps * std::fabs(sum)) break;
        }
        return sum;
    }
    if (m > 0) {
        double r = std::sqrt(m);
        return std::atan(r) / r;
    }
    double r = std::sqrt(-m);
    return std::atanh(r) / r;
}

/// asinh(z)/z, 1 at z = 0.
inline double asinh_ratio(double z) {
    if (std::fabs(z) < 0.125) {
        // asinh z / z = sum (-1)^n (2n)! / (4^n (n!)^2 (2n+1)) z^(2n)
        double z2 = z * z, coef = 1, sum = 1;
        for (int n = 1; n < 40; ++n) {
            coef *= -z2 * (2.0 * n - 1) * recip.r[2 * n];
            double t = coef * recip.r[2 * n + 1];
            sum += t;
            if (std::fabs(t) < 0.25 * eps * std::fabs(sum)) break;
        }
        return sum;
    }
    return std::asinh(z) / z;
}

/// G[x, y] = integral_0^1 t dt / (1 - e1 t + e2 t^2), e1 = x + y, e2 = x y, by its
/// power series sum_m h_m/(m+2), h_m = e1 h_(m-1) - e2 h_(m-2) (complete homogeneous
/// polynomials of the roots x, y, real or complex). |h_m| <= (m+1) r^m with
/// r = max(|x|, |y|), so the tail after m terms is below r^m; r <= 1/4 needs <= 30 terms.
inline double log_dd_series(double e1, double e2, double r) {
    double hm2 = 1, hm1 = e1;  // h_0, h_1
    double sum = 0.5 + e1 / 3, bound = r;
    for (int m = 2; m < 80; ++m) {
        double h = e1 * hm1 - e2 * hm2;
        sum += h * recip.r[m + 2];
        bound *= r;
        if ((m + 2) * bound < 0.125 * eps * std::fabs(sum)) break;
        hm2 = hm1;
        hm1 = h;
    }
    return sum;
}

/// max(|x|, |y|) for the roots x, y of z^2 - e1 z + e2 (real or complex).
inline double root_radius(double e1, double e2) {
    double disc = e1 * e1 - 4 * e2;
    if (disc >= 0) return 0.5 * (std::fabs(e1) + std::sqrt(disc));
    return std::sqrt(e2);
}

}  // namespace midair::detail
