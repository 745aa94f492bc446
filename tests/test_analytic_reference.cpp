// The analytic model against an 80-digit mpmath evaluation of formulas (4)-(8) exactly as
// printed, in complex arithmetic (tests/data/analytic_reference.csv; categories random,
// small/large angles, tiny/huge p, the b4 branch switch, theta0 near 88 deg, k = 0, 90 deg).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "angles.hpp"
#include "midair/analytic.hpp"
#include "reference.hpp"
#include "scalar_math.hpp"

namespace {

using namespace midair;
constexpr double eps = std::numeric_limits<double>::epsilon();

// Tolerance: 256 eps (5.7e-14) relative. The contract is 1e-11; the rewritten
// formulas measure at most 6.5 eps here, over 962 launches (the inputs are exact doubles, so what remains is
// the rounding of some 100 operations and of libm's sin/cos/log/atan, each within an ulp
// or two); 256 eps leaves a factor of 8 for another libm. Lengths that vanish exactly at
// theta0 = 90 deg are compared absolutely, against 256 eps times the scale V0^2/g.
constexpr double tol = 256 * eps;

TEST(AnalyticReference, EveryCaseEveryOutput) {
    ASSERT_GT(test::read_reference("analytic_reference.csv").size(), 200u);
    int checked = 0;
    auto worst = test::compare_with_reference("analytic_reference.csv", solve_analytic, [](int) { return tol; }, &checked);
    for (int i = 0; i < 7; ++i) std::printf("analytic vs 80-digit formulas: worst %-12s %.2f eps\n", test::names[i], worst[i] / eps);
    EXPECT_GT(checked, 1500);
}

// Around the ascent's switch between the series for G[a1, -a2] and its closed form (the
// 120 launches of category ascent_switch, a1 in (0.2, 0.7)): the closed form cancels by
// about 2/(a1 + a2), which at the former switch a1 = 0.25 gave up to 25 eps in H and 23 in
// theta_d (random launches, this file's reference); at a1 = 0.5 the worst over 900 launches
// measured 8.3 eps. 12 eps is 1.5 times that: it fails with the switch back at 0.25.
TEST(AnalyticReference, AroundTheAscentSeriesSwitch) {
    int n = 0;
    std::array<double, 7> worst{};
    for (const auto& c : test::read_reference("analytic_reference.csv")) {
        if (c.category != "ascent_switch") continue;
        ++n;
        auto got = test::values(solve_analytic(c.launch));
        for (int i = 0; i < 7; ++i) {
            const double err = std::fabs(*got[i] / *c.value[i] - 1);
            EXPECT_LE(err, 12 * eps) << test::names[i] << " v0=" << c.launch.v0 << " angle=" << c.launch.angle_deg << " k=" << c.launch.k;
            worst[i] = std::max(worst[i], err);
        }
    }
    EXPECT_EQ(n, 120);
    for (int i = 0; i < 7; ++i) std::printf("analytic near the ascent's series switch: worst %-12s %.2f eps\n", test::names[i], worst[i] / eps);
}

// The implementation against the same formulas in long double (x86's 64-bit mantissa: 11
// more bits, so that the rounding a cancellation amplifies is measured, where no reference
// table has a launch): 5*10^5 launches drawn over the whole domain (V0 1e-2..1e4 m/s, p
// 1e-12..1e8 and 0, angles uniform or log-close to 0 and 90 deg). The long double
// evaluation shares the double coefficient tables and the constants of 89 deg, worth up to
// half an eps of its own. Over 2*10^7 such launches the worst measured 3.8, 1.5, 9.5, 4.9,
// 4.9, 8.8, 9.4 eps (x_as near theta0 = 88 deg); 16 eps is 1.7 times the worst; the
// session-start code of 2026-12-16 measured 27 eps in H and theta_d and fails it.
TEST(AnalyticReference, WholeDomainAgainstLongDouble) {
    if (std::numeric_limits<long double>::digits < 64) GTEST_SKIP() << "long double has no more bits than double here";
    using LD = long double;
    std::mt19937_64 rng(20261216);
    std::uniform_real_distribution<double> U(0, 1);
    const detail::Tan89& t89 = detail::tan89_constants();
    std::array<double, 7> worst{};
    for (int n = 0; n < 500000;) {
        const double v0 = std::pow(10, -2 + 6 * U(rng)), p = U(rng) < 0.02 ? 0 : std::pow(10, -12 + 20 * U(rng)), u = U(rng);
        double deg = u < 0.1 ? std::pow(10, -10 + 11 * U(rng)) : (u < 0.2 ? 90 - std::pow(10, -8 + 9 * U(rng)) : 90 * U(rng));
        deg = std::clamp(deg, 1e-10, 90.0);
        const double k = p / (v0 * v0);
        if (k != 0 && k * v0 * v0 < 1e-200) continue;
        ++n;
        const detail::SinCos sc = detail::sincos_deg(deg);
        double o[7];
        LD r[7];
        detail::ScalarAnalytic::solve(v0, sc.s, sc.c, k, 9.81, t89, o);
        detail::scalar_kernel::AnalyticKernel<LD, detail::ScalarMathOf<LD>>::solve(v0, sc.s, sc.c, k, 9.81, t89, r);
        const LD scale = LD(v0) * v0 / 9.81;
        for (int j = 0; j < 7; ++j) {
            if (std::isinf(r[j])) {  // x_as for k = 0
                EXPECT_EQ(o[j], double(r[j]));
                continue;
            }
            const LD d = std::fabs(o[j] - r[j]);
            double e = double(r[j] != 0 ? d / std::fabs(r[j]) : d / scale);
            if (j == 0 || j == 1 || j == 6) e = std::min(e, double(d / scale));  // lengths that vanish at 90 deg: absolute
            EXPECT_LE(e, 16 * eps) << test::names[j] << " v0=" << v0 << " angle=" << deg << " k=" << k;
            worst[j] = std::max(worst[j], e);
        }
    }
    for (int i = 0; i < 7; ++i) std::printf("analytic vs long double, 5e5 launches: worst %-12s %.2f eps\n", test::names[i], worst[i] / eps);
}

// The paper's own k -> 0 check (section 4): V0 = 80 m/s, 45 deg, k = 1e-13, where the
// formulas differ from the parabola by only ~5e-10 and a naive double evaluation of the
// printed form loses up to 3e-7. The reference row is in the table; this names it.
TEST(AnalyticReference, PaperTinyDragCheck) {
    for (const auto& c : test::read_reference("analytic_reference.csv")) {
        if (c.launch.k != 1e-13 || c.launch.v0 != 80) continue;
        auto got = test::values(solve_analytic(c.launch));
        for (int i = 0; i < 6; ++i) EXPECT_NEAR(*got[i] / *c.value[i], 1.0, 1e-11) << test::names[i];
        return;
    }
    FAIL() << "k = 1e-13 case missing from the reference";
}

}  // namespace
