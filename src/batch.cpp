#include "midair/batch.hpp"

#include <algorithm>
#include <limits>
#include <thread>
#include <vector>

#include "midair/characteristics.hpp"
#include "midair/error.hpp"
#include "midair/launch.hpp"

namespace midair {

std::size_t solve_batch(const BatchInput& in, const BatchOutput& out, Model model, unsigned threads,
                        const SolveOptions& options) noexcept {
    std::size_t n = std::min({in.v0.size(), in.angle_deg.size(), in.k.size()});
    for (auto s : {out.range.size(), out.apex_x.size(), out.max_height.size(), out.flight_time.size(), out.ascent_time.size(),
                   out.impact_angle.size(), out.asymptote_x.size(), out.status.size()})
        n = std::min(n, s);
    auto lanes = [&](std::size_t lo, std::size_t hi) {
        constexpr double nan = std::numeric_limits<double>::quiet_NaN();
        for (std::size_t i = lo; i < hi; ++i) {
            try {
                Characteristics c = solve({in.v0[i], in.angle_deg[i], in.k[i], in.g}, model, options);
                out.range[i] = c.range;
                out.apex_x[i] = c.apex_x;
                out.max_height[i] = c.max_height;
                out.flight_time[i] = c.flight_time;
                out.ascent_time[i] = c.ascent_time;
                out.impact_angle[i] = c.impact_angle;
                out.asymptote_x[i] = c.asymptote_x.value_or(std::numeric_limits<double>::infinity());
                out.status[i] = LaneStatus::ok;
            } catch (...) {  // invalid_input, or bad_alloc in the exact trajectory: a bad lane
                out.range[i] = out.apex_x[i] = out.max_height[i] = out.flight_time[i] = nan;
                out.ascent_time[i] = out.impact_angle[i] = out.asymptote_x[i] = nan;
                out.status[i] = LaneStatus::invalid_input;
            }
        }
    };
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    threads = unsigned(std::min<std::size_t>(threads, std::max<std::size_t>(1, n / 64)));  // >= 64 lanes a thread
    try {
        std::vector<std::jthread> pool;
        const std::size_t per = (n + threads - 1) / threads;
        for (unsigned t = 1; t < threads; ++t) pool.emplace_back(lanes, std::min(n, t * per), std::min(n, (t + 1) * per));
        lanes(0, std::min(n, per));
    } catch (...) {
        lanes(0, n);  // no thread could be started: do it all here (idempotent per lane)
    }
    return n;
}

}  // namespace midair
