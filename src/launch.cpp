#include "midair/launch.hpp"

#include <fmt/format.h>

#include <cmath>

#include "midair/error.hpp"

namespace midair {
namespace {

void require(bool ok, const char* name, double value, const char* range) {
    if (!ok) throw invalid_input(name, format_value(value), range);
}

constexpr const char* angle_range = "a number in (0, 90] (degrees), or in [-90, 0] with a launch height > 0";

}  // namespace

void validate(const Launch& l) {
    // Comparisons are written so that NaN fails them.
    require(l.v0 > 0 && l.v0 <= 1e6, "v0", l.v0, "a finite number in (0, 1e6] (m/s)");
    require(l.angle_deg >= -90 && l.angle_deg <= 90, "angle", l.angle_deg, angle_range);
    require(l.k >= 0 && std::isfinite(l.k), "k", l.k, "a finite number >= 0 (s^2/m^2)");
    require(l.g > 0 && l.g <= 1e4, "g", l.g, "a finite number in (0, 1e4] (m/s^2)");
    require(std::fabs(l.height) <= 1e6, "height", l.height, "a finite number in [-1e6, 1e6] (m)");
    require(std::fabs(l.wind) <= 1e3, "wind", l.wind, "a finite number in [-1000, 1000] (m/s)");
    // at or below the horizon only from above the landing level
    if (l.angle_deg <= 0 && !(l.height > 0)) throw invalid_input("angle", format_value(l.angle_deg), angle_range);
    double p = l.k * l.v0 * l.v0;
    if (!(p <= max_drag_parameter))
        throw invalid_input("k", format_value(l.k),
                            fmt::format("such that k v0^2 <= {:g} (here k v0^2 = {:g})", max_drag_parameter, p));
}

}  // namespace midair
