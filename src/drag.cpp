#include "midair/drag.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "midair/error.hpp"

namespace midair {
namespace {

constexpr std::array<BallPreset, 3> presets{{
    {"baseball", 0.000625, 40.0, "paper, section 4: V_term = 40 m/s, k = 0.000625 s^2/m^2"},
    {"tennis", 0.002, 22.0, "paper, section 4: V_term = 22 m/s, k printed as 0.002 s^2/m^2"},
    {"shuttlecock", 0.022, 6.7, "paper, section 4: V_term = 6.7 m/s, k printed as 0.022 s^2/m^2"},
}};

void positive(double v, const char* name, const char* unit) {
    if (!(v > 0 && std::isfinite(v)))
        throw invalid_input(name, format_value(v), std::string("a finite number > 0 (") + unit + ")");
}

}  // namespace

double k_from_terminal_speed(double vterm) {
    positive(vterm, "vterm", "m/s");
    return 1 / (vterm * vterm);
}

double k_from_physical(double mass, double diameter, double cd, double rho, double g) {
    positive(mass, "mass", "kg");
    positive(diameter, "diameter", "m");
    positive(cd, "cd", "dimensionless");
    positive(rho, "rho", "kg/m^3");
    positive(g, "g", "m/s^2");
    double S = std::numbers::pi * diameter * diameter / 4;
    return rho * cd * S / (2 * mass * g);
}

std::span<const BallPreset> ball_presets() { return presets; }

std::optional<BallPreset> find_ball(std::string_view name) {
    for (const auto& b : presets)
        if (b.name == name) return b;
    return std::nullopt;
}

}  // namespace midair
