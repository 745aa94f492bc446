// Internal: the exact model's integrands (the quadratures of (3) with theta as the
// independent variable, exact.cpp) once, as a template over the number type and a math
// policy, like analytic_kernel.hpp: exact.cpp's scalar rule and its Newton derivative use
// B = double (scalar_math.hpp: ScalarExact), the SIMD pieces (exact_simd.hpp) B =
// xsimd::batch<double, Arch> (simd_math.hpp).
//
// Notation (exact.cpp's): s0, c0 = sin, cos theta0; u0 = tan theta0, Su0 = sqrt(1 + u0^2);
// p = k V0^2; f(u) = u sqrt(1 + u^2) + asinh(u) (u = tan theta, (2)); P1 = 1 + p c0^2 f0;
// W2 = V0^2 c0^2, so that V^2 = W2 / Den.
//   up (delta = theta0 - theta):  cs = cos theta = c0 cos delta + s0 sin delta,
//       u = tan theta, Den = cs^2 + p c0 sin(delta) cs f[u, u0]  (f[,] the divided difference)
//   down (phi = -theta, by phi or by psi = 90 deg - phi), with sp, cp = sin, cos phi:
//       Den = cp^2 P1 + p c0^2 (sp + cp^2 atanh(sp))
//   tail (psi = t^2, from the vertical): the x integrand 2 t V^2 alone.
// The integrands: x: V^2, y: V^2 tan, t: V0 c0 / (sqrt(Den) cos) (each over g, by the caller).
//
// Divisions are shared (a zmm division costs as much as several multiplications): one
// reciprocal for 1/cs (up) or for 1/((1 + cp) cp) (down: it gives both atanh's argument
// and 1/cp), one for 1/Den, one for the two quotients of f[,]; each sharing rounds once
// more than the separate quotient (an ulp), which the rule's sum averages.
//
// The including file defines MIDAIR_SIMD_NS (see analytic_kernel.hpp).
#pragma once

#include <array>

#include "exact_kernel.hpp"

namespace midair::detail::MIDAIR_SIMD_NS {

template <class B, class Math>
struct ExactIntegrand {
    using M = typename Math::mask;

    /// asinh(z)/z for |z| < 1/8 by the series sum (-1)^n (2n)! / (4^n (n!)^2 (2n+1)) z^(2n),
    /// 13 terms in Horner form (the first one left out is below 8^-26/27 < 1e-24)
    static B asinh_series(const B& z) {
        static constexpr auto c = [] {
            std::array<double, 13> r{};
            double coef = 1;
            r[0] = 1;
            for (int n = 1; n < 13; ++n) coef *= -(2.0 * n - 1) / (2.0 * n), r[n] = coef / (2 * n + 1);
            return r;
        }();
        const B z2 = z * z;
        B h(c[12]);
        for (int n = 11; n >= 0; --n) h = h * z2 + c[n];
        return h;
    }

    /// w f[u, v], f[u, v] = (f(v) - f(u)) / (v - u) for 0 <= u <= v, without cancellation, given
    /// w_dv = w / (v - u) from an identity of the caller's (no division by the difference);
    /// Su = sqrt(1 + u^2), Sv = sqrt(1 + v^2). f(v) - f(u) = (v - u) (first + asinh part):
    /// first = (u + v)(1 + u^2 + v^2) / d1, the asinh part asinh(z) / (v - u), z = (v - u) sigma,
    /// sigma = (u + v) / d2: w_dv asinh(z), or w sigma asinh(z)/z by its series for |z| < 1/8.
    static B f_divdiff_times(const B& u, const B& Su, double v, double Sv, const B& w, const B& w_dv) {
        const B d1 = v * Sv + u * Su, d2 = v * Su + u * Sv;
        const B R = 1 / (d1 * d2);  // d1 d2 <= 4 (1 + v^2)^2: no overflow for any angle below 90 deg
        const B first = (u + v) * (1 + u * u + v * v) * d2 * R;
        const B sigma = (u + v) * d1 * R;
        const B z = (v - u) * sigma;
        const M small = Math::abs(z) < B(0.125);
        B r(0.0);
        if (Math::any(small)) r = w * sigma * asinh_series(z);
        if (!Math::all(small)) r = Math::sel(small, r, w_dv * Math::asinh(z));
        return w * first + r;
    }

