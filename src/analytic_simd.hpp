// Internal: the analytic model (src/analytic.cpp) on SIMD batches of launches, written
// against xsimd so that one source serves every vector width (src/batch_*.cpp instantiate
// it per instruction set, each compiled with its own -m flags; batch.cpp dispatches at run
// time).
//
// It is the scalar code of analytic.cpp transcribed line by line (same notation, same
// identities, docs/derivation.md), with three changes forced by lanes:
//  * a branch becomes a select(); a side is computed only when some lane takes it
//    (any(mask)), so a batch of similar launches pays for one side only;
//  * a series is summed until every lane has converged (the lanes that do not need the
//    series may run on; their value is discarded);
//  * atanh(s0) is log1p(s0 (1 + s0/(1 + c0)) / c0) on every lane (the scalar code switches
//    between atanh and log1p - log at s0 = 1/2): a sum of positive terms, one call.
// The transcendental functions are xsimd's, not glibc's; both are within an ulp or two, so
// lanes differ from the scalar path by a few ulps (tests/test_batch.cpp states the budget).
//
// Everything here is a template on the batch type and lives in a namespace of the
// including file's own (MIDAIR_SIMD_NS), so that no inline function compiled for one
// instruction set can be merged by the linker with another's.
#pragma once

#include <xsimd/xsimd.hpp>

#include "midair/launch.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>

namespace midair::detail::MIDAIR_SIMD_NS {

template <class B>
struct Analytic {
    using M = typename B::batch_bool_type;
    static constexpr double eps = std::numeric_limits<double>::epsilon();
    static constexpr double rad = std::numbers::pi / 180;

    static B sel(const M& m, const B& a, const B& b) { return xsimd::select(m, a, b); }

    /// log1p(x)/x, 1 at x = 0
    static B log1p_ratio(const B& x) {
        const M small = xsimd::abs(x) < B(1e-4);
        B r(0.0);
        if (xsimd::any(small)) r = 1 - x / 2 + x * x / 3 - x * x * x / 4;
        if (!xsimd::all(small)) r = sel(small, r, xsimd::log1p(x) / x);
        return r;
    }

    /// F(m) = atan(sqrt m)/sqrt m, atanh(sqrt -m)/sqrt -m, 1 at 0 (series.hpp). For
    /// |m| < 1/16 the series sum (-m)^n/(2n+1) to n = 14 in Horner form (the scalar code
    /// sums the same terms until the next is below eps/4; the tail after n = 14 is below
    /// 16^-15/31 < 1e-19).
    static B atan_ratio(const B& m) {
        const M small = xsimd::abs(m) < B(0.0625);
        B r(0.0);
        if (xsimd::any(small)) {
            const B x = -m;
            B h(1.0 / 29);
            for (int n = 13; n >= 0; --n) h = h * x + 1.0 / (2 * n + 1);
            r = h;
        }
        if (!xsimd::all(small)) {
            const M pos = m > B(0.0) && !small, neg = m < B(0.0) && !small;
            const B s = xsimd::sqrt(xsimd::abs(m));
            if (xsimd::any(pos)) r = sel(pos, xsimd::atan(s) / s, r);
            if (xsimd::any(neg)) r = sel(neg, xsimd::atanh(s) / s, r);
        }
        return r;
    }

    /// F(m) given 1 + m > 0 (analytic.cpp)
    static B atan_ratio_1pm(const B& onepm) {
        const B m = onepm - 1;
        const M near = m < B(-0.5);
        B r(0.0);
        if (!xsimd::all(near)) r = atan_ratio(sel(near, B(0.0), m));
        if (xsimd::any(near)) {
            B w = xsimd::sqrt(xsimd::abs(m));
            r = sel(near, (xsimd::log1p(w) - 0.5 * xsimd::log(onepm)) / w, r);
        }
        return r;
    }

