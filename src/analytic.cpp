// The paper's formulas (4)-(9) in real arithmetic, rewritten so that nothing cancels.
//
// Notation (the paper's symbols; docs/derivation.md derives each identity used here):
//   s0, c0   sin, cos theta0;  u0 = tan theta0;  p = k V0^2;  c = p c0^2 (the paper's
//            k V0^2 cos^2 theta0);  f0 = f(theta0) of (2).
//   A        c0^2 atanh(s0) = alpha1 s0 c0 / 2        Ah = A / s0
//   W        alpha2 s0^2 = s0 - A                      (alpha1, alpha2 of (4))
//   P1       1 + c f0 = alpha1 c b1 = 1 / lam1^2       (b1, lam1 of (4))
// Ascending branch. With u = u0 t the paper's quadratic b1 - u - b2 u^2 is
//   b1 (1 - E1 t - E2 t^2) = b1 (1 - a1 t)(1 + a2 t),  E1 = u0/b1, E2 = u0^2 b2/b1,
// a1, a2 > 0, and (1 - a1)(1 + a2) = lam1^2. The imaginary root b3 enters only as
//   x_a = V0^2 s0 c0 / (g (1 + p s0)) atanh(w)/w,  w = b3 / (i (2 b1 cot theta0 - 1)),
//   H   = V0^2 s0^2 / (g P1) G[a1, -a2],  G(a) = -log(1 - a)/a, G[x, y] its divided
//         difference (the combination -ln(lam1)/(g k alpha2) - x_a/(2 b2) of (4)),
//   t_a = the arccos of (4) written as an arctan of the half-angle, ratio form.
// Descending branch (point A1 at theta = -theta1, u1 = tan theta1 = (1 + s0)/c0):
//   b1 + v + b2 v^2 = b1 (1 + E1d t + E2d t^2), v = u1 t; b4 enters as
//   x1 - x_a = V0^2 c0 (1 + s0) / (g (P1 + K1/2)) F(b4^2 z1^2),  K1 = 2 p Ah (1 + s0),
//   H - y1   = V0^2 (1 + s0)^2 / (g P1) G[-rho1, -rho2]  (rho: roots, maybe complex).
// Asymptote (7): with beta2 = f[u1, u1, tan 89deg] = 1 + gdd (second divided difference
// of f, and of g(v) = f(v) - v^2), and q = alpha1 b1 - beta0,
//   x_as - x1 = (c1 / (g k)) F(m),  m = c1^2 (4 q beta2 - beta1^2) / 4 = c1^2 beta2 (P1/c + f1) - 1,
// c1 = cos theta1; beta0 and beta1 drop out.
// Every quantity above is finite at k = 0 (the parabola) and at theta0 = 90 deg.
#include "midair/analytic.hpp"

#include <cmath>
#include <numbers>

#include "angles.hpp"
#include "level_flight.hpp"
#include "midair/error.hpp"
#include "series.hpp"