    /// the integrands x, y, t at t (x alone for the tail; fy, ft are then zero)
    static void eval(const ExactPiece& P, const B& t, B& fx, B& fy, B& ft) {
        const double V0c0 = P.V0 * P.c0;
        if (P.which == ExactPiece::up) {
            const auto [sd, cd] = Math::sincos(t);  // delta = theta0 - theta
            const B cs = P.c0 * cd + P.s0 * sd;     // a sum of positive terms up to 90 deg
            const B rcs = 1 / cs;
            const B tn = (P.s0 * cd - P.c0 * sd) * rcs;
            // sqrt(1 + tan^2 theta) = 1/cos theta = rcs (no square root); u0 - tan theta =
            // sin delta / (c0 cs), so (p c0 sd cs) / (u0 - tan theta) = p c0^2 cs^2
            const B den = cs * cs + f_divdiff_times(Math::max(tn, B(0.0)), rcs, P.u0, P.Su0, P.p * P.c0 * sd * cs, P.p * P.c0 * P.c0 * cs * cs);
            const B rden = 1 / den;
            const B V2 = P.W2 * rden;
            fx = V2, fy = V2 * tn, ft = V0c0 * Math::sqrt(den) * rden * rcs;
            return;
        }
        const B psi = P.which == ExactPiece::tail ? t * t : t;
        const Down d = down(P, psi);
        const B V2 = P.W2 * d.rden;
        if (P.which == ExactPiece::tail) {
            fx = 2 * t * V2, fy = B(0.0), ft = B(0.0);
            return;
        }
        fx = V2, fy = V2 * d.sp * d.rcp, ft = V0c0 * Math::sqrt(d.den) * d.rden * d.rcp;
    }

    /// The descent's y integrand fy = V^2 tan(phi) and its derivative in the piece's
    /// variable t (phi, or psi = 90 deg - phi), for the impact's Halley iteration (exact.cpp):
    /// d fy/dphi = W2 (1/cp^2 - (sp/cp) Den'/Den) / Den, Den' = dDen/dphi =
    /// 2 cp (p c0^2 (1 - sp atanh(sp)) - sp P1)  (d atanh(sp)/dphi = 1/cp); d/dpsi = -d/dphi.
    static void eval_dy(const ExactPiece& P, const B& t, B& fy, B& dfy) {
        const Down d = down(P, t);
        const B dden = 2 * d.cp * (P.p * P.c0 * P.c0 * (1 - d.sp * d.at) - d.sp * P.P1);
        fy = P.W2 * d.rden * d.sp * d.rcp;
        const B dphi = P.W2 * d.rden * (d.rcp * d.rcp - d.sp * d.rcp * dden * d.rden);
        dfy = P.which == ExactPiece::down_phi ? dphi : -dphi;
    }

  private:
    /// The descending branch's Den at psi (tail, down_psi) or phi (down_phi), with sin,
    /// cos, 1/cos of phi and atanh(sin phi) on the way
    struct Down {
        B sp, cp, rcp, at, den, rden;
    };
    static Down down(const ExactPiece& P, const B& v) {
        const auto [s, c] = Math::sincos(v);
        const bool by_psi = P.which != ExactPiece::down_phi;
        Down d;
        d.sp = by_psi ? c : s, d.cp = by_psi ? s : c;
        // atanh(sp) = log1p(sp (1 + sp/(1 + cp)) / cp) = log1p(sp (1 + cp + sp) q), q = 1/((1 + cp) cp)
        const B q = 1 / ((1 + d.cp) * d.cp);
        d.rcp = (1 + d.cp) * q;
        d.at = Math::log1p_fast(d.sp * (1 + d.cp + d.sp) * q);
        d.den = d.cp * d.cp * P.P1 + P.p * P.c0 * P.c0 * (d.sp + d.cp * d.cp * d.at);
        d.rden = 1 / d.den;
        return d;
    }
};

}  // namespace midair::detail::MIDAIR_SIMD_NS
