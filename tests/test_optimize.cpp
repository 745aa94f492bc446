// Optimal angle, angles for a range, inverse problems, sweeps (issue: Table 2, Figures 4,
// 5, 7). References: the paper's Table 2, an independent mpmath optimization
// (tests/data/optimal_reference.csv), and round trips through solve().
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include <cmath>
#include <fstream>
#include <sstream>

#include "midair/midair.hpp"

namespace {

using namespace midair;

const Model all_models[] = {Model::analytic, Model::exact, Model::rk4, Model::parabolic};

// Table 2's analytic row, to the printed digits (half a unit of the last digit).
TEST(Optimal, Table2AnalyticRow) {
    struct R {
        double v0, k, angle, range;
    } rows[] = {{55, 0.000625, 38.7, 139.4}, {70, 0.002, 32.4, 85.1}, {80, 0.022, 24.1, 14.2}};
    for (auto r : rows) {
        auto o = optimal_angle({r.v0, 45, r.k, 9.81}, Model::analytic);
        EXPECT_NEAR(o.angle, r.angle, 0.05) << r.v0;
        EXPECT_NEAR(o.range, r.range, 0.05) << r.v0;
    }
}

// Against the mpmath optimization of the printed formulas and of the exact solution:
// the angle to 1e-6 deg and the range to 1e-9 relative (the requirements; the
// refinement by the root of dL/dtheta reaches ~1e-10 deg, Brent alone only ~1e-6).
TEST(Optimal, AgainstHighPrecisionOptimization) {
    std::ifstream in(std::string(MIDAIR_TEST_DATA) + "/optimal_reference.csv");
    std::string line;
    int n = 0;
    double worst_angle = 0, worst_range = 0;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line.rfind("case", 0) == 0) continue;
        std::stringstream ss(line);
        std::string name, v0, k, model, angle, range;
        std::getline(ss, name, ',');
        std::getline(ss, v0, ',');
        std::getline(ss, k, ',');
        std::getline(ss, model, ',');
        std::getline(ss, angle, ',');
        std::getline(ss, range, ',');
        auto o = optimal_angle({std::stod(v0), 45, std::stod(k), 9.81}, *parse_model(model));
        // Newton on the five-point dL/dtheta stops within ~1e-13 rad of its root, whose
        // truncation and rounding errors are ~1e-13 relative: 1e-9 deg leaves a factor of
        // ~10 over the measured worst (printed)
        EXPECT_NEAR(o.angle, std::stod(angle), 1e-9) << name << " " << model;
        EXPECT_NEAR(o.range / std::stod(range), 1.0, 1e-14) << name << " " << model;
        worst_angle = std::max(worst_angle, std::fabs(o.angle - std::stod(angle)));
        worst_range = std::max(worst_range, std::fabs(o.range / std::stod(range) - 1));
        ++n;
    }
    std::printf("optimal vs mpmath: worst angle %.2g deg, range %.2g relative (%d cases)\n", worst_angle, worst_range, n);
    EXPECT_GE(n, 8);
}

// Both angles round-trip through solve for every model, also within 1e-7 of the maximum
// range (where the two roots merge) and for a tiny range (high angle near vertical).
TEST(Angles, RoundTripEveryModel) {
    const Launch base{70, 45, 0.002, 9.81};
    for (Model m : all_models) {
        auto opt = optimal_angle(base, m);
        for (double target : {60.0, opt.range * (1 - 1e-7), 1e-3}) {
            auto a = angles_for_range(target, base, m);
            ASSERT_TRUE(a.reachable) << to_string(m) << " " << target;
            EXPECT_LT(a.low, opt.angle);
            EXPECT_GT(a.high, opt.angle);
            for (double angle : {a.low, a.high}) {
                Launch l = base;
                l.angle_deg = angle;
                // 1e-10 relative: TOMS 748 stops at a bracket of a few ulps in the angle;
                // near the maximum the slope is small but the target is then far from 0.
                // Near 90 deg L is proportional to 90 - angle, so the angle's own ulp in
                // degrees limits L to 2 ulp(90) / (90 - angle) relative: allowed on top.
                double lim = 1e-10 + 2 * (std::nextafter(90.0, 100.0) - 90.0) / (90 - angle);
                EXPECT_NEAR(solve(l, m).range / target, 1.0, lim) << to_string(m) << " " << target << " " << angle;
            }
        }
        // near the maximum both roots are close to the optimum: |dtheta| ~ sqrt(2e-7 / 4) rad
        auto near = angles_for_range(opt.range * (1 - 1e-7), base, m);
        EXPECT_LT(near.high - near.low, 0.1);
        EXPECT_GT(angles_for_range(1e-3, base, m).high, 89.99);
    }
}

