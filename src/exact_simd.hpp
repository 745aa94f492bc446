// Internal: one Gauss-Legendre piece (gl_nodes points) of the exact model's quadratures (3) with the
// integrand evaluated on SIMD lanes (xsimd), one instantiation per instruction set
// (batch_isa.inc), dispatched by exact.cpp. The integrands are those of exact.cpp
// transcribed to lanes (same notation: the Flight fields, Den of the ascending and
// descending branches); the rule's nodes and weights come from exact.cpp (Boost's), so that
// nothing compiled here for one instruction set is shared with code compiled for another.
#pragma once

#include <xsimd/xsimd.hpp>

#include <cstddef>
#include <limits>

#include "exact_kernel.hpp"
#include "simd_math.hpp"

namespace midair::detail::MIDAIR_SIMD_NS {

template <class B>
struct ExactLanes {
    using M = typename B::batch_bool_type;

    /// asinh(z)/z, the series below |z| = 1/8 (series.hpp asinh_ratio): 12 terms in Horner
    /// form in z^2 (the tail after them is below 8^-26/27 < 1e-24)
    static B asinh_ratio(const B& z) {
        const M small = xsimd::abs(z) < B(0.125);
        B r(0.0);
        if (xsimd::any(small)) {
            // coefficients (-1)^n (2n)! / (4^n (n!)^2 (2n+1))
            double c[13];
            double coef = 1;
            c[0] = 1;
            for (int n = 1; n < 13; ++n) coef *= -(2.0 * n - 1) / (2.0 * n), c[n] = coef / (2 * n + 1);
            const B z2 = z * z;
            B h(c[12]);
            for (int n = 11; n >= 0; --n) h = h * z2 + c[n];
            r = h;
        }
        if (!xsimd::all(small)) {
            const B zs = xsimd::select(small, B(1.0), z);
            r = xsimd::select(small, r, SimdMath<B>::asinh(zs) / zs);
        }
        return r;
    }

    /// f[u, v] for 0 <= u <= v (exact.cpp f_divdiff), Sv = sqrt(1 + v^2)
    static B f_divdiff(const B& u, double v, double Sv) {
        const B Su = xsimd::sqrt(1 + u * u);
        const B first = (u + v) * (1 + u * u + v * v) / (v * Sv + u * Su);
        const B sigma = (u + v) / (v * Su + u * Sv);
        return first + sigma * asinh_ratio((v - u) * sigma);
    }

    /// the integrands x, y, t (or x alone for the asymptote's tail) at the nodes t
    static void integrand(const ExactPiece& P, const B& t, B& fx, B& fy, B& ft) {
        const double V0c0 = P.V0 * P.c0;
        switch (P.which) {
            case ExactPiece::up: {
                const auto sc = xsimd::sincos(t);  // delta = theta0 - theta
                const B sd = sc.first, cd = sc.second;
                const B cs = P.c0 * cd + P.s0 * sd;
                const B tn = (P.s0 * cd - P.c0 * sd) / cs;
                const B den = cs * cs + P.p * P.c0 * sd * cs * f_divdiff(xsimd::max(tn, B(0.0)), P.u0, P.Su0);
                const B V2 = P.W2 / den;
                fx = V2, fy = V2 * tn, ft = V0c0 / (xsimd::sqrt(den) * cs);
                return;
            }
            case ExactPiece::down_phi:
            case ExactPiece::down_psi:
            case ExactPiece::tail: {
                B psi = P.which == ExactPiece::tail ? t * t : t;
                const auto sc = xsimd::sincos(psi);
                const bool by_psi = P.which != ExactPiece::down_phi;
                const B sp = by_psi ? sc.second : sc.first, cp = by_psi ? sc.first : sc.second;
                // atanh(sp) = log1p(sp (1 + sp/(1 + cp)) / cp) (angles.hpp atanh_sc)
                const B at = SimdMath<B>::log1p_integrand(sp * (1 + sp / (1 + cp)) / cp);
                const B den = cp * cp * P.P1 + P.p * P.c0 * P.c0 * (sp + cp * cp * at);
                const B V2 = P.W2 / den;
                if (P.which == ExactPiece::tail) {
                    fx = 2 * t * V2, fy = B(0.0), ft = B(0.0);
                    return;
                }
                fx = V2, fy = V2 * (sp / cp), ft = V0c0 / (xsimd::sqrt(den) * cp);
                return;
            }
        }
    }
};

/// One piece on [a, b]: out = (b - a)/2 sum_j w_j f(c + h x_j) over the gl_nodes nodes x_j
/// (xn, wn: the nodes in [-1, 1] and their weights, both signs listed).
template <class Arch>
void exact_piece(const ExactPiece& P, double a, double b, const double* xn, const double* wn, double* out) {
    using B = xsimd::batch<double, Arch>;
    constexpr std::size_t W = B::size;
    constexpr std::size_t N = gl_nodes, n = (N + W - 1) / W * W;
    alignas(64) double xs[n], ws[n];
    const double c = 0.5 * (a + b), h = 0.5 * (b - a);
    for (std::size_t j = 0; j < n; ++j) {
        xs[j] = j < N ? c + h * xn[j] : c;  // padding (none for 16 nodes): a valid node of weight 0
        ws[j] = j < N ? wn[j] : 0.0;
    }
    B sx(0.0), sy(0.0), st(0.0);
    for (std::size_t j = 0; j < n; j += W) {
        B fx, fy, ft;
        ExactLanes<B>::integrand(P, B::load_aligned(xs + j), fx, fy, ft);
        const B w = B::load_aligned(ws + j);
        sx += w * fx, sy += w * fy, st += w * ft;
    }
    out[0] = xsimd::hadd(sx) * h;
    out[1] = xsimd::hadd(sy) * h;
    out[2] = xsimd::hadd(st) * h;
}

}  // namespace midair::detail::MIDAIR_SIMD_NS
