// midair/optimize.hpp -- inverse problems on the range L(theta0, V0, k) of any model
// (paper, section 4: the optimal angle, two angles for one range, Table 2, Figure 4).
//
// All functions take a Launch whose field that is solved for is ignored (angle_deg for
// optimal_angle and angles_for_range, v0 for speed_for_range, k for drag_for_range) and
// validate the others (midair::invalid_input). L is increasing in V0, decreasing in k, and
// unimodal in theta0 for every model, which is what the bracketing relies on.
//
// The optimal angle: Newton's method on dL/dtheta0 = 0 with central differences of step
// 1e-3 rad (three points while the step is large, then five: truncation ~1e-13 relative,
// rounding ~1e-13), from a start that is already close: for the analytic model the vertex
// of a parabola through the best of 16 angles evaluated in one SIMD batch (and each
// Newton step's five points in one batch), for the other models the analytic optimum
// (within ~0.2 deg, Table 2). Where Newton cannot proceed (L not concave at an iterate, a
// step over 10 deg, an iterate within 2 steps of 0 or 90 deg), Boost's Brent minimizer
// and TOMS 748 on the five-point dL/dtheta0 take over. Measured against an mpmath
// optimization: within 3.2e-10 deg (tests/test_optimize.cpp), where Brent alone stops at
// ~sqrt(eps) ~ 1e-6 deg on a flat maximum. Roots in angle, speed and drag are solved by
// TOMS 748 to a bracket of a few ulps.
#pragma once

#include <optional>

#include "midair/launch.hpp"
#include "midair/model.hpp"

namespace midair {

struct Optimum {
    double angle = 0;  ///< theta0 that maximizes the range, degrees
    double range = 0;  ///< the maximum range L_max, m
};

/// The launch angle in (0, 90) deg that maximizes the range at launch.v0, launch.k.
/// Throws invalid_input("height") when the landing level lies above even the vertical
/// throw's apex (no angle reaches it).
Optimum optimal_angle(const Launch& launch, Model model, const SolveOptions& options = {});

struct AnglesForRange {
    bool reachable = false;  ///< false when range exceeds the maximum range
    double low = 0, high = 0;  ///< the two angles giving the range, degrees (low <= high)
    Optimum max;               ///< the optimum (always computed)
};

/// Both launch angles that give the range (m) at launch.v0, launch.k. With the landing level
/// above the launch (height < 0), angles too low to reach it do not land; when even the
/// lowest angle that does lands beyond the range, only one angle exists and low = high.
/// Throws invalid_input("range", ...) unless 0 < range is finite.
AnglesForRange angles_for_range(double range, const Launch& launch, Model model, const SolveOptions& options = {});

/// The launch speed that gives the range at launch.angle_deg, launch.k; nullopt when the
/// range is beyond what the domain allows (V0 <= 1e6 m/s, k V0^2 <= 1e8).
std::optional<double> speed_for_range(double range, const Launch& launch, Model model, const SolveOptions& options = {});

/// The drag constant k that gives the range at launch.v0, launch.angle_deg; nullopt when
/// the range exceeds the drag-free range (k = 0) or needs k V0^2 > 1e8. Throws
/// invalid_input("model") for the parabolic model (its range does not depend on k).
std::optional<double> drag_for_range(double range, const Launch& launch, Model model, const SolveOptions& options = {});

}  // namespace midair