TEST(Angles, Unreachable) {
    auto a = angles_for_range(200, {70, 45, 0.002, 9.81}, Model::analytic);
    EXPECT_FALSE(a.reachable);
    EXPECT_NEAR(a.max.range, 85.14, 0.01);
    EXPECT_THROW(angles_for_range(-1, {70, 45, 0.002, 9.81}, Model::analytic), invalid_input);
}

// The paper reads 9 and 63 deg (tennis), 7 and 77 deg (baseball) off its Figure 4; the
// notes compute 8.9/63.0 and 7.3/76.5 from the formulas.
TEST(Angles, PaperSixtyMetres) {
    auto t = angles_for_range(60, {70, 45, 0.002, 9.81}, Model::analytic);
    EXPECT_NEAR(t.low, 8.9, 0.05);
    EXPECT_NEAR(t.high, 63.0, 0.05);
    auto b = angles_for_range(60, {55, 45, 0.000625, 9.81}, Model::analytic);
    EXPECT_NEAR(b.low, 7.3, 0.05);
    EXPECT_NEAR(b.high, 76.5, 0.05);
}

TEST(Inverse, SpeedAndDragRoundTrip) {
    for (Model m : all_models) {
        auto v = speed_for_range(100, {1, 30, 0.002, 9.81}, m);
        ASSERT_TRUE(v) << to_string(m);
        EXPECT_NEAR(solve({*v, 30, 0.002, 9.81}, m).range / 100, 1.0, 1e-10) << to_string(m);
        if (m == Model::parabolic) continue;  // the parabola does not depend on k
        auto k = drag_for_range(100, {60, 30, 0, 9.81}, m);
        ASSERT_TRUE(k) << to_string(m);
        EXPECT_NEAR(solve({60, 30, *k, 9.81}, m).range / 100, 1.0, 1e-10) << to_string(m);
    }
    // a measured throw: the drag recovered from its range is the drag that made it
    double L = solve_exact({40, 35, 0.0013, 9.81}).range;
    EXPECT_NEAR(*drag_for_range(L, {40, 35, 0, 9.81}, Model::exact) / 0.0013, 1.0, 1e-9);
}

TEST(Rk4, RejectsUnstableSteps) {
    // shuttlecock smashed at 1e4 m/s: g k v0 = 2158 /s, so 1 ms is far past stability
    EXPECT_THROW(solve_rk4({1e4, 30, 0.022, 9.81}), invalid_input);
    EXPECT_NO_THROW(solve_rk4({1e4, 30, 0.022, 9.81}, 1e-5));
}

TEST(Inverse, Unreachable) {
    // more than the drag-free range: no k >= 0 reaches it
    EXPECT_FALSE(drag_for_range(1000, {60, 30, 0, 9.81}, Model::exact));
    // with drag the range grows only logarithmically in V0; the domain caps k V0^2
    EXPECT_FALSE(speed_for_range(1e7, {1, 30, 0.022, 9.81}, Model::analytic));
}

// A sweep gives exactly what solve gives at each point, in order, on several threads.
TEST(Sweep, EqualsSolvePointByPoint) {
    SweepSpec s;
    s.v0 = {10, 80, 3, false};
    s.angle = {1, 89, 7, false};
    s.k = {1e-4, 1e-2, 5, true};
    std::vector<SweepPoint> got;
    sweep(s, 2, [&](std::span<const SweepPoint> b) {
        got.insert(got.end(), b.begin(), b.end());
        return true;
    });
    ASSERT_EQ(got.size(), 105u);
    EXPECT_EQ(got[0].launch.k, 1e-4);
    EXPECT_EQ(got[4].launch.k, 1e-2);  // log axis ends exactly at stop
    EXPECT_EQ(got[5].launch.angle_deg, 1 + 88.0 / 6);
    // the analytic sweep runs on the batch path's SIMD lanes: within 64 eps of the scalar
    // model (the per-output budgets of tests/test_batch.cpp are 16-32 eps)
    const double tol = 64 * std::numeric_limits<double>::epsilon();
    for (const auto& p : got) {
        auto c = solve_analytic(p.launch);
        EXPECT_NEAR(p.result.range / c.range, 1, tol);
        EXPECT_NEAR(p.result.flight_time / c.flight_time, 1, tol);
        ASSERT_EQ(c.asymptote_x.has_value(), p.result.asymptote_x.has_value());
        EXPECT_NEAR(*p.result.asymptote_x / *c.asymptote_x, 1, tol);
    }
    // other models: each point is solve() itself
    s.model = Model::exact;
    s.v0.count = s.angle.count = s.k.count = 2;
    got.clear();
    sweep(s, 2, [&](std::span<const SweepPoint> b) {
        got.insert(got.end(), b.begin(), b.end());
        return true;
    });
    ASSERT_EQ(got.size(), 8u);
    for (const auto& p : got) EXPECT_EQ(solve_exact(p.launch).range, p.result.range);
}

