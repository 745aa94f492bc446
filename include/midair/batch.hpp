// midair/batch.hpp -- many launches in one call: structure-of-arrays in and out, split
// across threads, never throwing.
//
// Status: the lanes are evaluated by the scalar code of each model, so the batch results
// equal the scalar results bit for bit (0 ulp; tests/test_batch.cpp). Explicit SIMD
// (xsimd/Highway) is not implemented yet: see docs/performance.md for the measured cost
// and what remains.
#pragma once

#include <cstddef>
#include <span>

#include "midair/model.hpp"

namespace midair {

enum class LaneStatus : unsigned char {
    ok = 0,             ///< the seven outputs hold the model's values
    invalid_input = 1,  ///< the lane's input is outside the domain: outputs are NaN
};

/// Inputs, one value per lane (all spans of the same length n; g is shared).
struct BatchInput {
    std::span<const double> v0, angle_deg, k;
    double g = 9.81;
};

/// Outputs, one value per lane (spans of length >= n). asymptote_x is +infinity where
/// there is no asymptote (k = 0: it is infinitely far), NaN only for invalid lanes.
struct BatchOutput {
    std::span<double> range, apex_x, max_height, flight_time, ascent_time, impact_angle, asymptote_x;
    std::span<LaneStatus> status;
};

/// Evaluates n = min(input sizes, output sizes) lanes on `threads` threads (0: all
/// hardware threads) and returns n. Never throws: an invalid lane (NaN, infinity, outside
/// the domain, an rk4 step beyond its stability limit) gets NaN outputs and
/// LaneStatus::invalid_input, and the other lanes are unaffected.
std::size_t solve_batch(const BatchInput& in, const BatchOutput& out, Model model, unsigned threads = 1,
                        const SolveOptions& options = {}) noexcept;

}  // namespace midair
