// Limits and closed forms: k = 0, k -> 0, theta0 = 90 deg, tiny angles; the trajectory
// formulas (5) and (9); the rk4 and exact trajectories; the real-arithmetic helpers on both
// sides of each branch switch.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include "midair/midair.hpp"
#include "reference.hpp"
#include "scalar_math.hpp"

namespace {

using namespace midair;
constexpr double eps = std::numeric_limits<double>::epsilon();

void expect_rel(double got, double want, double tol, const char* what) {
    EXPECT_LE(std::fabs(got - want), tol * std::fabs(want)) << what << ": got " << got << " want " << want;
}

// k = 0 exactly: every model but rk4 is the parabola to rounding; no asymptote.
TEST(Limits, ZeroDragIsTheParabola) {
    for (double angle : {0.5, 20.0, 45.0, 70.0, 89.5}) {
        Launch l{30, angle, 0, 9.81};
        auto p = solve_parabolic(l);
        for (Model m : {Model::analytic, Model::exact}) {
            auto c = solve(l, m);
            // 64 eps: a few dozen roundings in the rewritten formulas at p = 0
            auto vc = test::values(c), vp = test::values(p);
            for (int i = 0; i < 6; ++i) expect_rel(*vc[i], *vp[i], 64 * eps, test::names[i]);
            EXPECT_FALSE(c.asymptote_x.has_value());
        }
        auto r = solve_rk4(l);
        EXPECT_FALSE(r.asymptote_x.has_value());
        expect_rel(r.range, p.range, 1e-9, "rk4 range");  // RK4 is exact for a quadratic y(t) up to interpolation
    }
}

// k -> 0 continuously: the analytic and exact models at tiny p approach the parabola
// with a difference of order p (first-order drag correction), not of order 1e-8 noise.
TEST(Limits, TinyDragApproachesParabola) {
    for (double p : {1e-20, 1e-16, 1e-12}) {
        Launch l{50, 37, p / 2500, 9.81};
        auto par = solve_parabolic(l);
        for (Model m : {Model::analytic, Model::exact}) {
            auto c = solve(l, m);
            // |relative difference| <= 10 p + 64 eps: the drag correction is ~p, plus rounding
            expect_rel(c.range, par.range, 10 * p + 64 * eps, "range");
            expect_rel(c.max_height, par.max_height, 10 * p + 64 * eps, "max_height");
            expect_rel(c.flight_time, par.flight_time, 10 * p + 64 * eps, "flight_time");
            ASSERT_TRUE(c.asymptote_x.has_value());
            EXPECT_GT(*c.asymptote_x, 1e3 * c.range);  // the asymptote recedes like 1/sqrt(k)
        }
    }
}

// theta0 = 90 deg: the exact model is the vertical throw's closed forms (notes, section 3);
// the analytic formulas' limit shares H and t_a, and both are continuous at 90.
TEST(Limits, VerticalThrow) {
    const double V0 = 40, k = 0.002, g = 9.81, p = k * V0 * V0;
    auto e = solve_exact({V0, 90, k, g});
    expect_rel(e.max_height, std::log(1 + p) / (2 * g * k), 4 * eps, "H");
    expect_rel(e.ascent_time, std::atan(std::sqrt(p)) / (g * std::sqrt(k)), 4 * eps, "t_a");
    expect_rel(e.flight_time, (std::atan(std::sqrt(p)) + std::asinh(std::sqrt(p))) / (g * std::sqrt(k)), 4 * eps, "T");
    EXPECT_EQ(e.range, 0);
    EXPECT_EQ(e.impact_angle, -90);
    auto a = solve_analytic({V0, 90, k, g});
    expect_rel(a.max_height, e.max_height, 4 * eps, "analytic H");
    expect_rel(a.ascent_time, e.ascent_time, 4 * eps, "analytic t_a");
    expect_rel(a.flight_time, 2 * std::sqrt(2 * a.max_height / g), 4 * eps, "analytic T by (8)");
    // continuity: 1e-7 deg short of vertical differs by O(1e-9) relative at most
    for (Model m : {Model::analytic, Model::exact}) {
        auto at = solve({V0, 90, k, g}, m), near = solve({V0, 90 - 1e-7, k, g}, m);
        expect_rel(near.max_height, at.max_height, 1e-9, "H near 90");
        expect_rel(near.ascent_time, at.ascent_time, 1e-9, "t_a near 90");
        expect_rel(near.flight_time, at.flight_time, 1e-9, "T near 90");
        EXPECT_LT(near.range, 1e-6 * at.max_height);
        EXPECT_NEAR(near.impact_angle, -90, 1e-5);
    }
}

// Small angles: finite and close to the parabola when p is small.
TEST(Limits, SmallAngles) {
    for (double angle : {1e-6, 1e-2}) {
        Launch l{30, angle, 1e-6, 9.81};
        auto par = solve_parabolic(l);
        for (Model m : {Model::analytic, Model::exact, Model::rk4}) {
            auto c = solve(l, m);
            for (auto v : test::values(c))
                if (v) {
                    EXPECT_TRUE(std::isfinite(*v));
                }
            expect_rel(c.range, par.range, 1e-3, "range");
        }
    }
}

// Formula (5) passes through (0, 0), (x_a, H), (L, 0); formula (9) through (t_a, H), (T, 0).
TEST(Trajectory, AnalyticCurvesHitTheirDefiningPoints) {
    AnalyticLaunch al({55, 45, 0.000625, 9.81});
    const auto& c = al.characteristics();
    EXPECT_EQ(al.height_at_x(0), 0);
    EXPECT_NEAR(al.height_at_x(c.range), 0, 1e-12 * c.max_height);
    expect_rel(al.height_at_x(c.apex_x), c.max_height, 4 * eps, "y(x_a)");
    expect_rel(al.height_at_t(c.ascent_time), c.max_height, 4 * eps, "y(t_a)");
    EXPECT_NEAR(al.height_at_t(c.flight_time), 0, 1e-12 * c.max_height);
}

// The exact trajectory (Odeint) ends at the exact model's impact and peaks at its apex.
TEST(Trajectory, ExactSamplesAgreeWithQuadrature) {
    Launch l{80, 45, 0.022, 9.81};
    ExactLaunch e(l);
    auto pts = e.sample(2001);
    ASSERT_EQ(pts.size(), 2001u);
    const auto& c = e.characteristics();
    EXPECT_NEAR(pts.back().t, c.flight_time, 1e-12);
    EXPECT_NEAR(pts.back().y, 0, 1e-9 * c.range);       // Odeint tolerance 1e-12, amplified by the flight
    EXPECT_NEAR(pts.back().x, c.range, 1e-9 * c.range);
    double ymax = 0;
    for (auto& p : pts) ymax = std::max(ymax, p.y);
    EXPECT_NEAR(ymax, c.max_height, 1e-5 * c.max_height);  // sampled, so the peak is between points
    EXPECT_NEAR(std::atan2(pts.back().vy, pts.back().vx) * 180 / M_PI, c.impact_angle, 1e-7);
}

// rk4 converges to the exact solution at fourth order: halving the step divides the
// error in L by about 16.
TEST(Rk4, ConvergesAtFourthOrder) {
    Launch l{80, 45, 0.022, 9.81};
    double exact = solve_exact(l).range;
    double e1 = std::fabs(solve_rk4(l, 0.004).range - exact);  // g k v0 h = 0.07: stable
    double e2 = std::fabs(solve_rk4(l, 0.002).range - exact);
    EXPECT_GT(e1 / e2, 10.0);
    EXPECT_LT(e1 / e2, 24.0);
    EXPECT_LT(std::fabs(solve_rk4(l).range / exact - 1), 1e-8);  // default step 1 ms
    auto pts = sample_rk4(l, 11);
    EXPECT_NEAR(pts.back().y, 0, 1e-6);
}

// The helper F(m) = arctan(sqrt m)/sqrt m (atanh for m < 0) in both of its formulations:
// the tabled one (per-lane coefficients; the scalar and AVX-512 kernels) and the branches
// (series below |m| = 1/16, closed forms beyond; SSE2, AVX2, long double).
struct BranchMath : detail::ScalarMath {
    static constexpr bool per_lane_tables = false;
};
using TabledF = detail::scalar_kernel::AnalyticKernel<double, detail::ScalarMath>;
using BranchF = detail::scalar_kernel::AnalyticKernel<double, BranchMath>;

// Against std::complex, on both sides of the series switch at |m| = 1/16, of the sign
// change at 0, of the table's ends (-1/2 and 1) and of an interval's edge (1/16).
template <class K>
void atan_ratio_both_branches() {
    for (double m : {-0.9, -0.5, -0.07, -0.0625, -0.05, -1e-9, 0.0, 1e-9, 0.05, 0.0625, 0.07, 1.0, 1.0 + 2 * eps, 3.0, 1e6}) {
        std::complex<double> b = std::sqrt(std::complex<double>(m));
        double want = m == 0 ? 1.0 : (std::atan(b) / b).real();
        EXPECT_NEAR(K::atan_ratio(m), want, 4 * eps * want) << m;
        // the same from 1 + m (exact for these m): below m = -1/2 by the log1p form
        EXPECT_NEAR(K::atan_ratio_1pm(1 + m), want, 4 * eps * want) << m;
    }
    EXPECT_EQ(K::atan_ratio(0.0), 1.0);  // the parabola's limit exactly
    EXPECT_TRUE(std::isnan(K::atan_ratio(std::numeric_limits<double>::quiet_NaN())));
    // near m = -1, where only 1 + m carries the information: F = atanh(w)/w, w = sqrt(-m)
    for (double d : {1e-300, 1e-12, 0.01, 0.3}) {
        // atanh(w) = log((1 + w)^2 / (1 - w^2)) / 2 = log1p(w) - log(d)/2, no cancellation
        long double w = std::sqrt(1.0L - d), want = (std::log1p(w) - std::log((long double)d) / 2) / w;
        EXPECT_NEAR(K::atan_ratio_1pm(d), double(want), 4 * eps * double(want)) << d;
    }
}
TEST(Helpers, AtanRatioBothBranches) {
    atan_ratio_both_branches<TabledF>();
    atan_ratio_both_branches<BranchF>();
}

// The tabled F over its whole range against long double's atan / atanh (11 more bits):
// 10^6 random m in [-1/2, 1] (the table) and 10^6 log-uniform in (1, 1e12] (by x = 1/m).
// Measured: 0.86 and 1.72 ulp (the branches: 1.44 and 1.17). On the table the error is the
// coefficients' rounding (0.39 ulp with the sum in long double) and Horner's (terms fall by
// ~30 from one power of t to the next, so about its last step's half ulp); above 1, the
// rounding of 1/m and its square root. 2 and 3 ulp; a coefficient of t^2 changed by 1e-12 of
// itself (1e-15 absolute, ~4 ulp at t = 1) fails the first.
TEST(Helpers, FTableAgainstLongDouble) {
    auto F = [](long double m) {
        if (m == 0) return 1.0L;
        const long double s = std::sqrt(std::fabs(m));
        return m > 0 ? std::atan(s) / s : std::atanh(s) / s;
    };
    std::mt19937_64 rng(20261216);
    std::uniform_real_distribution<double> U(0, 1);
    double worst_table = 0, worst_above = 0;
    for (int n = 0; n < 2000000; ++n) {
        const bool table = n < 1000000;
        const double m = table ? -0.5 + 1.5 * U(rng) : std::pow(10.0, 12 * U(rng));
        const long double want = F(m);
        const double e = double(std::fabs(TabledF::atan_ratio(m) - want) / want) / eps;
        ASSERT_LE(e, table ? 2.0 : 3.0) << "m=" << m;
        (table ? worst_table : worst_above) = std::max(table ? worst_table : worst_above, e);
    }
    std::printf("tabled F vs long double: worst %.2f ulp on [-1/2, 1], %.2f ulp above 1\n", worst_table, worst_above);
}

// phi(a) = -log(1 - a) - a by its series in z = a/(2 - a) against long double's log1p (11
// more bits; the cancellation there is at most 3.6 on [1/2, 3/4], so the reference keeps
// ~2^-61): every term is positive, so ~2 ulp (z's rounding) is what it may lose.
TEST(Helpers, LogMinusLinearSeries) {
    for (double a : {0.5, 0.55, 0.6, 0.65, 0.7, 0.75}) {
        const long double want = -std::log1p(-(long double)a) - a;
        EXPECT_NEAR(detail::ScalarAnalytic::log_minus_linear(a, true), double(want), 4 * eps * double(want)) << a;
    }
}

// The series for G[x, y] against the closed form where both are accurate.
TEST(Helpers, LogDividedDifferenceSeries) {
    auto G = [](double a) { return -std::log1p(-a) / a; };
    for (auto [x, y] : {std::pair{0.2, -0.1}, {0.24, 0.1}, {-0.2, -0.05}, {0.1, -0.24}}) {
        double want = (G(x) - G(y)) / (x - y);
        double got = detail::ScalarAnalytic::log_dd_series(x + y, x * y, std::max(std::fabs(x), std::fabs(y)), true);
        EXPECT_NEAR(got, want, 1e-14) << x << " " << y;
    }
}

// The exact model's asinh(z)/z series (exact_integrand.hpp, used below |z| = 1/8) against
// std::asinh where the quotient is accurate (4 eps: two roundings of std::asinh and the
// division, and the series' few).
TEST(Helpers, ExactAsinhRatioBothBranches) {
    EXPECT_EQ(detail::ScalarExact::asinh_series(0.0), 1.0);
    for (double z : {1e-8, 0.01, 0.1, 0.1249}) {
        const double want = std::asinh(z) / z;
        EXPECT_NEAR(detail::ScalarExact::asinh_series(z), want, 4 * eps * want) << z;
        EXPECT_NEAR(detail::ScalarExact::asinh_series(-z), want, 4 * eps * want) << -z;
    }
    // w f[u, v] on both sides of the switch (z = (v - u) sigma from below to above 1/8 and far
    // beyond), against (f(v) - f(u)) / (v - u) in long double (f(u) = u sqrt(1 + u^2) + asinh
    // u; its cancellation here is at most v / (v - u) < 40, which long double's 11 more bits
    // absorb), w = 3, w_dv = w / (v - u): 8 eps (the quotients, and w_dv's own rounding)
    auto f = [](long double u) { return u * std::sqrt(1 + u * u) + std::asinh(u); };
    for (auto [u, v] : {std::pair{0.9, 1.0}, {0.8, 1.0}, {0.7, 1.0}, {0.5, 1.0}, {0.0, 0.1}, {0.0, 2.0}, {1.0, 30.0}, {50.0, 57.0}}) {
        const long double want = 3 * (f(v) - f(u)) / ((long double)v - u);
        const double got = detail::ScalarExact::f_divdiff_times(u, std::sqrt(1 + u * u), v, std::sqrt(1 + v * v), 3.0, 3.0 / (v - u));
        EXPECT_NEAR(got, double(want), 8 * eps * double(want)) << u << " " << v;
    }
}

// The descent's slope for the impact's Halley iteration (eval_dy) against the integrand:
// fy the same value as eval's, dfy the central difference of eval's fy (step h = 1e-5 t:
// truncation ~ h^2 |fy'''| / 6 and rounding ~ eps |fy| / h, both below 1e-8 of |dfy| here).
TEST(Helpers, ExactDescentSlopeIsTheIntegrandsDerivative) {
    for (auto which : {detail::ExactPiece::down_phi, detail::ExactPiece::down_psi})
        for (double angle : {10.0, 45.0, 80.0})
            for (double p : {0.01, 1.0, 50.0}) {
                const double th0 = angle * std::numbers::pi / 180, s0 = std::sin(th0), c0 = std::cos(th0), V0 = 40;
                const double P1 = 1 + p * (s0 + c0 * c0 * std::atanh(s0));
                const detail::ExactPiece P{which, V0, s0, c0, s0 / c0, 0, p, P1, V0 * V0 * c0 * c0};
                auto fy_at = [&](double t) {
                    double fx, fy, ft;
                    detail::ScalarExact::eval(P, t, fx, fy, ft);
                    return fy;
                };
                for (double t : {0.05, 0.4, 1.2}) {
                    double fy, dfy;
                    detail::ScalarExact::eval_dy(P, t, fy, dfy);
                    EXPECT_EQ(fy, fy_at(t));
                    const double h = 1e-5 * t, fd = (fy_at(t + h) - fy_at(t - h)) / (2 * h);
                    EXPECT_NEAR(dfy, fd, 1e-8 * std::fabs(fd)) << which << " " << angle << " " << p << " " << t;
                }
            }
}

}  // namespace
