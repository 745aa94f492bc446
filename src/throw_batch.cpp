#include "midair/throw_batch.hpp"

#include <algorithm>
#include <initializer_list>
#include <limits>
#include <new>
#include <vector>

namespace midair {

std::size_t solve_throws(const ThrowPlan& plan, const ThrowColumns& c, std::size_t n, const BatchOutput& out, unsigned threads) noexcept {
    const std::initializer_list<std::span<const double>> columns = {c.v0,       c.angle,    c.k,           c.vterm,    c.mass, c.diameter,
                                                                    c.cd,       c.rho,      c.altitude,    c.temperature,
                                                                    c.pressure, c.humidity, c.g,           c.height,   c.landing_height,
                                                                    c.wind};
    for (auto col : columns)
        if (col.size() > 1 && col.size() != n) return 0;
    for (auto s : {out.range.size(), out.apex_x.size(), out.max_height.size(), out.flight_time.size(), out.ascent_time.size(),
                   out.impact_angle.size(), out.asymptote_x.size(), out.status.size()})
        if (s < n) return 0;
    if (n == 0) return 0;
    try {
        // one Launch per lane by the rules of a throw, then the batch path on them
        std::vector<double> v0(n), angle(n), k(n), g(n), height(n), wind(n);
        std::vector<unsigned char> bad(n, 0);
        auto at = [](std::span<const double> col, std::size_t i, double fallback) {
            return col.empty() ? fallback : col[col.size() == 1 ? 0 : i];
        };
        const ThrowValues defaults;
        for (std::size_t i = 0; i < n; ++i) {
            ThrowValues v;
            v.v0 = at(c.v0, i, defaults.v0), v.angle = at(c.angle, i, defaults.angle), v.k = at(c.k, i, defaults.k);
            v.vterm = at(c.vterm, i, 0), v.mass = at(c.mass, i, 0), v.diameter = at(c.diameter, i, 0), v.cd = at(c.cd, i, 0);
            v.rho = at(c.rho, i, 0), v.altitude = at(c.altitude, i, 0), v.temperature = at(c.temperature, i, 0);
            v.pressure = at(c.pressure, i, 0), v.humidity = at(c.humidity, i, 0), v.g = at(c.g, i, defaults.g);
            v.height = at(c.height, i, 0), v.landing_height = at(c.landing_height, i, 0), v.wind = at(c.wind, i, 0);
            const LaneThrow lane = apply(plan, v);
            v0[i] = lane.launch.v0, angle[i] = lane.launch.angle_deg, k[i] = lane.launch.k;
            g[i] = lane.launch.g, height[i] = lane.launch.height, wind[i] = lane.launch.wind;
            bad[i] = !lane.bad.empty();
        }
        BatchInput in{v0, angle, k, defaults.g, {}, {}, {}};
        if (c.g.size() == 1) in.g = c.g[0];
        else if (!c.g.empty()) in.g_lanes = g;
        if (!c.height.empty() || !c.landing_height.empty()) in.height = height;
        if (!c.wind.empty()) in.wind = wind;
        solve_batch(in, out, plan.model, threads, plan.options);
        constexpr double nan = std::numeric_limits<double>::quiet_NaN();
        for (std::size_t i = 0; i < n; ++i)
            if (bad[i]) {
                out.range[i] = out.apex_x[i] = out.max_height[i] = out.flight_time[i] = nan;
                out.ascent_time[i] = out.impact_angle[i] = out.asymptote_x[i] = nan;
                out.status[i] = LaneStatus::invalid_input;
            }
    } catch (const std::bad_alloc&) {
        return 0;
    }
    return n;
}

}  // namespace midair
