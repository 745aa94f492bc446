// midair/launch.hpp -- the one input type of every model: a launch.
//
// A projectile leaves the origin with speed v0 at angle theta0 above the horizontal and
// moves under gravity g and the quadratic drag R = m g k V^2 (paper, section 2), until it
// returns to y = 0.
//
// Domain (checked by validate(); anything else throws midair::invalid_input):
//   1e-6 <= v0 <= 1e6 m/s, 1e-10 <= angle_deg <= 90 (or -90 <= angle_deg <= 0 when
//   height > 0: thrown level or downward from above the landing level), 0 <= k (s^2/m^2),
//   1e-6 <= g <= 1e4 m/s^2, k = 0 or 1e-200 <= p = k v0^2 <= 1e8 (dimensionless drag;
//   beyond 1e8 a flight is shorter than 1e-8 v0^2/g and none of the models has been
//   verified there; below 1e-200 the asymptote overflows),
//   height 0 or 1e-9 <= |height| <= 1e6 m, |wind| <= 1000 m/s, all finite.
// The lower limits keep every length (~v0^2/g >= 1e-16 m) and time far from underflow: the
// analytic and exact models were measured finite and right down to v0 = 1e-10 m/s and
// angles of 1e-14 deg, and fail only far below (v0 = 1e-100: NaN); the limits leave that
// margin. docs/errors.md has the domain of every input.
// Angles are in degrees in the API: degrees are what users give, and they let midair
// compute cos(theta0) near 90 degrees as sin(90 - theta0) without cancellation.
#pragma once

namespace midair {

struct Launch {
    double v0 = 0;         ///< launch speed V0, m/s
    double angle_deg = 0;  ///< launch angle theta0, degrees above the horizontal (negative: below)
    double k = 0;          ///< drag constant k = 1/V_term^2, s^2/m^2 (0: no drag)
    double g = 9.81;       ///< gravity, m/s^2
    /// Height of the launch point above the landing level, m (negative: the landing level
    /// is above the launch). The paper's formulas assume 0; the exact, rk4 and parabolic
    /// models take any height whose landing level lies below the apex. Heights are
    /// measured from the landing level: max_height is the apex's height above it.
    double height = 0;
    /// Constant horizontal wind, m/s (positive: tailwind, along +x). Drag acts on the
    /// velocity relative to the air. Supported by the exact and rk4 models (with wind there
    /// is no vertical asymptote); the analytic model refuses it; without drag (parabolic,
    /// k = 0) wind has no effect.
    double wind = 0;
};

/// Throws midair::invalid_input naming the first parameter outside the domain.
void validate(const Launch& launch);

/// Limits of the dimensionless drag p = k v0^2 accepted by validate() for k > 0. The upper
/// one: beyond it no model has been verified. The lower one: the asymptote grows like
/// (v0^2/g) ln(1/p) / p and must stay finite (below 1e221 m at the domain's extremes), and p
/// must not underflow to 0 while k > 0 (k = 6e-317 with v0 = 1e-6 did: no asymptote from
/// the formulas, NaN from the exact model). p below 1e-200 is drag-free to every digit
/// but x_as anyway: give k = 0.
inline constexpr double max_drag_parameter = 1e8, min_drag_parameter = 1e-200;
/// Lower limits of the speed (m/s), of a positive launch angle (degrees), of gravity (m/s^2)
/// and of a launch height other than 0 (m: a nanometre; the exact model was measured right
/// down to 1e-30 m and wrong at 1e-100 m for a level throw).
inline constexpr double min_speed = 1e-6, min_angle_deg = 1e-10, min_gravity = 1e-6, min_height = 1e-9;

/// The valid ranges as every message states them (one text per input, for every front end).
namespace domain {
inline constexpr const char* v0 = "a finite number in [1e-6, 1e6] (m/s)";
inline constexpr const char* angle = "a number in [1e-10, 90] (degrees), or in [-90, 0] with a launch height > 0";
inline constexpr const char* grid_angle = "a number in [1e-10, 90] (degrees)";
inline constexpr const char* k = "a finite number >= 0 (s^2/m^2)";
inline constexpr const char* g = "a finite number in [1e-6, 1e4] (m/s^2)";
inline constexpr const char* height = "0, or a finite number with 1e-9 <= |h| <= 1e6 (m)";
inline constexpr const char* wind = "a finite number in [-1000, 1000] (m/s)";
inline constexpr const char* step = "a number in (0, 1] (s)";
inline constexpr const char* range = "a finite number > 0 (m)";
}  // namespace domain

}  // namespace midair
