// The boundary of the domain (midair/launch.hpp), walked for every input, every model and
// the batch API: the smallest and largest accepted values, the next doubles outside them,
// subnormals, zero, infinities and NaN. For each: the result is finite and ordered, or the
// input is refused (scalar: invalid_input; batch: LaneStatus::invalid_input with NaN), and
// the scalar and batch APIs agree on which.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "midair/midair.hpp"

namespace {

using namespace midair;
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan_ = std::numeric_limits<double>::quiet_NaN();
constexpr double tiny = std::numeric_limits<double>::denorm_min();

double below(double x) { return std::nextafter(x, -inf); }
double above(double x) { return std::nextafter(x, inf); }

/// finite and ordered as physics requires, or refused; true when it gave values
bool finite_or_refused(const Launch& l, Model m, Characteristics* out = nullptr) {
    SCOPED_TRACE(::testing::Message() << to_string(m) << " v0=" << l.v0 << " angle=" << l.angle_deg << " k=" << l.k << " g=" << l.g
                                      << " h=" << l.height << " w=" << l.wind);
    Characteristics c;
    try {
        c = solve(l, m);
    } catch (const invalid_input&) {
        return false;  // refused: the one documented way
    }
    for (double v : {c.range, c.apex_x, c.max_height, c.flight_time, c.ascent_time, c.impact_angle}) EXPECT_TRUE(std::isfinite(v));
    if (c.asymptote_x) {
        EXPECT_TRUE(std::isfinite(*c.asymptote_x));
    }
    const double s = 1e-12;  // rounding slack of the orderings
    if (l.wind != 0) {
        // a headwind may carry the ball back behind the launch point (exact and rk4 agree:
        // v0 = 55, 45 deg, k = 0.001, wind -1000 m/s lands at L = -1802.76 m, theta_d =
        // -179.45 deg): then L and x_a are negative and theta_d lies in (-180, -90)
        EXPECT_LT(c.ascent_time, c.flight_time);
        EXPECT_GT(c.impact_angle, -180);
        EXPECT_LT(c.impact_angle, 0);
        if (out) *out = c;
        return true;
    }
    EXPECT_GE(c.apex_x, 0);
    EXPECT_LE(c.apex_x, c.range * (1 + s));
    EXPECT_GE(c.ascent_time, 0);
    EXPECT_LT(c.ascent_time, c.flight_time);
    if (std::fabs(l.angle_deg) < 90) {  // a vertical throw lands where it started: L = 0
        EXPECT_GT(c.range, 0);
    } else {
        EXPECT_EQ(c.range, 0);
    }
    EXPECT_GE(c.impact_angle, -90);
    EXPECT_LT(c.impact_angle, 0);
    if (out) *out = c;
    return true;
}

const std::vector<double> v0s{nan_, -inf, -1, 0, tiny, 1e-300, below(min_speed), min_speed, 1, 55, 1e6, above(1e6), inf};
const std::vector<double> angles{nan_, -90.5, -90, -45, below(0.0), 0, tiny, below(min_angle_deg), min_angle_deg, 1e-6, 45, 89.999, 90, above(90.0)};
const std::vector<double> gs{nan_, 0, tiny, below(min_gravity), min_gravity, 1.62, 9.81, 1e4, above(1e4), inf};
// k given through p = k v0^2 (the dimensionless drag), at the limits
const std::vector<double> ps{nan_, -1, below(0.0), 0, tiny, 1e-300, below(min_drag_parameter), min_drag_parameter, 1e-15, 1, max_drag_parameter,
                             above(max_drag_parameter), inf};

TEST(Domain, EveryInputsBoundaryEveryModel) {
    const Launch base{55, 45, 0.001, 9.81};
    for (Model m : models()) {
        for (double v : v0s) {
            Launch l = base;
            l.v0 = v;
            finite_or_refused(l, m);
        }
        for (double a : angles) {
            Launch l = base;
            l.angle_deg = a;
            finite_or_refused(l, m);
            l.height = 2;  // from above the landing level: level and downward throws too
            if (!is_approximation(m)) finite_or_refused(l, m);
        }
        for (double g : gs) {
            Launch l = base;
            l.g = g;
            finite_or_refused(l, m);
        }
        for (double p : ps) {
            Launch l = base;
            l.k = p / (l.v0 * l.v0);
            finite_or_refused(l, m);
        }
        for (double h : {nan_, -1e6, -10.0, -min_height, -below(min_height), -1e-300, 0.0, tiny, 1e-300, below(min_height), min_height, 1e6, above(1e6)}) {
            // rk4 from 1e6 m falls ~3e4 s at terminal speed: 3e7 steps, 18 s; a valid run,
            // too slow for this walk (the other models cover the value)
            if (m == Model::rk4 && h == 1e6) continue;
            Launch l = base;
            l.height = h;
            finite_or_refused(l, m);
        }
        for (double w : {nan_, -1000.0, -1e-300, 1e-300, 1000.0, above(1000.0)}) {
            Launch l = base;
            l.wind = w;
            finite_or_refused(l, m);
        }
        if (HasFailure()) return;
    }
}

// The corners of the domain together: extreme speeds with extreme gravity and drag.
TEST(Domain, CornersTogether) {
    for (Model m : {Model::analytic, Model::exact, Model::parabolic, Model::chudinov2014})
        for (double v : {min_speed, 1.0, 1e6})
            for (double g : {min_gravity, 9.81, 1e4})
                for (double a : {min_angle_deg, 1e-3, 45.0, 89.9999, 90.0})
                    // a hair inside: k = p / v0^2 times v0^2 rounds by an ulp either way
                    for (double p : {0.0, 2 * min_drag_parameter, 1e-8, 1.0, 1e4, max_drag_parameter * (1 - 1e-15)}) {
                        const Launch l{v, a, p / (v * v), g};
                        EXPECT_TRUE(finite_or_refused(l, m) || !(l.k >= 0 && std::isfinite(l.k)))
                            << "a corner inside the domain was refused: " << to_string(m) << " v0=" << v << " g=" << g << " angle=" << a << " p=" << p;
                        if (HasFailure()) return;
                    }
}

// The batch API gives a lane the values of the scalar path or refuses it exactly when
// the scalar path refuses, on every boundary value of v0, angle, p and g.
TEST(Domain, BatchAgreesWithScalarOnWhatIsRefused) {
    std::vector<double> v0, ang, k;
    std::vector<double> g_of;
    for (double v : v0s)
        for (double a : angles)
            for (double p : {0.0, below(min_drag_parameter), min_drag_parameter, 1e-15, 1.0, max_drag_parameter, above(max_drag_parameter)}) {
                v0.push_back(v);
                ang.push_back(a);
                k.push_back(std::isfinite(v) && v > 0 ? p / (v * v) : 0.001);
            }
    const std::size_t n = v0.size();
    for (double g : gs) {
        for (Model m : {Model::analytic, Model::exact}) {
            std::vector<double> o[7];
            for (auto& x : o) x.assign(n, -1);
            std::vector<LaneStatus> st(n);
            solve_batch({v0, ang, k, g}, {o[0], o[1], o[2], o[3], o[4], o[5], o[6], st}, m, 2);
            for (std::size_t i = 0; i < n; ++i) {
                Characteristics c;
                const bool ok = finite_or_refused({v0[i], ang[i], k[i], g}, m, &c);
                ASSERT_EQ(st[i] == LaneStatus::ok, ok) << to_string(m) << " lane " << i << " v0=" << v0[i] << " angle=" << ang[i] << " k=" << k[i]
                                                       << " g=" << g;
                if (!ok) {
                    for (auto& x : o) EXPECT_TRUE(std::isnan(x[i]));
                    continue;
                }
                // the batch budget of tests/test_batch.cpp (32 eps the widest); exact lanes
                // run the scalar code
                const double tol = m == Model::exact ? 0 : 32 * std::numeric_limits<double>::epsilon();
                EXPECT_NEAR(o[0][i], c.range, tol * c.range);
                EXPECT_EQ(std::isinf(o[6][i]), !c.asymptote_x.has_value());
            }
        }
    }
}

}  // namespace
