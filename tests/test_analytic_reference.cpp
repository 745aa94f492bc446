// The analytic model against an 80-digit mpmath evaluation of formulas (4)-(8) exactly as
// printed, in complex arithmetic (tests/data/analytic_reference.csv; categories random,
// small/large angles, tiny/huge p, the b4 branch switch, theta0 near 88 deg and around the
// kernel's switches, k = 0, 90 deg).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "angles.hpp"
#include "midair/analytic.hpp"
#include "midair/batch.hpp"
#include "reference.hpp"
#include "scalar_math.hpp"

namespace {

using namespace midair;
constexpr double eps = std::numeric_limits<double>::epsilon();

// Tolerance: 256 eps (5.7e-14) relative. The contract is 1e-11; the rewritten
// formulas measure at most 6 eps here, over 1022 launches (the inputs are exact doubles, so what remains is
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

/// The reference's launches of one category against tol_eps(output) eps; prints the worst
void check_category(const char* category, int expected, double (*tol_eps)(int), const char* label) {
    int n = 0;
    std::array<double, 7> worst{};
    for (const auto& c : test::read_reference("analytic_reference.csv")) {
        if (c.category != category) continue;
        ++n;
        auto got = test::values(solve_analytic(c.launch));
        for (int i = 0; i < 7; ++i) {
            const double err = std::fabs(*got[i] / *c.value[i] - 1);
            EXPECT_LE(err, tol_eps(i) * eps) << test::names[i] << " v0=" << c.launch.v0 << " angle=" << c.launch.angle_deg << " k=" << c.launch.k;
            worst[i] = std::max(worst[i], err);
        }
    }
    EXPECT_EQ(n, expected) << category;
    for (int i = 0; i < 7; ++i) std::printf("analytic %s: worst %-12s %.2f eps\n", label, test::names[i], worst[i] / eps);
}

// Around the ascent's switch between the series for G[a1, -a2] and its closed form (the
// 120 launches of category ascent_switch, a1 in (0.2, 0.7)): the closed form cancels by
// about 2/(a1 + a2), which at the former switch a1 = 0.25 gave up to 25 eps in H and 23 in
// theta_d (random launches, this file's reference); at a1 = 0.5 the worst over 900 launches
// measured 8.3 eps. 12 eps is 1.5 times that: it fails with the switch back at 0.25.
TEST(AnalyticReference, AroundTheAscentSeriesSwitch) {
    check_category("ascent_switch", 120, [](int) { return 12.0; }, "near the ascent's series switch");
}

// Around theta0 = 88 deg (the 60 launches of category near88_switch, theta0 within
// 0.003-0.3 deg of it): beta2 of (7) is there a second divided difference over Delta =
// tan 89 deg - tan theta1 ~ 0.09-9, by Taylor's series for |Delta| < 4 and directly beyond.
// These check the series' formula against the printed one: x_as measures 2 eps, 6 asserted
// (the other outputs do not involve beta2: 12 eps as around the ascent's switch). The
// direct form's worst roundings (~10 eps / Delta^2 in beta2: x_as 10-11 eps just beyond the
// former switch at 1/2) are too rare for 60 launches: Near88DegAgainstLongDouble below.
TEST(AnalyticReference, AroundTheAsymptoteSeriesSwitch) {
    check_category("near88_switch", 60, [](int i) { return i == 6 ? 6.0 : 12.0; }, "near theta0 = 88 deg");
}

/// A launch of the whole-domain samples and the long-double kernel's seven values for it.
struct LdCase {
    double v0, deg, k;
    std::array<long double, 7> r;
};

/// n launches over the whole domain (see below), each with the long-double evaluation
std::vector<LdCase> long_double_cases(int n, unsigned seed) {
    using LD = long double;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> U(0, 1);
    const detail::Tan89& t89 = detail::tan89_constants();
    std::vector<LdCase> cases;
    while (int(cases.size()) < n) {
        const double v0 = std::pow(10, -2 + 6 * U(rng)), p = U(rng) < 0.02 ? 0 : std::pow(10, -12 + 20 * U(rng)), u = U(rng);
        double deg = u < 0.1 ? std::pow(10, -10 + 11 * U(rng)) : (u < 0.2 ? 90 - std::pow(10, -8 + 9 * U(rng)) : 90 * U(rng));
        deg = std::clamp(deg, 1e-10, 90.0);
        const double k = p / (v0 * v0);
        if (k != 0 && k * v0 * v0 < 1e-200) continue;
        const detail::SinCos sc = detail::sincos_deg(deg);
        LdCase c{v0, deg, k, {}};
        detail::scalar_kernel::AnalyticKernel<LD, detail::ScalarMathOf<LD>>::solve(v0, sc.s, sc.c, k, 9.81, t89, c.r.data());
        cases.push_back(c);
    }
    return cases;
}

/// o's error against the long-double values in eps: relative, absolute against V0^2/g where
/// the value is 0 and for the lengths that vanish at 90 deg (L, x_a, x_as); inf == inf is 0
double ld_error(double o, long double r, double v0, int j) {
    if (std::isinf(r)) return o == double(r) ? 0 : std::numeric_limits<double>::infinity();
    const long double scale = (long double)v0 * v0 / 9.81, d = std::fabs(o - r);
    double e = double(r != 0 ? d / std::fabs(r) : d / scale);
    if (j == 0 || j == 1 || j == 6) e = std::min(e, double(d / scale));
    return e / eps;
}

// The implementation against the same formulas in long double (x86's 64-bit mantissa: 11
// more bits, so that the rounding a cancellation amplifies is measured, where no reference
// table has a launch): 5*10^5 launches drawn over the whole domain (V0 1e-2..1e4 m/s, p
// 1e-12..1e8 and 0, angles uniform or log-close to 0 and 90 deg). The long double
// evaluation shares the double coefficient tables and the constants of 89 deg, worth up to
// half an eps of its own. Over 2*10^7 such launches the worst measured 3.9, 1.5, 8.2, 4.4,
// 4.9, 8.8, 3.9 eps (L, x_a, H, T, t_a, theta_d, x_as; x_as was 9.3 before beta2's Taylor
// series reached |Delta| = 4, see Near88DegAgainstLongDouble); 16 eps is 1.8 times the
// worst; the session-start code of 2026-12-16 measured 27 eps in H and theta_d and fails it.
TEST(AnalyticReference, WholeDomainAgainstLongDouble) {
    if (std::numeric_limits<long double>::digits < 64) GTEST_SKIP() << "long double has no more bits than double here";
    const detail::Tan89& t89 = detail::tan89_constants();
    std::array<double, 7> worst{};
    for (const LdCase& c : long_double_cases(500000, 20261216)) {
        const detail::SinCos sc = detail::sincos_deg(c.deg);
        double o[7];
        detail::ScalarAnalytic::solve(c.v0, sc.s, sc.c, c.k, 9.81, t89, o);
        for (int j = 0; j < 7; ++j) {
            const double e = ld_error(o[j], c.r[j], c.v0, j);
            EXPECT_LE(e, 16) << test::names[j] << " v0=" << c.v0 << " angle=" << c.deg << " k=" << c.k;
            worst[j] = std::max(worst[j], e);
        }
    }
    for (int i = 0; i < 7; ++i) std::printf("analytic vs long double, 5e5 launches: worst %-12s %.2f eps\n", test::names[i], worst[i]);
}

// The same near theta0 = 88 deg, where the reference's 60 launches of near88_switch (which
// check the Taylor series' formula itself: 2 eps) are too few to meet the direct form's worst
// roundings: 2*10^5 launches with theta0 within 0.003-0.3 deg of 88 deg, on the scalar path
// and every instruction set's lanes. x_as measured at most 3.6 eps over 2*10^6 such launches
// (0.0003-0.6 deg), and 10.2 with the former switch at |Delta| = 1/2 (9.2 on these 2*10^5):
// 6 eps.
TEST(AnalyticReference, Near88DegAgainstLongDouble) {
    if (std::numeric_limits<long double>::digits < 64) GTEST_SKIP() << "long double has no more bits than double here";
    using LD = long double;
    std::mt19937_64 rng(88);
    std::uniform_real_distribution<double> U(0, 1);
    const detail::Tan89& t89 = detail::tan89_constants();
    constexpr std::size_t n = 200000;
    std::vector<double> v0(n), deg(n), k(n), xas(n), o[6];
    std::vector<LD> want(n);
    for (std::size_t i = 0; i < n; ++i) {
        deg[i] = 88 + (U(rng) < 0.5 ? 1 : -1) * std::pow(10, -2.5 + 2 * U(rng));
        v0[i] = std::pow(10, -1 + 4 * U(rng)), k[i] = std::pow(10, -12 + 15 * U(rng)) / (v0[i] * v0[i]);
        const detail::SinCos sc = detail::sincos_deg(deg[i]);
        LD r[7];
        detail::scalar_kernel::AnalyticKernel<LD, detail::ScalarMathOf<LD>>::solve(v0[i], sc.s, sc.c, k[i], 9.81, t89, r);
        want[i] = r[6];
    }
    double worst = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const detail::SinCos sc = detail::sincos_deg(deg[i]);
        double r[7];
        detail::ScalarAnalytic::solve(v0[i], sc.s, sc.c, k[i], 9.81, t89, r);
        const double e = ld_error(r[6], want[i], v0[i], 6);
        EXPECT_LE(e, 6) << "v0=" << v0[i] << " angle=" << deg[i] << " k=" << k[i];
        worst = std::max(worst, e);
    }
    std::printf("analytic near theta0 = 88 deg vs long double, 2e5 launches: worst x_as %.2f eps (scalar)\n", worst);
    for (auto& x : o) x.assign(n, 0);
    std::vector<LaneStatus> st(n);
    const SimdIsa best = set_batch_isa(SimdIsa::avx512);
    for (SimdIsa isa : {SimdIsa::sse2, SimdIsa::avx2, SimdIsa::avx512}) {
        if (static_cast<int>(isa) > static_cast<int>(best)) continue;
        ASSERT_EQ(set_batch_isa(isa), isa);
        ASSERT_EQ(solve_batch({v0, deg, k, 9.81}, {o[0], o[1], o[2], o[3], o[4], o[5], xas, st}, Model::analytic), n);
        double w = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const double e = ld_error(xas[i], want[i], v0[i], 6);
            EXPECT_LE(e, 6) << to_string(isa) << " v0=" << v0[i] << " angle=" << deg[i] << " k=" << k[i];
            w = std::max(w, e);
        }
        std::printf("analytic near theta0 = 88 deg vs long double, 2e5 launches: worst x_as %.2f eps (%s)\n", w, to_string(isa));
    }
    set_batch_isa(best);
}

