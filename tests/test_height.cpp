// Launch height: the exact model (quadratures, theta as variable) against rk4 (Cartesian
// time stepping, an independent method) at a small step, the closed forms with a height,
// and the refusals (analytic model; landing level above the apex).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "midair/midair.hpp"
#include "reference.hpp"

namespace {

using namespace midair;

// rk4 at 0.1 ms has a truncation error ~1e-14 relative on these flights; 1e-9 is the issue's
// requirement for heights (it asks 1e-9 against an independent integration).
TEST(Height, ExactAgreesWithRk4) {
    for (double h0 : {1.0, 10.0, -1.0, 100.0}) {
        for (double angle : {5.0, 30.0, 60.0, 85.0}) {
            Launch l{40, angle, 0.000643, 9.81, h0};
            if (h0 < 0 && angle < 10) continue;  // the rise is below 1 m there: unreachable
            auto e = test::values(solve_exact(l)), r = test::values(solve_rk4(l, 1e-4));
            for (int i = 0; i < 6; ++i)
                EXPECT_NEAR(*e[i] / *r[i], 1.0, 1e-9) << test::names[i] << " h0=" << h0 << " angle=" << angle;
        }
    }
}

// A slow ball from a height ends its flight falling at terminal speed: the impact angle
// approaches -90 deg like exp(-g k y), e^-134 to e^-120000 here, below any double, where
// the exact model finishes the descent by the vertical fall's closed forms (exact.cpp,
// psi_floor). Against rk4 (step chosen so that g k V step <= 0.005: truncation ~1e-12);
// before that closed form the exact model returned T = 2.4 s for a 21 s flight.
TEST(Height, TerminalFallFromAHeight) {
    struct Case {
        double v0, angle, k, h0, step;
    };
    for (const Case& c : {Case{1.0249, 1.6812, 0.43966, 31.3617, 1e-4}, Case{3.7776, 5.8839, 1.0, 35.3643, 1e-4},
                          Case{106.726, 0.015241, 0.21766, 34.0247, 2e-5}, Case{8.0, 60.0, 0.5, 20.0, 1e-4}}) {
        Launch l{c.v0, c.angle, c.k, 9.81, c.h0};
        auto e = test::values(solve_exact(l)), r = test::values(solve_rk4(l, c.step));
        for (int i = 0; i < 6; ++i) EXPECT_NEAR(*e[i] / *r[i], 1.0, 1e-9) << test::names[i] << " v0=" << c.v0 << " h0=" << c.h0;
        // the fall's time at terminal speed alone bounds the flight time from below
        EXPECT_GT(*e[3], c.h0 * std::sqrt(c.k));
    }
}

// Random launches from a height, weighted toward slow balls (k log-uniform in 2e-3..2,
// V0 1..10 m/s, heights 1..20 m: many end falling at terminal speed), against rk4 with its
// step at 0.001/(g k V), at most 0.1 ms (rk4's L of a near-vertical throw, half a mm here,
// is 1.75e-7 off at 1 ms and 3e-14 at 0.01 ms). 7 of 400 such launches were wrong by up to
// 99.8 % in T before the vertical fall's closed form (2026-12-16), and one gave L = NaN
// after it until the tail below a vanishing psi_d was dropped.
TEST(Height, RandomSlowBallsAgreeWithRk4) {
    std::mt19937_64 rng(20261216);
    std::uniform_real_distribution<double> U(0, 1);
    for (int i = 0; i < 60; ++i) {
        const double angle = i % 3 == 0 ? 90 - std::pow(10, -3 + 3 * U(rng)) : (i % 3 == 1 ? std::pow(10, -2 + 2 * U(rng)) : 0.5 + 89 * U(rng));
        // k up to 2, V0 up to 10 m/s, 20 m: rk4's steps stay below ~2e6 a launch
        const double v0 = 1 + 9 * U(rng), k = 2 * std::pow(10, -3 * U(rng)), h0 = 1 + 19 * U(rng);
        Launch l{v0, angle, k, 9.81, h0};
        const double step = std::min(1e-4, 0.001 / (l.g * k * std::max(v0, 1 / std::sqrt(k))));
        auto e = test::values(solve_exact(l)), r = test::values(solve_rk4(l, step));
        for (int j = 0; j < 6; ++j)
            EXPECT_NEAR(*e[j] / *r[j], 1.0, 1e-7) << test::names[j] << " v0=" << v0 << " angle=" << angle << " k=" << k << " h0=" << h0;
    }
}

TEST(Height, ClosedFormsWithHeight) {
    // no drag: the parabola from a height, against rk4 (exact for a quadratic y(t))
    Launch l{20, 35, 0, 9.81, 3};
    auto p = solve_parabolic(l), e = solve_exact(l), r = solve_rk4(l, 1e-3);
    EXPECT_NEAR(p.range / r.range, 1.0, 1e-12);
    EXPECT_NEAR(e.flight_time / r.flight_time, 1.0, 1e-12);
    EXPECT_NEAR(p.max_height, 3 + std::pow(20 * std::sin(35 * M_PI / 180), 2) / (2 * 9.81), 1e-12);
    // vertical throw from 2 m with drag: the descent through rise + 2 m
    Launch v{30, 90, 0.002, 9.81, 2};
    auto ev = solve_exact(v), rv = solve_rk4(v, 1e-4);
    EXPECT_NEAR(ev.flight_time / rv.flight_time, 1.0, 1e-9);
    EXPECT_NEAR(ev.max_height / rv.max_height, 1.0, 1e-9);
}

TEST(Height, Refusals) {
    EXPECT_THROW(solve_analytic({40, 30, 0.001, 9.81, 1}), invalid_input);
    for (Model m : {Model::exact, Model::rk4, Model::parabolic}) {
        try {
            solve({10, 30, 0.001, 9.81, -50}, m);  // the apex is ~1.2 m above the launch
            ADD_FAILURE() << to_string(m);
        } catch (const invalid_input& ex) {
            EXPECT_EQ(ex.parameter(), "height");
        }
    }
    auto pts = ExactLaunch({40, 30, 0.001, 9.81, 1.5}).sample(3);
    EXPECT_EQ(pts.front().y, 1.5);
    EXPECT_NEAR(pts.back().y, 0, 1e-9);
}

// Level and downward launches from a height (theta0 in [-90, 0]): the exact model
// integrates the Cartesian equations (Dormand-Prince at 1e-14) and adds the asymptote by a
// theta-quadrature of (2) with the signed theta0; rk4 at 0.1 ms (truncation ~1e-14) is the
// independent reference, to the 1e-9. The apex is the launch point.
TEST(Height, BelowTheHorizon) {
    for (double angle : {0.0, -10.0, -45.0, -89.0, -90.0}) {
        for (double h0 : {2.0, 30.0}) {
            Launch l{30, angle, 0.002, 9.81, h0};
            auto ec = solve_exact(l), rc = solve_rk4(l, 1e-4);
            EXPECT_EQ(ec.apex_x, 0.0);
            EXPECT_EQ(ec.ascent_time, 0.0);
            EXPECT_EQ(ec.max_height, h0);
            auto e = test::values(ec), r = test::values(rc);
            for (int i : {0, 3, 5, 6}) {  // L, T, theta_d, x_as (0 where both are 0: straight down)
                if (*r[i] == 0) EXPECT_EQ(*e[i], 0.0) << test::names[i];
                else EXPECT_NEAR(*e[i] / *r[i], 1.0, 1e-9) << test::names[i] << " angle=" << angle << " h0=" << h0;
            }
        }
    }
    // no drag: the parabola thrown downward, closed form (t = (vy + sqrt(vy^2 + 2 g h0)) / g)
    Launch l{30, -10, 0, 9.81, 20};
    auto pc = solve_parabolic(l), ec = solve_exact(l);
    const double vy = 30 * std::sin(-10 * M_PI / 180), T = (vy + std::sqrt(vy * vy + 2 * 9.81 * 20)) / 9.81;
    EXPECT_NEAR(pc.flight_time / T, 1.0, 1e-15);
    EXPECT_NEAR(ec.range / (30 * std::cos(10 * M_PI / 180) * T), 1.0, 1e-15);
    EXPECT_EQ(pc.max_height, 20.0);
    EXPECT_EQ(ec.ascent_time, 0.0);
    // downward needs a height: the angle is what is refused
    for (auto bad : {Launch{30, -10, 0.002, 9.81, 0}, Launch{30, 0, 0.002, 9.81, -1}, Launch{30, -90.5, 0.002, 9.81, 5}}) {
        try {
            solve_exact(bad);
            ADD_FAILURE() << bad.angle_deg;
        } catch (const invalid_input& ex) {
            EXPECT_EQ(ex.parameter(), "angle");
        }
    }
}

}  // namespace

