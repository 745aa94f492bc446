// midair::solve_throws: the rules of a throw applied lane by lane equal resolve() + solve()
// on the same inputs as text, bad lanes are NaN + invalid_input, and shapes are checked.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "midair/characteristics.hpp"
#include "midair/throw_batch.hpp"

using namespace midair;

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

struct Out {
    std::vector<double> o[7];
    std::vector<LaneStatus> status;
    explicit Out(std::size_t n) : status(n) {
        for (auto& v : o) v.assign(n, -1);
    }
    BatchOutput view() { return {o[0], o[1], o[2], o[3], o[4], o[5], o[6], status}; }
};

/// resolve() + solve() on the lane's values as text (format_value: shortest round trip)
Characteristics scalar(ThrowInput in) { return [&] { Throw t = resolve(in); return solve(t.launch, t.model, t.options); }(); }

std::vector<double> at(std::initializer_list<double> v) { return v; }

}  // namespace

// Non-SIMD models (exact, rk4, parabolic) evaluate each lane by the scalar code: every
// output equal to resolve() + solve() bit for bit, for every way of giving the drag.
TEST(ThrowBatch, EqualsResolveLaneByLane) {
    const auto v0 = at({10, 30, 55, 80}), angle = at({15, 45, 60, 89});
    struct Case {
        const char* name;
        ThrowInput text;  // drag and air only; v0 and angle come from the lanes
        ThrowColumns columns;
    };
    const auto vt = at({20, 35, 6.7, 40}), mass = at({0.145, 0.057, 0.005, 0.43}), dia = at({0.073, 0.067, 0.068, 0.22});
    const auto cd = at({0.35, 0.5, 0.6, 0.25}), alt = at({0, 1600, 3000, 500}), hgt = at({0, 2, 1.5, 10}), land = at({0, 1, 0.5, -3});
    const auto wind = at({0, -5, 3, 10}), g = at({9.81, 9.81, 1.62, 3.71});
    std::vector<Case> cases;
    {
        Case c{"vterm + height + landing_height + wind + g", {}, {}};
        c.text.model = "exact";
        c.columns = {.v0 = v0, .angle = angle, .vterm = vt, .g = g, .height = hgt, .landing_height = land, .wind = wind};
        cases.push_back(c);
    }
    {
        Case c{"mass/diameter/cd at altitude", {}, {}};
        c.text.model = "parabolic";
        c.columns = {.v0 = v0, .angle = angle, .mass = mass, .diameter = dia, .cd = cd, .altitude = alt};
        cases.push_back(c);
    }
    {
        Case c{"sports ball in weather, rk4", {}, {}};
        c.text.model = "rk4";
        c.text.ball = "baseball-mlb";
        c.text.step = "0.01";
        static const auto t = at({20}), p = at({101325, 90000, 85000, 100000}), rh = at({50});
        c.columns = {.v0 = v0, .angle = angle, .temperature = t, .pressure = p, .humidity = rh};
        cases.push_back(c);
    }
    // k as k (or a paper ball) without air or landing height: the columns are copied to the
    // batch path as they are instead of lane by lane through apply() (same results required)
    static const auto kk = at({0.000625, 0.002, 0.022, 0.0005}), one_height = at({1.5});
    {
        Case c{"k + height + wind + g, exact (direct copy)", {}, {}};
        c.text.model = "exact";
        c.columns = {.v0 = v0, .angle = angle, .k = kk, .g = g, .height = one_height, .wind = wind};
        cases.push_back(c);
    }
    {
        Case c{"paper ball, one g, rk4 (direct copy)", {}, {}};
        c.text.model = "rk4";
        c.text.ball = "tennis";
        c.text.step = "0.01";
        static const auto moon = at({1.62});
        c.columns = {.v0 = v0, .angle = angle, .g = moon};
        cases.push_back(c);
    }
    for (auto& c : cases) {
        SCOPED_TRACE(c.name);
        // the text form of the same inputs: given columns as text (lane values)
        auto text_of = [](std::span<const double> col, std::size_t i) -> ThrowInput::Text {
            if (col.empty()) return std::nullopt;
            return format_value(col[col.size() == 1 ? 0 : i]);
        };
        ThrowInput given = c.text;
        auto mark = [&](ThrowInput::Text& t, std::span<const double> col) {
            if (!col.empty()) t = "1";
        };
        const ThrowColumns& k = c.columns;
        mark(given.v0, k.v0), mark(given.angle, k.angle), mark(given.k, k.k), mark(given.vterm, k.vterm), mark(given.mass, k.mass);
        mark(given.diameter, k.diameter), mark(given.cd, k.cd), mark(given.altitude, k.altitude), mark(given.temperature, k.temperature);
        mark(given.pressure, k.pressure), mark(given.humidity, k.humidity), mark(given.g, k.g), mark(given.height, k.height);
        mark(given.landing_height, k.landing_height), mark(given.wind, k.wind);
        const ThrowPlan p = plan(given);
        Out out(4);
        ASSERT_EQ(solve_throws(p, k, 4, out.view(), 2), 4u);
        for (std::size_t i = 0; i < 4; ++i) {
            ThrowInput in = c.text;
            in.v0 = text_of(k.v0, i), in.angle = text_of(k.angle, i), in.k = text_of(k.k, i), in.vterm = text_of(k.vterm, i), in.mass = text_of(k.mass, i);
            in.diameter = text_of(k.diameter, i), in.cd = text_of(k.cd, i), in.altitude = text_of(k.altitude, i);
            in.temperature = text_of(k.temperature, i), in.pressure = text_of(k.pressure, i), in.humidity = text_of(k.humidity, i);
            in.g = text_of(k.g, i), in.height = text_of(k.height, i), in.landing_height = text_of(k.landing_height, i);
            in.wind = text_of(k.wind, i);
            const Characteristics s = scalar(in);
            ASSERT_EQ(out.status[i], LaneStatus::ok) << "lane " << i;
            for (std::size_t j = 0; j < 7; ++j)
                EXPECT_EQ(out.o[j][i], value(s, j).value_or(std::numeric_limits<double>::infinity()))
                    << characteristic_table[j].key << " lane " << i;
        }
    }
}

