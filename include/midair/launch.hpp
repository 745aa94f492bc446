// midair/launch.hpp -- the one input type of every model: a launch.
//
// A projectile leaves the origin with speed v0 at angle theta0 above the horizontal and
// moves under gravity g and the quadratic drag R = m g k V^2 (paper, section 2), until it
// returns to y = 0.
//
// Domain (checked by validate(); anything else throws midair::invalid_input):
//   0 < v0 <= 1e6 m/s, 0 < angle_deg <= 90 (or -90 <= angle_deg <= 0 when height > 0:
//   thrown level or downward from above the landing level), 0 <= k (s^2/m^2), 0 < g <= 1e4 m/s^2,
//   p = k v0^2 <= 1e8 (dimensionless drag; beyond it a flight is shorter than 1e-8 v0^2/g
//   and none of the models has been verified there), |height| <= 1e6 m, all finite.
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

/// Upper limit of the dimensionless drag p = k v0^2 accepted by validate().
inline constexpr double max_drag_parameter = 1e8;

}  // namespace midair
