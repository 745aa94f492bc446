// midair/sweep.hpp -- the characteristics over a grid of launches (surface L(theta0, k) of
// the paper's Figure 5, accuracy maps, parameter studies), on several threads.
#pragma once

#include <cstddef>

#include <functional>
#include <span>
#include <string_view>

#include "midair/characteristics.hpp"
#include "midair/launch.hpp"
#include "midair/model.hpp"

namespace midair {

/// count values from start to stop inclusive, equally spaced, or geometrically if log.
/// count = 1 is the single value start.
struct Axis {
    double start = 0, stop = 0;
    int count = 1;
    bool log = false;
    double at(int i) const;
};

/// Most values one axis may have (sweep, contour, Python's midair.sweep).
inline constexpr long long max_axis_count = 100000;

/// An axis by the one rule of every front end: count a whole number in [1, max_axis_count];
/// a log axis needs start and stop > 0. `typed` is the axis as the user wrote it, for the
/// message: invalid_input naming the input as `spelling` spells it.
Axis make_axis(std::string_view canonical, double start, double stop, double count, bool log, std::string_view typed,
               Spelling spelling = Spelling::cli);

struct SweepSpec {
    Axis v0, angle, k;  ///< angle in degrees
    double g = 9.81;
    Model model = Model::analytic;
    SolveOptions options;
    std::size_t size() const { return std::size_t(v0.count) * angle.count * k.count; }
};

struct SweepPoint {
    Launch launch;
    Characteristics result;
};

/// Points per block handed to the sink (the last block may be shorter).
inline constexpr std::size_t sweep_block = 16384;

/// Evaluates every grid point in the order v0 (outermost), angle, k (innermost), on
/// `threads` threads (0: all hardware threads), in blocks; sink receives each block in
/// order and returns false to stop early (the points already delivered stay delivered).
/// Throws invalid_input before any work when a corner of the grid is outside the domain or
/// the model's limits (all are monotone along each axis, so the corners decide).
void sweep(const SweepSpec& spec, unsigned threads, const std::function<bool(std::span<const SweepPoint>)>& sink);

}  // namespace midair