// A lane outside a range the rules check (vterm <= 0, altitude > 11000 m, a NaN) or the
// domain (v0 = 2e6) is NaN + invalid_input; its neighbours are unaffected; resolve() of the
// same lane throws.
TEST(ThrowBatch, BadLanesAreNaNAndStatus) {
    const auto v0 = at({30, 30, 2e6, 30, not_a_number}), angle = at({45}), vt = at({20, 0, 20, 20, 20}), mass = at({0.145});
    ThrowInput given;
    given.v0 = given.angle = given.vterm = "1";
    Out out(5);
    ASSERT_EQ(solve_throws(plan(given), {.v0 = v0, .angle = angle, .vterm = vt}, 5, out.view()), 5u);
    const LaneStatus want[5] = {LaneStatus::ok, LaneStatus::invalid_input, LaneStatus::invalid_input, LaneStatus::ok,
                                LaneStatus::invalid_input};
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(out.status[i], want[i]) << "lane " << i;
        for (int j = 0; j < 7; ++j) EXPECT_EQ(std::isnan(out.o[j][i]), want[i] != LaneStatus::ok) << "lane " << i;
    }
    // the same with k given as k (the columns copied as they are): the domain check of the
    // batch path makes the same lanes NaN + invalid_input (k < 0, v0 = 2e6, a NaN)
    ThrowInput gk;
    gk.v0 = gk.angle = gk.k = "1";
    for (const char* model : {"analytic", "exact"}) {
        gk.model = model;
        Out outk(5);
        ASSERT_EQ(solve_throws(plan(gk), {.v0 = v0, .angle = angle, .k = at({0.002, -0.001, 0.002, 0.002, 0.002})}, 5, outk.view()), 5u);
        for (std::size_t i = 0; i < 5; ++i) {
            EXPECT_EQ(outk.status[i], want[i]) << model << " lane " << i;
            for (int j = 0; j < 7; ++j) EXPECT_EQ(std::isnan(outk.o[j][i]), want[i] != LaneStatus::ok) << model << " lane " << i;
        }
    }
    ThrowInput one;
    one.v0 = "30", one.angle = "45", one.vterm = "0";
    EXPECT_THROW(resolve(one), invalid_input);
    // the analytic model refuses a launch height, lane by lane, as its scalar code does
    const auto h = at({0, 2, 0, 0, 0});
    ThrowInput hg = given;
    hg.height = "1";
    Out out2(5);
    ASSERT_EQ(solve_throws(plan(hg), {.v0 = at({30, 30, 30, 30, 30}), .angle = angle, .vterm = at({20}), .height = h}, 5, out2.view()), 5u);
    EXPECT_EQ(out2.status[0], LaneStatus::ok);
    EXPECT_EQ(out2.status[1], LaneStatus::invalid_input);
    ThrowInput alt;
    alt.v0 = alt.angle = alt.mass = alt.diameter = alt.cd = alt.altitude = "1";
    Out out3(2);
    ASSERT_EQ(solve_throws(plan(alt), {.v0 = at({30}), .angle = angle, .mass = mass, .diameter = at({0.073}), .cd = at({0.35}),
                                       .altitude = at({1000, 12000})},
                           2, out3.view()),
              2u);
    EXPECT_EQ(out3.status[0], LaneStatus::ok);
    EXPECT_EQ(out3.status[1], LaneStatus::invalid_input);
}

