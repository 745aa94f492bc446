// Internal: one Gauss-Legendre piece of the exact model's quadratures (3) with the integrand
// (exact_integrand.hpp) evaluated on SIMD lanes (xsimd), one instantiation per instruction
// set (batch_isa.inc), dispatched by exact.cpp. The rule's nodes and weights come from
// exact.cpp (Boost's), so that nothing compiled here for one instruction set is shared with
// code compiled for another.
#pragma once

#include <xsimd/xsimd.hpp>

#include <cstddef>

#include "exact_integrand.hpp"
#include "exact_kernel.hpp"
#include "simd_math.hpp"

namespace midair::detail::MIDAIR_SIMD_NS {

/// One piece on [a, b]: out = (b - a)/2 sum_j w_j f(c + h x_j) over the n nodes x_j (xn, wn:
/// the nodes in [-1, 1] and their weights, both signs listed; n a multiple of 8, so of every
/// vector width).
template <class Arch>
void exact_piece(const ExactPiece& P, double a, double b, const double* xn, const double* wn, int n, double* out) {
    using B = xsimd::batch<double, Arch>;
    using F = ExactIntegrand<B, SimdMath<B>>;
    constexpr int W = static_cast<int>(B::size);
    static_assert(8 % W == 0);
    const B c(0.5 * (a + b)), h(0.5 * (b - a));
    B sx(0.0), sy(0.0), st(0.0);
    for (int j = 0; j < n; j += W) {
        B fx, fy, ft;
        F::eval(P, c + h * B::load_unaligned(xn + j), fx, fy, ft);
        const B w = B::load_unaligned(wn + j);
        sx += w * fx, sy += w * fy, st += w * ft;
    }
    out[0] = xsimd::hadd(sx) * (0.5 * (b - a));
    out[1] = xsimd::hadd(sy) * (0.5 * (b - a));
    out[2] = xsimd::hadd(st) * (0.5 * (b - a));
}

}  // namespace midair::detail::MIDAIR_SIMD_NS
