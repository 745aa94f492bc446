#include "midair/throw_batch.hpp"

#include <algorithm>
#include <initializer_list>
#include <limits>
#include <new>
#include <system_error>
#include <thread>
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
        // blocks of lanes small enough to stay in cache: one Launch per lane by the rules of a
        // throw into the block's buffers, then the batch path on them (one thread a part)
        constexpr std::size_t block = 2048;
        auto part = [&](std::size_t lo, std::size_t hi) {
            std::vector<double> v0(block), angle(block), k(block), g(block), height(block), wind(block);
            std::vector<unsigned char> bad(block);
            auto at = [](std::span<const double> col, std::size_t i, double fallback) {
                return col.empty() ? fallback : col[col.size() == 1 ? 0 : i];
            };
            const ThrowValues defaults;
            for (std::size_t b0 = lo; b0 < hi; b0 += block) {
                const std::size_t m = std::min(block, hi - b0);
                for (std::size_t j = 0; j < m; ++j) {
                    const std::size_t i = b0 + j;
                    ThrowValues v;
                    v.v0 = at(c.v0, i, defaults.v0), v.angle = at(c.angle, i, defaults.angle), v.k = at(c.k, i, defaults.k);
                    v.vterm = at(c.vterm, i, 0), v.mass = at(c.mass, i, 0), v.diameter = at(c.diameter, i, 0), v.cd = at(c.cd, i, 0);
                    v.rho = at(c.rho, i, 0), v.altitude = at(c.altitude, i, 0), v.temperature = at(c.temperature, i, 0);
                    v.pressure = at(c.pressure, i, 0), v.humidity = at(c.humidity, i, 0), v.g = at(c.g, i, defaults.g);
                    v.height = at(c.height, i, 0), v.landing_height = at(c.landing_height, i, 0), v.wind = at(c.wind, i, 0);
                    const LaneThrow lane = apply(plan, v);
                    v0[j] = lane.launch.v0, angle[j] = lane.launch.angle_deg, k[j] = lane.launch.k;
                    g[j] = lane.launch.g, height[j] = lane.launch.height, wind[j] = lane.launch.wind;
                    bad[j] = !lane.bad.empty();
                }
                auto first = [m](std::vector<double>& x) { return std::span<const double>(x.data(), m); };
                BatchInput in{first(v0), first(angle), first(k), defaults.g};
                if (c.g.size() == 1) in.g = c.g[0];
                else if (!c.g.empty()) in.g_lanes = first(g);
                if (!c.height.empty() || !c.landing_height.empty()) in.height = first(height);
                if (!c.wind.empty()) in.wind = first(wind);
                auto sub = [&](std::span<double> s) { return s.subspan(b0, m); };
                const BatchOutput o{sub(out.range),       sub(out.apex_x),       sub(out.max_height), sub(out.flight_time),
                                    sub(out.ascent_time), sub(out.impact_angle), sub(out.asymptote_x), out.status.subspan(b0, m)};
                solve_batch(in, o, plan.model, 1, plan.options);
                constexpr double nan = std::numeric_limits<double>::quiet_NaN();
                for (std::size_t j = 0; j < m; ++j)
                    if (bad[j]) {
                        const std::size_t i = b0 + j;
                        out.range[i] = out.apex_x[i] = out.max_height[i] = out.flight_time[i] = nan;
                        out.ascent_time[i] = out.impact_angle[i] = out.asymptote_x[i] = nan;
                        out.status[i] = LaneStatus::invalid_input;
                    }
            }
        };
        // threads as solve_batch chooses them: worth starting for >= 8192 analytic lanes, 64 of another model
        if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
        const std::size_t min_lanes = plan.model == Model::analytic ? 8192 : 64;
        threads = unsigned(std::min<std::size_t>(threads, std::max<std::size_t>(1, n / min_lanes)));
        const std::size_t per = ((n + threads - 1) / threads + block - 1) / block * block;
        std::vector<std::thread> pool;
        std::size_t started_to = std::min(n, per);
        try {
            for (unsigned t = 1; t < threads && t * per < n; ++t) {
                pool.emplace_back(part, t * per, std::min(n, (t + 1) * per));
                started_to = std::min(n, (t + 1) * per);
            }
        } catch (const std::system_error&) {
            // no further thread: its lanes are done here
        }
        part(0, std::min(n, per));
        if (started_to < n) part(started_to, n);
        for (auto& th : pool) th.join();
    } catch (const std::bad_alloc&) {
        return 0;
    }
    return n;
}

}  // namespace midair
