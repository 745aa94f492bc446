#include "midair/parabolic.hpp"

#include "angles.hpp"

namespace midair {

Characteristics solve_parabolic(const Launch& launch) {
    validate(launch);
    const auto [s0, c0] = detail::sincos_deg(launch.angle_deg);
    const double V02g = launch.v0 * launch.v0 / launch.g;
    Characteristics r;
    r.model = Model::parabolic;
    r.range = 2 * V02g * s0 * c0;
    r.apex_x = V02g * s0 * c0;
    r.max_height = V02g * s0 * s0 / 2;
    r.flight_time = 2 * launch.v0 * s0 / launch.g;
    r.ascent_time = launch.v0 * s0 / launch.g;
    r.impact_angle = -launch.angle_deg;
    return r;
}

}  // namespace midair
