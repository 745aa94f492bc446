// libFuzzer: any bit pattern as a Launch (v0, angle, k, g, height, wind) through every model
// and the batch API. Each result is finite and ordered (docs/accuracy.md's invariants) or
// the input is refused with invalid_input; the batch lane agrees. Anything else aborts.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "midair/midair.hpp"

using namespace midair;

namespace {

void require(bool ok) {
    if (!ok) std::abort();
}

bool check(const Launch& l, Model m) {
    Characteristics c;
    try {
        c = solve(l, m);
    } catch (const invalid_input&) {
        return false;
    }
    for (double v : {c.range, c.apex_x, c.max_height, c.flight_time, c.ascent_time, c.impact_angle}) require(std::isfinite(v));
    if (c.asymptote_x) require(std::isfinite(*c.asymptote_x));
    require(c.ascent_time >= 0 && c.ascent_time < c.flight_time);
    require(c.impact_angle < 0 && c.impact_angle > (l.wind != 0 ? -180 : -90.0000001));
    if (l.wind == 0) {
        const double s = 1e-12 * std::fabs(c.range) + 1e-300;
        require(c.apex_x >= 0 && c.apex_x <= c.range + s);
    }
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    double f[6] = {55, 45, 0.001, 9.81, 0, 0};
    std::memcpy(f, data, std::min(size, sizeof f));
    const Launch l{f[0], f[1], f[2], f[3], f[4], f[5]};
    // a stiff fall (g k h0 large: a slow drop from high up at terminal speed) takes the
    // exact model up to its 1e7-step limit before it refuses: seconds under ASan, so such
    // inputs are left to the unit tests
    if (!(std::fabs(l.g * l.k * l.height) < 1e4)) return 0;
    for (Model m : {Model::analytic, Model::exact, Model::parabolic}) check(l, m);
    // rk4 costs up to 1e8 steps on valid input: only where the flight is short
    try {
        if (solve_exact(l).flight_time < 100) check(l, Model::rk4);
    } catch (const invalid_input&) {
    }
    if (l.height == 0 && l.wind == 0) {
        double out[7];
        LaneStatus st;
        const double v0 = l.v0, a = l.angle_deg, k = l.k;
        solve_batch({{&v0, 1}, {&a, 1}, {&k, 1}, l.g}, {{out, 1}, {out + 1, 1}, {out + 2, 1}, {out + 3, 1}, {out + 4, 1}, {out + 5, 1}, {out + 6, 1}, {&st, 1}},
                    Model::analytic);
        bool scalar_ok = true;
        try {
            solve(l, Model::analytic);
        } catch (const invalid_input&) {
            scalar_ok = false;
        }
        require((st == LaneStatus::ok) == scalar_ok);
    }
    return 0;
}