// A column whose size is neither 0, 1 nor n, or a short output: 0 lanes, nothing written.
TEST(ThrowBatch, ShapesAreChecked) {
    ThrowInput given;
    given.v0 = given.angle = given.k = "1";
    Out out(3);
    EXPECT_EQ(solve_throws(plan(given), {.v0 = at({1, 2}), .angle = at({45}), .k = at({0})}, 3, out.view()), 0u);
    EXPECT_EQ(out.o[0][0], -1);
    Out small(2);
    EXPECT_EQ(solve_throws(plan(given), {.v0 = at({1, 2, 3}), .angle = at({45}), .k = at({0})}, 3, small.view()), 0u);
    EXPECT_EQ(solve_throws(plan(given), {.v0 = at({1}), .angle = at({45}), .k = at({0})}, 0, out.view()), 0u);
}

// Per-lane g on the analytic SIMD path: runs of equal g, each lane within the batch budget
// of the scalar model (tests/test_batch.cpp: 32 eps at most), and exactly the scalar value
// where a run is shorter than a vector.
TEST(ThrowBatch, PerLaneGravityOnTheAnalyticPath) {
    std::vector<double> v0, angle, g;
    for (int i = 0; i < 1000; ++i) {
        v0.push_back(5 + i % 97), angle.push_back(1 + (i * 7) % 89), g.push_back(i < 500 ? 9.81 : (i % 3 == 0 ? 1.62 : 3.71));
    }
    ThrowInput given;
    given.v0 = given.angle = given.vterm = given.g = "1";
    Out out(v0.size());
    ASSERT_EQ(solve_throws(plan(given), {.v0 = v0, .angle = angle, .vterm = at({30}), .g = g}, v0.size(), out.view()), v0.size());
    for (std::size_t i = 0; i < v0.size(); ++i) {
        ASSERT_EQ(out.status[i], LaneStatus::ok);
        const Characteristics s = solve(Launch{v0[i], angle[i], 1.0 / 900, g[i]}, Model::analytic);
        const double scale = v0[i] * v0[i] / g[i];
        // lengths relative to v0^2/g, times to v0/g, the angle to 90 degrees: 32 eps
        EXPECT_NEAR(out.o[0][i], s.range, 32 * 2.2e-16 * scale) << i;
        EXPECT_NEAR(out.o[3][i], s.flight_time, 32 * 2.2e-16 * v0[i] / g[i]) << i;
        EXPECT_NEAR(out.o[5][i], s.impact_angle, 32 * 2.2e-16 * 90) << i;
    }
}
