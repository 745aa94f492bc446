// Internal: what the closed-form approximations (analytic, chudinov2014) share.
#pragma once

#include <string>
#include <string_view>

#include "midair/error.hpp"
#include "midair/launch.hpp"

namespace midair::detail {

/// The approximations assume launch and landing at y = 0 in still air: invalid_input("wind"
/// or "height") otherwise, naming the model's formulas ("formulas (4)-(8)").
inline void require_level_still_air(const Launch& launch, std::string_view model, std::string_view formulas) {
    if (launch.wind == 0 && launch.height == 0) return;  // no message built (no allocation) on the hot path
    const std::string who = "0 for the " + std::string(model) + " model: " + std::string(formulas);
    if (launch.wind != 0) throw invalid_input("wind", format_value(launch.wind), who + " assume still air (use the exact or rk4 model)");
    throw invalid_input("height", format_value(launch.height), who + " assume launch and landing at y = 0 (use the exact or rk4 model)");
}

/// The curve through (0, 0), the apex (s_a, H) and (S, 0): y(s) = H s (S - s) / (s_a^2 +
/// (S - 2 s_a) s) -- formula (5) with (x, L, x_a), formula (9) with (t, T, t_a); Chudinov
/// (2014) uses the same two. 0 where the denominator vanishes (the vertical throw).
inline double apex_curve(double H, double S, double sa, double s) noexcept {
    const double den = sa * sa + (S - 2 * sa) * s;
    return den > 0 ? H * s * (S - s) / den : 0.0;
}

}  // namespace midair::detail