    /// W = s0 - c0^2 atanh s0, the series below s0 = 1/2 (analytic.cpp)
    static B alpha2_s0sq(const B& s0, const B& c0, const B& A) {
        const M ser = s0 <= B(0.5);
        B r = s0 - A;
        if (xsimd::any(ser)) {
            B s2 = s0 * s0, pw = s0, sum(0.0);
            for (int n = 1; n < 60; ++n) {
                pw *= s2;
                B t = (2.0 * n / (2 * n + 1)) * pw;
                sum += t;
                if (xsimd::all(!ser || t < 0.125 * eps * sum)) break;
            }
            r = sel(ser, c0 * c0 * sum, r);
        }
        return r;
    }

    /// G[x, y] by its power series (series.hpp log_dd_series), lanes in `use` only
    static B log_dd_series(const B& e1, const B& e2, const B& r, const M& use) {
        B hm2(1.0), hm1 = e1;
        B sum = 0.5 + e1 / 3, bound = r;
        for (int m = 2; m < 80; ++m) {
            B h = e1 * hm1 - e2 * hm2;
            sum += h * (1.0 / (m + 2));
            bound *= r;
            if (xsimd::all(!use || (m + 2) * bound < 0.125 * eps * xsimd::abs(sum))) break;
            hm2 = hm1;
            hm1 = h;
        }
        return sum;
    }

    static B root_radius(const B& e1, const B& e2) {
        B disc = e1 * e1 - 4 * e2;
        return sel(disc >= B(0.0), 0.5 * (xsimd::abs(e1) + xsimd::sqrt(xsimd::abs(disc))), xsimd::sqrt(xsimd::abs(e2)));
    }

    static B G(const B& a) { return log1p_ratio(-a); }

    /// second divided difference g[u, u, v] (analytic.cpp gdd), given asinh(u) (shared
    /// with the caller)
    static B gdd(const B& u, const B& asinh_u, double gv, const B& Delta) {
        const B S = xsimd::sqrt(1 + u * u);
        const M taylor = xsimd::abs(Delta) < B(0.5);
        B r(0.0);
        if (xsimd::any(taylor)) {
            B S2 = S * S, d = Delta;
            B g2 = -2 / (S * (S + u));
            B f3 = 2 / (S2 * S);
            B f4 = -6 * u / (S2 * S2 * S);
            B f5 = (24 * u * u - 6) / (S2 * S2 * S2 * S);
            B f6 = (90 * u - 120 * u * u * u) / (S2 * S2 * S2 * S2 * S);
            B f7 = (90 - 1080 * u * u + 720 * u * u * u * u) / (S2 * S2 * S2 * S2 * S2 * S);
            r = g2 / 2 + d * (f3 / 6 + d * (f4 / 24 + d * (f5 / 120 + d * (f6 / 720 + d * f7 / 5040))));
        }
        if (!xsimd::all(taylor)) {
            B g1 = 2 / (S + u);
            B gdiv = (gv - (u / (S + u) + asinh_u)) / Delta;  // gfun(u) = u / (S + u) + asinh(u)
            r = sel(taylor, r, (gdiv - g1) / Delta);
        }
        return r;
    }