namespace {

// The check: a baseball hit from 1 m into a 3 m/s headwind. The exact model (with
// wind: adaptive Dormand-Prince at 1e-14 with events on its dense output) against rk4 at
// 0.1 ms (fixed-step classical Runge-Kutta with Hermite events): 1e-9 on every
// characteristic (there is no asymptote with wind).
TEST(Wind, BaseballFromOneMetreIntoAHeadwind) {
    for (double wind : {-3.0, 3.0, -10.0}) {
        Launch l{40, 30, find_sports_ball("baseball-mlb")->k(1.225, 9.81), 9.81, 1.0, wind};
        auto e = solve_exact(l), r = solve_rk4(l, 1e-4);
        auto ve = test::values(e), vr = test::values(r);
        for (int i = 0; i < 6; ++i) EXPECT_NEAR(*ve[i] / *vr[i], 1.0, 1e-9) << test::names[i] << " wind " << wind;
        EXPECT_FALSE(e.asymptote_x.has_value());
        EXPECT_FALSE(r.asymptote_x.has_value());
    }
    // a tailwind carries further than still air, a headwind less
    Launch still{40, 30, 0.000643, 9.81, 1.0, 0.0}, tail = still, head = still;
    tail.wind = 3, head.wind = -3;
    EXPECT_GT(solve_exact(tail).range, solve_exact(still).range);
    EXPECT_LT(solve_exact(head).range, solve_exact(still).range);
    // the wind path at a vanishing wind tends to the quadrature path
    Launch tiny = still;
    tiny.wind = 1e-12;
    EXPECT_NEAR(solve_exact(tiny).range / solve_exact(still).range, 1.0, 1e-11);
    EXPECT_THROW(solve_analytic(tail), invalid_input);
}

}  // namespace
