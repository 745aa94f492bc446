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

}  // namespace midair::detail