    /// Outputs of one batch. v0, deg, k must be valid (the caller masks invalid lanes).
    /// cos89: cos 89 deg, g89: gfun(tan 89 deg), cos1, sin1: of 1 deg (as in analytic.cpp).
    static void solve(const B& V0, const B& deg, const B& k, double g, double cos89, double g89, double cos1, double sin1, B* out) {
        const B V02g = V0 * V0 / g;
        // sin, cos of theta0 (angles.hpp: cos as the sine of the complement above 45 deg)
        const M low = deg <= B(45.0);
        const auto sc = xsimd::sincos(sel(low, deg, 90 - deg) * rad);
        const B s0 = sel(low, sc.first, sc.second), c0 = sel(low, sc.second, sc.first);
        const B p = k * V0 * V0;
        const M vertical = c0 == B(0.0);

        const B cs = sel(vertical, B(1.0), c0);  // c0 with the vertical lanes kept finite
        const B atanh_s0 = xsimd::log1p(s0 * (1 + s0 / (1 + c0)) / cs);
        const B A = sel(vertical, B(0.0), c0 * c0 * atanh_s0);
        const B Ah = A / s0;
        const B W = alpha2_s0sq(s0, c0, A);
        const B alpha2 = W / (s0 * s0);
        const B Wh = W / s0;
        const B P1 = 1 + p * (s0 + A);
        const B lam1 = 1 / xsimd::sqrt(P1);
        const B one_m_lam1 = p * (s0 + A) / P1 / (1 + lam1);
        const B logP1 = xsimd::log1p(p * (s0 + A));

        // ascending branch
        const B E1 = 2 * p * A / P1, E2 = p * W / P1;
        const B sq = xsimd::sqrt(E1 * E1 + 4 * E2);
        const B a1 = (E1 + sq) / 2;
        const B a2 = sel(E1 + sq > B(0.0), 2 * E2 / (E1 + sq), B(0.0));
        const M ser1 = a1 <= B(0.25);
        const B l2 = xsimd::log1p(a2);
        B Gdd(0.0);
        if (xsimd::any(ser1)) Gdd = log_dd_series(E1, -E2, a1, ser1);
        if (!xsimd::all(ser1)) Gdd = sel(ser1, Gdd, ((logP1 + l2) / a1 - log1p_ratio(a2)) / (a1 + a2));
        const B H = V02g * s0 * s0 * Gdd / P1;

        const B w2 = p * (p * A * A + W * P1) / ((1 + p * s0) * (1 + p * s0));
        const M wsmall = w2 < B(0.25);
        B xa_ratio(0.0);
        if (xsimd::any(wsmall)) xa_ratio = atan_ratio(sel(wsmall, -w2, B(0.0)));
        if (!xsimd::all(wsmall)) xa_ratio = sel(wsmall, xa_ratio, (l2 + 0.5 * logP1) / xsimd::sqrt(w2));
        const B xi_a = V02g * s0 * xa_ratio / (1 + p * s0);
        const B x_a = c0 * xi_a;

        const B N = one_m_lam1 * Ah + Wh;
        const B a2X = alpha2 * lam1 + p * Ah / P1;
        const B t_a = V0 / g * N / (xsimd::sqrt(P1) * a2X) * atan_ratio(p * alpha2 * N * N / (P1 * a2X * a2X));

        // descending branch
        const B K1 = 2 * p * Ah * (1 + s0);
        const B onep_M1 = 4 * P1 * (K1 + P1 + p * alpha2 * (1 + s0) * (1 + s0)) / ((K1 + 2 * P1) * (K1 + 2 * P1));
        const B xi_1 = V02g * (1 + s0) * atan_ratio_1pm(onep_M1) / (P1 + K1 / 2);
        const B E1d = K1 / P1, E2d = p * alpha2 * (1 + s0) * (1 + s0) / P1;
        const B r = root_radius(-E1d, E2d);
        const B disc = E1d * E1d - 4 * E2d;
        const M serR = r <= B(0.25);
        const M realR = !serR && disc >= B(0.0) && xsimd::sqrt(xsimd::abs(disc)) >= 0.5 * r;
        const M cplxR = !serR && !realR;
        B R(0.0);
        if (xsimd::any(serR)) R = log_dd_series(-E1d, E2d, r, serR);
        if (xsimd::any(realR)) {
            B x = -(E1d + xsimd::sqrt(xsimd::abs(disc))) / 2, y = E2d / x;
            R = sel(realR, (G(x) - G(y)) / (x - y), R);
        }
        if (xsimd::any(cplxR)) {
            B J = 2 / (2 + E1d) * atan_ratio(sel(cplxR, (4 * E2d - E1d * E1d) / ((2 + E1d) * (2 + E1d)), B(0.0)));
            R = sel(cplxR, (xsimd::log1p(E1d + E2d) - E1d * J) / (2 * E2d), R);
        }
        const B Y1 = V02g * (1 + s0) * (1 + s0) * R / P1;
        const B xi1 = xi_a + xi_1;
        const B Lam = (Y1 * xi_a * (xi_a + 2 * xi_1) + xi_1 * xi_1 * H) / (xi1 * Y1);
        const B Lam_m_xa = xi_1 * (Y1 * xi_a + xi_1 * H) / (xi1 * Y1);
        const B L = c0 * Lam;

        out[0] = L;
        out[1] = x_a;
        out[2] = H;
        out[3] = 2 * xsimd::sqrt(2 * H / g);
        out[4] = t_a;
        out[5] = -xsimd::atan2(H * Lam, c0 * Lam_m_xa * Lam_m_xa) * (1 / rad);

        // asymptote (7); +inf for p = 0, 0 for the vertical throw
        const M drag = p > B(0.0) && !vertical;
        B xas(std::numeric_limits<double>::infinity());
        if (xsimd::any(drag)) {
            const B ps = sel(drag, p, B(1.0));
            const B s1 = xsimd::sqrt(0.5 * (1 + s0)), c1 = c0 / (2 * s1);  // half-angle formulas (analytic.cpp)
            const B u1 = (1 + s0) / cs;
            const B Delta = (c1 * cos1 - s1 * sin1) / (cos89 * c1);  // sin(89 deg - theta1) (analytic.cpp)
            const B asinh_u1 = xsimd::asinh(u1);
            const B gd = gdd(u1, asinh_u1, g89, Delta);
            const B beta2 = 1 + gd;
            const B onep_m = beta2 * (P1 / (4 * ps * s1 * s1) + s1 + c1 * c1 * asinh_u1);
            xas = sel(drag, c0 * xi1 + V02g * c1 * atan_ratio_1pm(onep_m) / ps, xas);
        }
        out[6] = sel(vertical && p > B(0.0), B(0.0), xas);  // k = 0 first, as in analytic.cpp
    }
};

/// Lanes [0, n) with n a multiple of the batch size; a lane whose input is outside the
/// domain of midair/launch.hpp gets NaN outputs and valid[i] = 0 (else 1).
template <class Arch>
void analytic_lanes(const double* v0, const double* deg, const double* k, double g, double* const* out, unsigned char* valid,
                    std::size_t n, double cos89, double g89, double cos1, double sin1) {
    using B = xsimd::batch<double, Arch>;
    constexpr std::size_t W = B::size;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < n; i += W) {
        B V = B::load_unaligned(v0 + i), D = B::load_unaligned(deg + i), K = B::load_unaligned(k + i);
        // the domain of validate() (launch.hpp), height 0 and no wind; NaN fails every test
        const auto ok = V >= B(min_speed) && V <= B(1e6) && D >= B(min_angle_deg) && D <= B(90.0) && K >= B(0.0) && xsimd::isfinite(K) &&
                        K * V * V <= B(max_drag_parameter) && (K == B(0.0) || K * V * V >= B(min_drag_parameter)) && B(g) >= B(min_gravity) &&
                        B(g) <= B(1e4);
        V = xsimd::select(ok, V, B(1.0));
        D = xsimd::select(ok, D, B(45.0));
        K = xsimd::select(ok, K, B(0.0));
        B res[7];
        Analytic<B>::solve(V, D, K, g, cos89, g89, cos1, sin1, res);
        for (int j = 0; j < 7; ++j) xsimd::select(ok, res[j], B(nan)).store_unaligned(out[j] + i);
        alignas(64) double okd[W];
        xsimd::select(ok, B(1.0), B(0.0)).store_aligned(okd);
        for (std::size_t l = 0; l < W; ++l) valid[i + l] = okd[l] != 0;
    }
}

}  // namespace midair::detail::MIDAIR_SIMD_NS