namespace midair {
namespace {

using detail::atan_ratio;
using detail::eps;

constexpr double rad2deg = 180 / std::numbers::pi;

/// log1p(x)/x, 1 at x = 0.
double log1p_ratio(double x) {
    if (std::fabs(x) < 1e-4) return 1 - x / 2 + x * x / 3 - x * x * x / 4;  // next term x^4/5 < 2e-17
    return std::log1p(x) / x;
}

/// F(m) of series.hpp given 1 + m > 0 computed without cancellation: near m = -1 the
/// atanh form loses nothing to 1 + m, atanh(w) = log1p(w) - log(1 + m)/2 with w^2 = -m.
double atan_ratio_1pm(double onepm) {
    const double m = onepm - 1;  // exact for onepm in [1/2, 2] (Sterbenz)
    if (m >= -0.5) return atan_ratio(m);
    const double w = std::sqrt(-m);
    return (std::log1p(w) - 0.5 * std::log(onepm)) / w;
}

/// W = alpha2 s0^2 = s0 - c0^2 atanh(s0) (= c0^2 (s0/c0^2 - atanh s0)).
/// For s0 <= 1/2 by the positive series c0^2 sum_{n>=1} 2n s0^(2n+1)/(2n+1), which avoids
/// the cancellation of s0 - A (relative size s0^2); terms fall by s0^2 <= 1/4.
double alpha2_s0sq(double s0, double c0, double A) {
    if (s0 > 0.5) return s0 - A;
    double s2 = s0 * s0, pw = s0, sum = 0;
    for (int n = 1; n < 60; ++n) {
        pw *= s2;
        double t = 2.0 * n * pw * detail::recip.r[2 * n + 1];
        sum += t;
        if (t < 0.125 * eps * sum) break;
    }
    return c0 * c0 * sum;
}

/// G(a) = -log1p(-a)/a for a < 1.
double G(double a) { return log1p_ratio(-a); }

/// gfun(v) = f(v) - v^2 = v / (sqrt(1 + v^2) + v) + asinh(v), f of (2) with v = tan theta.
double gfun(double v) { return v / (std::sqrt(1 + v * v) + v) + std::asinh(v); }

/// Second divided difference g[u, u, v] of gfun, Delta = v - u given separately (exact),
/// gv = gfun(v) precomputed, asinh_u = asinh(u) (shared with the caller).
/// For |Delta| < 1/2 (only near theta0 = 88 deg, u ~ 57) by Taylor's series about u, where
/// the n-th term is below 720 Delta^5 / (5040 S^7) < 1e-17 by the seventh derivative;
/// otherwise directly, losing about eps u / |Delta| < 1e-13 relative.
double gdd(double u, double asinh_u, double gv, double Delta) {
    double S = std::sqrt(1 + u * u);
    if (std::fabs(Delta) < 0.5) {
        double S2 = S * S, d = Delta;
        double g2 = -2 / (S * (S + u));                                             // g''
        double f3 = 2 / (S2 * S);                                                   // f'''
        double f4 = -6 * u / (S2 * S2 * S);                                         // f''''
        double f5 = (24 * u * u - 6) / (S2 * S2 * S2 * S);                          // f^(5)
        double f6 = (90 * u - 120 * u * u * u) / (S2 * S2 * S2 * S2 * S);          // f^(6)
        double f7 = (90 - 1080 * u * u + 720 * u * u * u * u) / (S2 * S2 * S2 * S2 * S2 * S);
        return g2 / 2 + d * (f3 / 6 + d * (f4 / 24 + d * (f5 / 120 + d * (f6 / 720 + d * f7 / 5040))));
    }
    double g1 = 2 / (S + u);  // g'(u)
    double gdiv = (gv - (u / (S + u) + asinh_u)) / Delta;  // gfun(u) = u / (S + u) + asinh(u)
    return (gdiv - g1) / Delta;
}

struct Tan89 {
    double v89;    // tan 89 deg
    double cos89;  // cos 89 deg
    double g89;    // gfun(tan 89 deg)
    double cos1, sin1;  // cos, sin 1 deg
};
const Tan89& tan89() {
    static const Tan89 t = [] {
        detail::SinCos sc = detail::sincos_deg(89);
        detail::SinCos one = detail::sincos_deg(1);
        return Tan89{sc.s / sc.c, sc.c, gfun(sc.s / sc.c), one.c, one.s};
    }();
    return t;
}

}  // namespace

AnalyticLaunch::AnalyticLaunch(const Launch& launch) : launch_(launch) {
    validate(launch);
    detail::require_level_still_air(launch, "analytic", "formulas (4)-(8)");
    const double V0 = launch.v0, g = launch.g;
    const double V02g = V0 * V0 / g;
    const detail::SinCos t0 = detail::sincos_deg(launch.angle_deg);
    const double s0 = t0.s, c0 = t0.c;
    const double p = launch.k * V0 * V0;

    const double A = c0 == 0 ? 0 : c0 * c0 * detail::atanh_sc(s0, c0);  // c0^2 atanh(s0), angles.hpp
    const double Ah = A / s0;  // atanh and log1p are accurate to an ulp or two, so is A/s0
    const double W = alpha2_s0sq(s0, c0, A);
    const double alpha2 = W / (s0 * s0);
    const double Wh = W / s0;
    const double P1 = 1 + p * (s0 + A);
    const double lam1 = 1 / std::sqrt(P1);
    const double one_m_lam1 = p * (s0 + A) / P1 / (1 + lam1);
    const double logP1 = std::log1p(p * (s0 + A));

    // ---- ascending branch: H, x_a, t_a (formulas (4))
    const double E1 = 2 * p * A / P1, E2 = p * W / P1;
    const double sq = std::sqrt(E1 * E1 + 4 * E2);
    double l2 = -1;  // log1p(a2), when needed (by both G(a1) and x_a's ratio)
    const double a1 = (E1 + sq) / 2;
    const double a2 = E1 + sq > 0 ? 2 * E2 / (E1 + sq) : 0;
    double Gdd;
    if (a1 <= 0.25) {
        Gdd = detail::log_dd_series(E1, -E2, a1);
    } else {
        // G(a1) = (log P1 + log1p(a2))/a1 by (1 - a1)(1 + a2) = 1/P1: no 1 - a1 to lose
        l2 = std::log1p(a2);
        Gdd = ((logP1 + l2) / a1 - log1p_ratio(a2)) / (a1 + a2);
    }
    const double H = V02g * s0 * s0 * Gdd / P1;

    const double w2 = p * (p * A * A + W * P1) / ((1 + p * s0) * (1 + p * s0));
    if (w2 >= 0.25 && l2 < 0) l2 = std::log1p(a2);
    const double xa_ratio = w2 < 0.25 ? atan_ratio(-w2) : (l2 + 0.5 * logP1) / std::sqrt(w2);
    const double xi_a = V02g * s0 * xa_ratio / (1 + p * s0);  // x_a / c0
    const double x_a = c0 * xi_a;

    const double N = one_m_lam1 * Ah + Wh;
    const double a2X = alpha2 * lam1 + p * Ah / P1;
    const double t_a = V0 / g * N / (std::sqrt(P1) * a2X) * atan_ratio(p * alpha2 * N * N / (P1 * a2X * a2X));

    // ---- descending branch: point A1 (x1, y1) and L of (6)
    const double K1 = 2 * p * Ah * (1 + s0);
    // M1 = b4^2 z1^2 = (4 p P1 alpha2 (1 + s0)^2 - K1^2) / (K1 + 2 P1)^2 tends to -1 for tiny
    // angles under heavy drag, where atanh is ill-conditioned; 1 + M1 is a sum of positive
    // terms: 4 P1 (K1 + P1 + p alpha2 (1 + s0)^2) / (K1 + 2 P1)^2
    const double onep_M1 = 4 * P1 * (K1 + P1 + p * alpha2 * (1 + s0) * (1 + s0)) / ((K1 + 2 * P1) * (K1 + 2 * P1));
    const double xi_1 = V02g * (1 + s0) * atan_ratio_1pm(onep_M1) / (P1 + K1 / 2);  // (x1 - x_a)/c0
    const double E1d = K1 / P1, E2d = p * alpha2 * (1 + s0) * (1 + s0) / P1;
    double R;  // integral_0^1 t dt / (1 + E1d t + E2d t^2)
    const double r = detail::root_radius(-E1d, E2d);
    const double disc = E1d * E1d - 4 * E2d;
    if (r <= 0.25) {
        R = detail::log_dd_series(-E1d, E2d, r);
    } else if (disc >= 0 && std::sqrt(disc) >= 0.5 * r) {
        // well separated real roots x, y < 0 of z^2 + E1d z + E2d: G[x, y] directly
        double x = -(E1d + std::sqrt(disc)) / 2, y = E2d / x;
        R = (G(x) - G(y)) / (x - y);
    } else {
        // complex or close roots, both of modulus > 1/4: the paper's closed form, whose
        // two terms are then of the same size as the result (loss of a few ulps)
        double J = 2 / (2 + E1d) * atan_ratio((4 * E2d - E1d * E1d) / ((2 + E1d) * (2 + E1d)));
        R = (std::log1p(E1d + E2d) - E1d * J) / (2 * E2d);
    }
    const double Y1 = V02g * (1 + s0) * (1 + s0) * R / P1;  // H - y1
    const double xi1 = xi_a + xi_1;  // x1 / c0
    // Formula (6), L = x1 (1 + (lam2 - 1)^2 / (lam3 - 1)), lam2 = x_a/x1, lam3 = H/y1, with
    // y1 = H - Y1, is x1 + (x1 - x_a)^2 (H - Y1) / (x1 Y1): at small angles the two terms
    // nearly cancel. Expanded, it is a sum of positive terms:
    //   L = (Y1 x_a (x_a + 2 (x1 - x_a)) + (x1 - x_a)^2 H) / (x1 Y1),
    //   L - x_a = (x1 - x_a) (Y1 x_a + (x1 - x_a) H) / (x1 Y1).
    const double Lam = (Y1 * xi_a * (xi_a + 2 * xi_1) + xi_1 * xi_1 * H) / (xi1 * Y1);  // L / c0
    const double Lam_m_xa = xi_1 * (Y1 * xi_a + xi_1 * H) / (xi1 * Y1);                // (L - x_a) / c0
    const double L = c0 * Lam;

    Characteristics& res = result_;
    res.model = Model::analytic;
    res.range = L;
    res.apex_x = x_a;
    res.max_height = H;
    res.ascent_time = t_a;
    res.flight_time = 2 * std::sqrt(2 * H / g);                                    // (8)
    res.impact_angle = -std::atan2(H * Lam, c0 * Lam_m_xa * Lam_m_xa) * rad2deg;  // (8)

    // ---- asymptote (7)
    if (p == 0) {
        res.asymptote_x.reset();
    } else if (c0 == 0) {
        res.asymptote_x = 0.0;
    } else {
        // theta1 = 45 + theta0/2 deg by the half-angle formulas from s0, c0 (no call):
        // s1 = sqrt((1 + s0)/2), c1 = sqrt((1 - s0)/2) = c0 / sqrt(2 (1 + s0)), the latter
        // without the cancellation of 1 - s0, so c1 keeps c0's relative precision near
        // vertical (45 + theta0/2 rounded to ulp(90) would cost c1 up to 1e-8 there)
        const double s1 = std::sqrt(0.5 * (1 + s0)), c1 = c0 / (2 * s1);
        const double u1 = (1 + s0) / c0;
        const Tan89& T89 = tan89();
        // tan 89 - u1 = sin(89 deg - theta1) / (cos 89 deg cos theta1), no cancellation
        // sin(89 deg - theta1) = c1 cos 1 deg - s1 sin 1 deg: it cancels near theta0 = 88
        // deg, but there Delta only enters the Taylor series of gdd, whose leading term does
        // not depend on it, and beta2 = 1 + gdd takes gdd's error times |gdd| < 1e-3
        const double Delta = (c1 * T89.cos1 - s1 * T89.sin1) / (T89.cos89 * c1);
        const double asinh_u1 = std::asinh(u1);
        const double gd = gdd(u1, asinh_u1, T89.g89, Delta);
        const double beta2 = 1 + gd;
        // With beta1 + 2 beta2 u1 = 2/c1 (beta's definition) the argument of F is
        //   m = c1^2 (4 q beta2 - beta1^2)/4 = c1^2 beta2 (P1/c + f1) - 1,
        // so 1 + m = beta2 (P1 / (4 p s1^2) + s1 + c1^2 asinh(u1)), a sum of positive terms
        // (c1^2 / c = 1 / (4 p s1^2) because c1 / c0 = 1 / (2 s1)).
        const double onep_m = beta2 * (P1 / (4 * p * s1 * s1) + s1 + c1 * c1 * asinh_u1);
        res.asymptote_x = c0 * xi1 + V02g * c1 * atan_ratio_1pm(onep_m) / p;
    }
}

double AnalyticLaunch::height_at_x(double x) const noexcept {
    return detail::apex_curve(result_.max_height, result_.range, result_.apex_x, x);
}

double AnalyticLaunch::height_at_t(double t) const noexcept {
    return detail::apex_curve(result_.max_height, result_.flight_time, result_.ascent_time, t);
}

Characteristics solve_analytic(const Launch& launch) { return AnalyticLaunch(launch).characteristics(); }

}  // namespace midair
