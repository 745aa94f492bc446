// Internal: the SIMD kernels of the analytic model, one per instruction set (batch_*.cpp).
// Each evaluates the first n / W * W lanes (W = its vector width) and returns that count;
// out[0..6] are L, x_a, H, T, t_a, theta_d, x_as; valid[i] = 1 for a lane in the domain.
#pragma once

#include <cstddef>

#include "analytic_constants.hpp"

namespace midair::detail {

std::size_t analytic_lanes_sse2(const double* v0, const double* deg, const double* k, double g, double* const* out,
                                unsigned char* valid, std::size_t n, const Tan89& t89);
std::size_t analytic_lanes_avx2(const double* v0, const double* deg, const double* k, double g, double* const* out,
                                unsigned char* valid, std::size_t n, const Tan89& t89);
std::size_t analytic_lanes_avx512(const double* v0, const double* deg, const double* k, double g, double* const* out,
                                  unsigned char* valid, std::size_t n, const Tan89& t89);

}  // namespace midair::detail