TEST(Sweep, StopsWhenTheSinkSaysSoAndValidatesCorners) {
    SweepSpec s;
    s.v0 = {50, 50, 1, false};
    s.angle = {1, 89, 100, false};
    s.k = {1e-4, 1e-2, 1000, false};  // 100 000 points: more than one block
    std::size_t seen = 0;
    sweep(s, 2, [&](std::span<const SweepPoint> b) {
        seen += b.size();
        return false;
    });
    EXPECT_EQ(seen, sweep_block);  // one block
    s.k.stop = 1e9;          // k v0^2 beyond the domain at a corner
    EXPECT_THROW(sweep(s, 2, [](auto) { return true; }), invalid_input);
    // a model's own limit (rk4 unstable at 1 ms for a shuttlecock at 1e4 m/s) is found at
    // the corners too, before the sink sees anything and never inside a worker thread
    s.v0 = {1e4, 1e4, 1, false};
    s.k = {0.022, 0.022, 1, false};
    s.model = Model::rk4;
    bool called = false;
    EXPECT_THROW(sweep(s, 2, [&](auto) { return called = true; }), invalid_input);
    EXPECT_FALSE(called);
}

// From a height: without drag the optimum has the closed form sin(theta) =
// 1 / sqrt(2 + 2 g h / v0^2), L_max = (v0^2/g) sqrt(1 + 2 g h / v0^2) (Lichtman's result);
// with drag, exact and rk4 at 0.25 ms (independent integrations; rk4 L error ~4e-11 there,
// 1e-8 at 1 ms scaled by step^4) agree on the optimum.
// The optimizer's angle is good to ~1e-9 deg (Optimal.AgainstHighPrecisionOptimization).
TEST(Optimal, FromAHeight) {
    for (double h : {2.0, 10.0, -3.0}) {
        Launch l{30, 45, 0, 9.81, h};
        auto o = optimal_angle(l, Model::parabolic);
        double q = 2 * 9.81 * h / (30.0 * 30.0);
        EXPECT_NEAR(o.angle, std::asin(1 / std::sqrt(2 + q)) * 180 / M_PI, 1e-8) << h;
        EXPECT_NEAR(o.range / (30.0 * 30.0 / 9.81 * std::sqrt(1 + q)), 1, 1e-13) << h;
    }
    Launch l{30, 45, 0.002, 9.81, 10};
    auto e = optimal_angle(l, Model::exact), r = optimal_angle(l, Model::rk4, SolveOptions{2.5e-4});
    EXPECT_NEAR(e.angle, r.angle, 1e-6);
    EXPECT_NEAR(e.range / r.range, 1, 1e-10);
    EXPECT_LT(e.angle, optimal_angle({30, 45, 0.002, 9.81, 0}, Model::exact).angle);  // lower from a height
    auto a = angles_for_range(40, l, Model::exact);
    ASSERT_TRUE(a.reachable);
    for (double ang : {a.low, a.high}) {
        Launch t = l;
        t.angle_deg = ang;
        EXPECT_NEAR(solve_exact(t).range / 40, 1, 1e-10) << ang;
    }
    // a landing level 3 m above the launch: low angles never get up there. At 30 m both
    // angles land there; at 12 m the lowest angle that reaches the level already lands
    // beyond, so only the high angle exists (low = high)
    Launch up{30, 45, 0.002, 9.81, -3};
    for (double target : {30.0, 12.0}) {
        auto b = angles_for_range(target, up, Model::exact);
        ASSERT_TRUE(b.reachable) << target;
        for (double ang : {b.low, b.high}) {
            Launch t = up;
            t.angle_deg = ang;
            EXPECT_NEAR(solve_exact(t).range / target, 1, 1e-10) << target << " " << ang;
        }
        if (target == 12.0) EXPECT_EQ(b.low, b.high);
        else EXPECT_LT(b.low, b.high - 10);
    }
    auto v = speed_for_range(30, {1, 35, 0.002, 9.81, -3}, Model::exact);  // low speeds never reach the level
    ASSERT_TRUE(v.has_value());
    EXPECT_NEAR(solve_exact({*v, 35, 0.002, 9.81, -3}).range / 30, 1, 1e-10);
}

}  // namespace