// The batch path's lanes on every instruction set this CPU runs against the same long-double
// evaluation (2*10^5 launches of the same distribution, their own seed): the AVX-512 lanes
// take F(m) from its per-lane coefficient table (src/analytic_constants.hpp), the others by
// branches, so this holds the table over the whole domain. Same budget, 16 eps: over
// 2*10^7 such launches the worst measured 4.6, 2.1, 9.5, 4.9, 4.8, 9.2, 4.0 eps on the
// SSE2, AVX2 and AVX-512 lanes alike (the scalar lanes 3.8, 1.4, 8.5, 4.4, 4.8, 9.2, 3.9),
// 1.7 times the worst.
TEST(AnalyticReference, BatchLanesOverTheWholeDomainAgainstLongDouble) {
    if (std::numeric_limits<long double>::digits < 64) GTEST_SKIP() << "long double has no more bits than double here";
    const std::vector<LdCase> cases = long_double_cases(200000, 20261217);
    const std::size_t n = cases.size();
    std::vector<double> v0(n), deg(n), k(n), o[7];
    std::vector<LaneStatus> st(n);
    for (std::size_t i = 0; i < n; ++i) v0[i] = cases[i].v0, deg[i] = cases[i].deg, k[i] = cases[i].k;
    for (auto& x : o) x.assign(n, 0);
    const SimdIsa best = set_batch_isa(SimdIsa::avx512);
    for (SimdIsa isa : {SimdIsa::scalar, SimdIsa::sse2, SimdIsa::avx2, SimdIsa::avx512}) {
        if (static_cast<int>(isa) > static_cast<int>(best)) continue;
        ASSERT_EQ(set_batch_isa(isa), isa);
        ASSERT_EQ(solve_batch({v0, deg, k, 9.81}, {o[0], o[1], o[2], o[3], o[4], o[5], o[6], st}, Model::analytic), n);
        std::array<double, 7> worst{};
        for (std::size_t i = 0; i < n; ++i) {
            ASSERT_EQ(st[i], LaneStatus::ok) << i;
            for (int j = 0; j < 7; ++j) {
                const double e = ld_error(o[j][i], cases[i].r[j], v0[i], j);
                EXPECT_LE(e, 16) << to_string(isa) << " " << test::names[j] << " v0=" << v0[i] << " angle=" << deg[i] << " k=" << k[i];
                worst[j] = std::max(worst[j], e);
            }
        }
        std::printf("batch %-6s vs long double, 2e5 launches: worst L %.2f  x_a %.2f  H %.2f  T %.2f  t_a %.2f  theta_d %.2f  x_as %.2f eps\n",
                    to_string(isa), worst[0], worst[1], worst[2], worst[3], worst[4], worst[5], worst[6]);
    }
    set_batch_isa(best);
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
