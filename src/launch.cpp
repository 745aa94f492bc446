#include "midair/launch.hpp"

#include <fmt/format.h>

#include <cmath>

#include "midair/error.hpp"

namespace midair {
namespace {

void require(bool ok, const char* name, double value, const char* range) {
    if (!ok) throw invalid_input(name, format_value(value), range);
}



}  // namespace

void validate(const Launch& l) {
    // Comparisons are written so that NaN fails them.
    require(l.v0 >= min_speed && l.v0 <= 1e6, "v0", l.v0, domain::v0);
    require(l.angle_deg >= -90 && l.angle_deg <= 90 && !(l.angle_deg > 0 && l.angle_deg < min_angle_deg), "angle", l.angle_deg, domain::angle);
    require(l.k >= 0 && std::isfinite(l.k), "k", l.k, domain::k);
    require(l.g >= min_gravity && l.g <= 1e4, "g", l.g, domain::g);
    require(std::fabs(l.height) <= 1e6 && (l.height == 0 || std::fabs(l.height) >= min_height), "height", l.height, domain::height);
    require(std::fabs(l.wind) <= 1e3, "wind", l.wind, domain::wind);
    // at or below the horizon only from above the landing level
    if (l.angle_deg <= 0 && !(l.height > 0)) throw invalid_input("angle", format_value(l.angle_deg), domain::angle);
    double p = l.k * l.v0 * l.v0;
    if (!(p <= max_drag_parameter))
        throw invalid_input("k", format_value(l.k),
                            fmt::format("such that k v0^2 <= {:g} (here k v0^2 = {:g})", max_drag_parameter, p));
    if (l.k > 0 && !(p >= min_drag_parameter))
        throw invalid_input("k", format_value(l.k),
                            fmt::format("0, or such that k v0^2 >= {:g} (here k v0^2 = {:g}; so little drag is none: give 0)", min_drag_parameter, p));
}

}  // namespace midair
