// midair/batch.hpp -- many launches in one call: structure-of-arrays in and out, split
// across threads, never throwing.
//
// The analytic model runs on SIMD lanes (xsimd): SSE2 (2 lanes), AVX2 (4) or AVX-512F (8),
// chosen at run time from what the CPU has among the kernels built (CMake option
// MIDAIR_SIMD, ON by default on x86-64; OFF: scalar lanes only). Each kernel is the
// scalar code transcribed to lanes; with xsimd's transcendental functions instead of
// glibc's, a lane differs from the scalar path by at most a few ulps (the budget per output
// is stated and tested in tests/test_batch.cpp); a count of lanes that is not a multiple of
// the width ends on the scalar path. A series runs until every lane of its vector has
// converged, so a lane's last bit may depend on its neighbours (always within the budget). The other models evaluate each lane by their scalar
// code (0 ulp from it).
#pragma once

#include <cstddef>
#include <span>

#include "midair/model.hpp"

namespace midair {

enum class LaneStatus : unsigned char {
    ok = 0,             ///< the seven outputs hold the model's values
    invalid_input = 1,  ///< the lane's input is outside the domain: outputs are NaN
};

/// Inputs, one value per lane (all spans of the same length n; g is shared unless
/// g_lanes is given).
struct BatchInput {
    std::span<const double> v0, angle_deg, k;
    double g = 9.81;
    /// Optional, one value per lane (empty: g above for every lane; 0 height and wind).
    /// The analytic model takes runs of lanes with equal g on SIMD lanes, and refuses a
    /// height or wind other than 0 (invalid lane), as its scalar code does.
    std::span<const double> g_lanes = {}, height = {}, wind = {};
};

/// Outputs, one value per lane (spans of length >= n). asymptote_x is +infinity where
/// there is no asymptote (k = 0, or the parabolic model: it is infinitely far; with wind
/// there is none: the flight tends to the wind's speed), NaN only
/// for invalid lanes. The scalar API says the same with std::nullopt; the batch API cannot
/// (its outputs are plain doubles for SIMD stores and numpy), and +infinity is the value
/// that cannot be mistaken for a result or for an invalid lane. A lane is ok only when all
/// seven outputs are finite (asymptote_x: or +infinity as above); otherwise invalid_input.
struct BatchOutput {
    std::span<double> range, apex_x, max_height, flight_time, ascent_time, impact_angle, asymptote_x;
    std::span<LaneStatus> status;
};

/// Instruction sets of the batch path's analytic kernel.
enum class SimdIsa : unsigned char { scalar = 0, sse2 = 1, avx2 = 2, avx512 = 3 };

/// The instruction set solve_batch uses for the analytic model: the best one this CPU runs
/// among those built, unless lowered by set_batch_isa().
SimdIsa batch_isa() noexcept;
/// The same instruction set evaluates the exact model's quadrature integrands on vector
/// lanes (16 Gauss-Legendre nodes a piece; midair/exact.hpp), scalar calls included.
/// Lowers (or restores) the instruction set of the batch path, for tests and benchmarks:
/// uses `isa` if this CPU runs it and it was built, else the best one below it; returns the
/// one now in use. Process-wide.
SimdIsa set_batch_isa(SimdIsa isa) noexcept;
/// Lanes per vector of an instruction set (1 for scalar).
unsigned simd_width(SimdIsa isa) noexcept;
/// "scalar", "sse2", "avx2", "avx512".
const char* to_string(SimdIsa isa) noexcept;

/// Evaluates n = min(input sizes, output sizes) lanes on up to `threads` threads (0: all
/// hardware threads; fewer where a thread would get less work than it costs to start:
/// under 8192 SIMD analytic lanes, or 64 lanes of another model) and returns n. Never throws: an invalid lane (NaN, infinity, outside
/// the domain, an rk4 step beyond its stability limit) gets NaN outputs and
/// LaneStatus::invalid_input, and the other lanes are unaffected.
std::size_t solve_batch(const BatchInput& in, const BatchOutput& out, Model model, unsigned threads = 1,
                        const SolveOptions& options = {}) noexcept;

}  // namespace midair
