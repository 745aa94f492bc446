// Internal: sine and cosine of an angle in degrees, accurate near 0 and 90 degrees.
#pragma once

#include <cmath>
#include <numbers>

namespace midair::detail {

struct SinCos {
    double s, c;
};

/// sin and cos of deg degrees, -90 <= deg <= 90. Beyond 45 degrees either side the
/// cosine is taken as the sine of the complement, whose argument 90 - |deg| is exact
/// (Sterbenz), so that cos keeps full relative precision near +-90 degrees.
inline SinCos sincos_deg(double deg) {
    constexpr double rad = std::numbers::pi / 180;
    if (deg < -45) {
        double r = (90 + deg) * rad;
        return {-std::cos(r), std::sin(r)};
    }
    if (deg <= 45) return {std::sin(deg * rad), std::cos(deg * rad)};
    double r = (90 - deg) * rad;
    return {std::cos(r), std::sin(r)};
}

/// atanh(s) for 0 <= s < 1 given c = sqrt(1 - s^2) accurately (from sincos_deg):
/// atanh(s) = log((1 + s)/c) = log1p(s (1 + s/(1 + c)) / c), a sum of positive terms
/// (1 - c = s^2/(1 + c)) in one call, accurate from 0 to 90 degrees.
inline double atanh_sc(double s, double c) { return std::log1p(s * (1 + s / (1 + c)) / c); }

}  // namespace midair::detail
