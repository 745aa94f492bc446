#include "midair/sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <barrier>
#include <cmath>
#include <exception>
#include <span>
#include <thread>
#include <vector>

#include "midair/batch.hpp"
#include "midair/error.hpp"

namespace midair {

double Axis::at(int i) const {
    if (count <= 1) return start;
    if (i == count - 1) return stop;  // exactly the end point, no rounding drift
    double f = double(i) / (count - 1);
    return log ? start * std::pow(stop / start, f) : start + (stop - start) * f;
}

Axis make_axis(std::string_view canonical, double start, double stop, double count, bool log, std::string_view typed, Spelling spelling) {
    const std::string name = spell(canonical, spelling);
    if (!(count >= 1 && count <= double(max_axis_count) && count == std::floor(count)))
        throw invalid_input(std::string(canonical), std::string(typed), "",
                            fmt::format("{} = '{}': the count must be a whole number in [1, {}]", name, typed, max_axis_count));
    if (log && !(start > 0 && stop > 0))
        throw invalid_input(std::string(canonical), std::string(typed), "", fmt::format("{} = '{}': a log axis needs start and stop > 0", name, typed));
    Axis a;
    a.start = start, a.stop = stop, a.count = int(count), a.log = log;
    return a;
}

void sweep(const SweepSpec& spec, unsigned threads, const std::function<bool(std::span<const SweepPoint>)>& sink) {
    for (const Axis* a : {&spec.v0, &spec.angle, &spec.k})
        if (a->count < 1) throw invalid_input("count", std::to_string(a->count), "an integer >= 1");
    // Every constraint of the domain and of the models (k v0^2 <= 1e8, the rk4 step's
    // g k v0 step <= 0.1) is monotone in each axis, so solving at the eight corners
    // validates the whole grid before any work: the sink sees all points or none.
    for (double v : {spec.v0.start, spec.v0.stop})
        for (double a : {spec.angle.start, spec.angle.stop})
            for (double k : {spec.k.start, spec.k.stop}) solve({v, a, k, spec.g}, spec.model, spec.options);
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t n = spec.size(), nA = spec.angle.count, nK = spec.k.count;
    const std::size_t block = sweep_block;
    std::vector<SweepPoint> buf(std::min(n, block));
    std::vector<std::vector<double>> scratch(threads);  // the batch path's arrays, per thread
    std::vector<std::vector<LaneStatus>> scratch_status(threads);
    std::size_t first = 0, m = 0;  // the block in hand: points [first, first + m)
    auto work = [&](unsigned t, std::size_t lo, std::size_t hi) {
        for (std::size_t j = lo; j < hi; ++j) {
            std::size_t i = first + j;
            buf[j].launch = Launch{spec.v0.at(int(i / (nA * nK))), spec.angle.at(int(i / nK % nA)), spec.k.at(int(i % nK)), spec.g};
        }
        if (spec.model != Model::analytic) {
            for (std::size_t j = lo; j < hi; ++j) buf[j].result = solve(buf[j].launch, spec.model, spec.options);
            return;
        }
        // the analytic model through the batch path (SIMD lanes), structure of arrays
        const std::size_t len = hi - lo;
        std::vector<double>& a = scratch[t];  // allocated once: no page faults per block
        std::vector<LaneStatus>& st = scratch_status[t];
        a.resize(10 * len);
        st.resize(len);
        auto col = [&](int c) { return std::span<double>(a.data() + c * len, len); };
        for (std::size_t j = 0; j < len; ++j)
            col(0)[j] = buf[lo + j].launch.v0, col(1)[j] = buf[lo + j].launch.angle_deg, col(2)[j] = buf[lo + j].launch.k;
        solve_batch({col(0), col(1), col(2), spec.g}, {col(3), col(4), col(5), col(6), col(7), col(8), col(9), st}, Model::analytic, 1,
                    spec.options);
        for (std::size_t j = 0; j < len; ++j) {
            Characteristics& c = buf[lo + j].result;
            if (st[j] != LaneStatus::ok) {
                c = solve(buf[lo + j].launch, spec.model, spec.options);  // throws the lane's invalid_input
                continue;
            }
            c.model = Model::analytic;
            c.range = col(3)[j], c.apex_x = col(4)[j], c.max_height = col(5)[j], c.flight_time = col(6)[j];
            c.ascent_time = col(7)[j], c.impact_angle = col(8)[j];
            if (std::isinf(col(9)[j])) c.asymptote_x.reset();
            else c.asymptote_x = col(9)[j];
        }
    };

    // A pool started once: the threads meet at `start` before each block and at `done`
    // after it (a thread costs ~100 us to start here; a block of analytic lanes takes
    // about 2 ms). An exception in a worker (none is expected after the corner check) is
    // carried to this thread and rethrown after the block, never left to terminate.
    std::vector<std::exception_ptr> errors(threads);
    std::barrier start(threads), done(threads);
    bool finished = false;
    unsigned used = 1;  // threads taking part: this one and the pool
    auto part = [&](unsigned t) {
        const std::size_t per = (m + used - 1) / used, lo = std::min(m, t * per), hi = std::min(m, (t + 1) * per);
        if (lo >= hi) return;
        try {
            work(t, lo, hi);
        } catch (...) {
            errors[t] = std::current_exception();
        }
    };
    // std::thread (clang 14's libc++ has no std::jthread), joined after the pool's release
    std::vector<std::thread> pool;
    struct Join {
        std::vector<std::thread>& pool;
        ~Join() {
            for (auto& th : pool) th.join();
        }
    } join{pool};
    try {
        for (unsigned t = 1; t < threads; ++t, ++used)
            pool.emplace_back([&, t] {
                for (;;) {
                    start.arrive_and_wait();
                    if (finished) return;
                    part(t);
                    done.arrive_and_wait();
                }
            });
    } catch (...) {  // fewer threads than asked for: the others leave both barriers
    }
    for (unsigned t = used; t < threads; ++t) start.arrive_and_drop(), done.arrive_and_drop();
    struct Release {  // on every way out (the sink's stop, an exception): release the pool
        bool& finished;
        std::barrier<>& start;
        ~Release() {
            finished = true;
            start.arrive_and_wait();
        }
    } release{finished, start};
    for (first = 0; first < n; first += block) {
        m = std::min(block, n - first);
        start.arrive_and_wait();
        part(0);
        done.arrive_and_wait();
        for (const auto& e : errors)
            if (e) std::rethrow_exception(e);
        if (!sink(std::span<const SweepPoint>(buf.data(), m))) return;
    }
}

}  // namespace midair
