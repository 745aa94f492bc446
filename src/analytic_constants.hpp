// Internal: the constants shared by the scalar and the SIMD instantiations of the analytic
// kernel (src/analytic_kernel.hpp): coefficient tables and the constants of 89 and 1 degrees.
#pragma once

namespace midair::detail {

/// Coefficient tables of the series (multiplications instead of divisions; each entry is
/// the correctly rounded quotient). Built at compile time only (consteval), so no code of
/// it is compiled for any one instruction set.
struct KernelTables {
    double inv[128];       ///< 1/n
    double two_n_odd[64];  ///< 2n/(2n + 1)
    consteval KernelTables() : inv{}, two_n_odd{} {
        for (int n = 1; n < 128; ++n) inv[n] = 1.0 / n;
        for (int n = 1; n < 64; ++n) two_n_odd[n] = 2.0 * n / (2 * n + 1);
    }
};
inline constexpr KernelTables kernel_tables{};

/// Constants of 89 and 1 degrees.
struct Tan89 {
    double v89;         ///< tan 89 deg
    double cos89;       ///< cos 89 deg
    double g89;         ///< gfun(tan 89 deg), gfun(v) = f(v) - v^2 of (2)
    double cos1, sin1;  ///< cos, sin 1 deg
};
/// Computed once (analytic.cpp, with libm) for the scalar and the SIMD paths alike.
const Tan89& tan89_constants();

}  // namespace midair::detail
