// The chudinov2014 model (midair/chudinov2014.hpp): the check values of the notes, an
// 80-digit mpmath evaluation of the formulas as printed (tests/data/chudinov2014_reference.csv,
// the analytic model's 860 launches), and the trajectory's closed-form anchors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "midair/chudinov2014.hpp"
#include "midair/error.hpp"
#include "midair/model.hpp"
#include "midair/parabolic.hpp"
#include "midair/trajectory.hpp"
#include "reference.hpp"

namespace {

using namespace midair;
constexpr double eps = std::numeric_limits<double>::epsilon();

// The check values of ../shared/notes/approximations.md (computed from the formulas, equal
// to a public implementation's test suite), to 1e-12 relative as the issue asks: the
// formulas are a dozen operations, each within an ulp, so 1e-12 (4500 eps) is loose.
TEST(Chudinov2014, NoteCheckValues) {
    Launch l{.v0 = 40, .angle_deg = 45, .k = 0.000625, .g = 9.81};
    auto c = solve_chudinov2014(l);
    EXPECT_NEAR(c.max_height / 30.124204894444784, 1, 1e-12);
    EXPECT_NEAR(c.flight_time / 4.956422116743423, 1, 1e-12);
    EXPECT_NEAR(c.range / 95.65705593280346, 1, 1e-12);
    EXPECT_NEAR(c.ascent_time / 2.296528039058196, 1, 1e-12);
    EXPECT_NEAR(c.apex_x / 53.68046900427694, 1, 1e-12);
    EXPECT_NEAR(c.impact_angle / -58.55508414563741, 1, 1e-12);
    EXPECT_FALSE(c.asymptote_x.has_value());
    EXPECT_EQ(c.model, Model::chudinov2014);
    l.angle_deg = 30;
    c = solve_chudinov2014(l);
    EXPECT_NEAR(c.max_height / 16.309887869520892, 1, 1e-12);
    EXPECT_NEAR(c.apex_x / 50.80404447278348, 1, 1e-12);
}

// Tolerance 64 eps relative: the worst measured is printed; a dozen roundings and libm's
// sin/cos/log1p/sqrt/atan (an ulp or two each), with cancellation only in t_a = (T - k H
// V_a)/2, whose two terms differ by a factor >= 2 on the whole domain (k H V_a / T <=
// s0 c0 / (2 sqrt(2 s0 (s0 + A))) < 1/2). Lengths that vanish at 90 deg: absolute, scale V0^2/g.
TEST(Chudinov2014, AgainstEightyDigitFormulas) {
    int checked = 0;
    auto worst = test::compare_with_reference("chudinov2014_reference.csv", solve_chudinov2014, [](int) { return 64 * eps; }, &checked);
    for (int i = 0; i < 6; ++i) std::printf("chudinov2014 vs 80-digit formulas: worst %-12s %.2f eps\n", test::names[i], worst[i] / eps);
    EXPECT_GT(checked, 4000);
}

// k = 0: the parabola (10), to rounding
TEST(Chudinov2014, ZeroDragIsTheParabola) {
    for (double a : {5.0, 30.0, 45.0, 60.0, 85.0}) {
        const Launch l{.v0 = 30, .angle_deg = a, .k = 0, .g = 9.81};
        const auto c = solve_chudinov2014(l), p = solve_parabolic(l);
        EXPECT_NEAR(c.range / p.range, 1, 8 * eps) << a;
        EXPECT_NEAR(c.apex_x / p.apex_x, 1, 8 * eps) << a;
        EXPECT_NEAR(c.max_height / p.max_height, 1, 8 * eps) << a;
        EXPECT_NEAR(c.flight_time / p.flight_time, 1, 8 * eps) << a;
        EXPECT_NEAR(c.ascent_time / p.ascent_time, 1, 8 * eps) << a;
        EXPECT_NEAR(c.impact_angle / p.impact_angle, 1, 64 * eps) << a;  // atan of a ratio of squares
    }
}

// The trajectory passes through its anchors: y(0) = y(L) = 0, y(x_a) = H; x(0) = 0,
// x(t_a) = x_a, x(T) = L; y(t_a) = H; and x(t) increases.
TEST(Chudinov2014, TrajectoryAnchors) {
    for (double a : {10.0, 45.0, 70.0, 89.0})
        for (double p : {1e-3, 0.5, 1.5, 30.0}) {
            const Launch l{.v0 = 40, .angle_deg = a, .k = p / 1600, .g = 9.81};
            const Chudinov2014Launch cl(l);
            const auto& c = cl.characteristics();
            EXPECT_EQ(cl.height_at_x(0), 0);
            EXPECT_NEAR(cl.height_at_x(c.range), 0, 4 * eps * c.max_height);
            EXPECT_NEAR(cl.height_at_x(c.apex_x) / c.max_height, 1, 8 * eps);
            EXPECT_NEAR(cl.height_at_t(c.ascent_time) / c.max_height, 1, 8 * eps);
            EXPECT_NEAR(cl.x_at_t(0), 0, 4 * eps * c.range);
            EXPECT_NEAR(cl.x_at_t(c.ascent_time) / c.apex_x, 1, 16 * eps);
            EXPECT_NEAR(cl.x_at_t(c.flight_time) / c.range, 1, 16 * eps);
            double prev = -1;
            for (int i = 0; i <= 200; ++i) {
                const double x = cl.x_at_t(c.flight_time * i / 200);
                EXPECT_GT(x, prev) << a << " " << p << " " << i;
                prev = x;
            }
            const Trajectory tr = trajectory(l, Model::chudinov2014, 11, Curve::t);
            ASSERT_EQ(tr.columns.size(), 3u);
            EXPECT_DOUBLE_EQ(tr.points.back()[1], cl.x_at_t(c.flight_time));  // T * 10 / 10: an ulp of T
        }
}

TEST(Chudinov2014, VerticalThrowAndRefusals) {
    const auto c = solve_chudinov2014({.v0 = 30, .angle_deg = 90, .k = 0.001, .g = 9.81});
    EXPECT_EQ(c.range, 0);
    EXPECT_EQ(c.impact_angle, -90);
    EXPECT_GT(c.max_height, 0);
    EXPECT_THROW(solve_chudinov2014({.v0 = 30, .angle_deg = 45, .k = 0.001, .g = 9.81, .height = 2}), invalid_input);
    EXPECT_THROW(solve_chudinov2014({.v0 = 30, .angle_deg = 45, .k = 0.001, .g = 9.81, .wind = 1}), invalid_input);
    EXPECT_THROW(solve_chudinov2014({.v0 = 30, .angle_deg = 95, .k = 0.001, .g = 9.81}), invalid_input);
    EXPECT_EQ(parse_model("chudinov2014"), Model::chudinov2014);
    EXPECT_EQ(to_string(Model::chudinov2014), "chudinov2014");
}

}  // namespace
