// Property: a valid input never yields NaN or infinity (k > 0) and the characteristics are
// ordered as physics requires, over random launches spanning the whole domain, edges
// included (V0 1e-3..1e6 m/s, p = k V0^2 1e-15..1e8, theta0 down to 1e-9 deg and up to
// 90 deg, g 0.1..1e4).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "midair/midair.hpp"

namespace {

using namespace midair;

Launch random_launch(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0, 1);
    double v0 = std::pow(10, -3 + 9 * u(rng));
    double p = std::pow(10, -15 + 23 * u(rng));
    double r = u(rng), angle;
    if (r < 0.6) angle = 90 * u(rng) + 1e-9;
    else if (r < 0.8) angle = std::pow(10, -9 + 10 * u(rng));
    else angle = std::min(90.0, 90 - std::pow(10, -9 + 10 * u(rng)));
    double g = std::pow(10, -1 + 5 * u(rng));
    return {v0, angle, p / (v0 * v0), g};
}

void check(const Characteristics& c, const Launch& l) {
    SCOPED_TRACE(::testing::Message() << to_string(c.model) << " v0=" << l.v0 << " angle=" << l.angle_deg << " k=" << l.k << " g=" << l.g);
    for (double v : {c.range, c.apex_x, c.max_height, c.flight_time, c.ascent_time, c.impact_angle}) ASSERT_TRUE(std::isfinite(v));
    ASSERT_TRUE(c.asymptote_x.has_value() == (l.k > 0));
    if (c.asymptote_x) {
        ASSERT_TRUE(std::isfinite(*c.asymptote_x));
    }
    // ordering (relative slack for rounding): 0 <= x_a <= L <= x_as, 0 < t_a < T, -90 <= theta_d < 0
    const double s = 1e-12;
    EXPECT_GE(c.apex_x, 0);
    EXPECT_LE(c.apex_x, c.range * (1 + s));
    // L <= x_as holds for the true motion; the paper's formulas break it under extreme
    // drag (p > ~1e4: L from (6) and x_as from (7) are separate approximations), which
    // docs/accuracy.md records. So it is a property of the exact model only.
    if (c.asymptote_x && c.model == Model::exact) {
        EXPECT_LE(c.range, *c.asymptote_x * (1 + s));
    }
    EXPECT_GT(c.max_height, 0);
    EXPECT_GT(c.ascent_time, 0);
    EXPECT_LT(c.ascent_time, c.flight_time);
    EXPECT_GE(c.impact_angle, -90);
    EXPECT_LT(c.impact_angle, 0);
}

TEST(Property, AnalyticFiniteAndOrderedOverTheDomain) {
    std::mt19937_64 rng(20261214);
    for (int i = 0; i < 20000; ++i) {
        Launch l = random_launch(rng);
        check(solve_analytic(l), l);
        if (HasFatalFailure()) return;
    }
}

TEST(Property, ExactFiniteAndOrderedOverTheDomain) {
    std::mt19937_64 rng(7);
    for (int i = 0; i < 2000; ++i) {
        Launch l = random_launch(rng);
        check(solve_exact(l), l);
        if (HasFatalFailure()) return;
    }
}

}  // namespace
