#include "midair/optimize.hpp"

#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <limits>
#include <numbers>

#include "midair/batch.hpp"
#include "midair/characteristics.hpp"
#include "midair/error.hpp"
#include "midair/rk4.hpp"

namespace midair {
namespace {

constexpr double rad = std::numbers::pi / 180;

void check_range(double range) {
    if (!(range > 0 && std::isfinite(range))) throw invalid_input("range", format_value(range), domain::range);
}

/// The range, or nullopt where the flight never comes down to a landing level above the
/// launch (height < 0 and the apex below it: the models throw invalid_input("height")).
std::optional<double> landing_range(const Launch& l, Model m, const SolveOptions& o) {
    try {
        return solve(l, m, o).range;
    } catch (const invalid_input& e) {
        if (e.parameter() == "height" && l.height < 0) return std::nullopt;
        throw;
    }
}

/// The range at an angle; 0 where the flight never reaches the landing level (so that L
/// stays unimodal in the angle for the searches below).
double range_at(Launch l, double angle, Model m, const SolveOptions& o) {
    l.angle_deg = angle;
    return landing_range(l, m, o).value_or(0.0);
}

/// TOMS 748 on a bracket [a, b] with f(a), f(b) of opposite signs, to a few ulps.
template <class F>
double root(F f, double a, double b, double fa, double fb) {
    std::uintmax_t iters = 200;
    auto r = boost::math::tools::toms748_solve(f, a, b, fa, fb, boost::math::tools::eps_tolerance<double>(50), iters);
    return 0.5 * (r.first + r.second);
}

/// L at n <= 16 angles. In still air from the ground, in one solve_batch call (the
/// analytic model's SIMD lanes; padded to whole vectors); otherwise by solve(). Throws
/// invalid_input as solve() would for an invalid lane.
void ranges_at(const Launch& l, const double* angles, double* L, int n, Model m, const SolveOptions& o) {
    if (l.height != 0 || l.wind != 0 || m != Model::analytic) {
        for (int i = 0; i < n; ++i) L[i] = range_at(l, angles[i], m, o);
        return;
    }
    constexpr int N = 16;
    const int w = int(simd_width(batch_isa()));
    const int lanes = std::min(N, (n + w - 1) / w * w);
    std::array<double, N> v0, ang, k, out[7];
    std::array<LaneStatus, N> st;
    for (int i = 0; i < lanes; ++i) v0[i] = l.v0, k[i] = l.k, ang[i] = angles[std::min(i, n - 1)];
    auto span = [lanes](auto& a) { return std::span(a.data(), std::size_t(lanes)); };
    solve_batch({span(v0), span(ang), span(k), l.g},
                {span(out[0]), span(out[1]), span(out[2]), span(out[3]), span(out[4]), span(out[5]), span(out[6]), span(st)}, m, 1, o);
    for (int i = 0; i < n; ++i) L[i] = st[i] == LaneStatus::ok ? out[0][i] : range_at(l, angles[i], m, o);  // the latter throws
}

/// Newton's method on dL/dtheta = 0 from `guess` (degrees), derivatives by central
/// differences of step h = 1e-3 rad: three points (error ~h^2, enough while the Newton step
/// is large) until the step is below 1e-3 deg, then five points (truncation ~h^4 L^(5)/30,
/// ~1e-13 relative; rounding ~eps L / h ~ 1e-13): quadratic convergence, stopped once a
/// five-point step is below 1e-5 deg (the error after it is then ~(step in rad)^2 < 1e-13
/// rad). The analytic model evaluates the five points in one SIMD batch. Returns nullopt
/// if the iteration leaves (2h, 90 - 2h), meets a point where L is not concave, or takes a
/// step over 10 deg: the caller falls back to bracketing.
std::optional<double> newton_optimum(const Launch& l, double guess, Model m, const SolveOptions& o) {
    const double h = 1e-3 / rad;  // degrees
    double a = guess;
    bool five = m == Model::analytic;  // five points cost as much as three in one vector
    for (int it = 0; it < 20; ++it) {
        if (!(a - 2 * h > 0 && a + 2 * h < 90)) return std::nullopt;
        double d1, d2;
        if (five) {
            const double ang[5] = {a - 2 * h, a - h, a, a + h, a + 2 * h};
            double L[5];
            ranges_at(l, ang, L, 5, m, o);
            d1 = (L[0] - 8 * L[1] + 8 * L[3] - L[4]) / (12 * h);
            d2 = (-L[0] + 16 * L[1] - 30 * L[2] + 16 * L[3] - L[4]) / (12 * h * h);
        } else {
            const double ang[3] = {a - h, a, a + h};
            double L[3];
            ranges_at(l, ang, L, 3, m, o);
            d1 = (L[2] - L[0]) / (2 * h);
            d2 = (L[2] - 2 * L[1] + L[0]) / (h * h);
        }
        if (!(d2 < 0)) return std::nullopt;
        const double step = -d1 / d2;
        if (!(std::fabs(step) <= 10)) return std::nullopt;
        a += step;
        if (five && std::fabs(step) < 1e-5) return a;
        if (std::fabs(step) < 1e-3) five = true;
    }
    return std::nullopt;
}

/// A start for Newton: the analytic model's own optimum for other models (from the ground
/// in still air: it is within ~0.2 deg of the exact one, Table 2); for the analytic model
/// the vertex of the parabola through the best of 16 angles and its neighbours.
double optimum_guess(const Launch& launch, Model m, const SolveOptions& o) {
    if (m != Model::analytic) {
        Launch level = launch;
        level.height = 0, level.wind = 0;
        if (auto a = newton_optimum(level, optimum_guess(level, Model::analytic, o), Model::analytic, o)) return *a;
        return 45;
    }
    constexpr int n = 16;
    double ang[n], L[n];
    for (int i = 0; i < n; ++i) ang[i] = 90.0 * (i + 0.5) / n;
    ranges_at(launch, ang, L, n, m, o);
    int j = int(std::max_element(L, L + n) - L);
    j = std::clamp(j, 1, n - 2);
    const double den = L[j - 1] - 2 * L[j] + L[j + 1];
    const double dx = den < 0 ? 0.5 * (L[j - 1] - L[j + 1]) / den : 0.0;
    return ang[j] + std::clamp(dx, -1.0, 1.0) * (90.0 / n);
}

}  // namespace

Optimum optimal_angle(const Launch& launch, Model m, const SolveOptions& o) {
    Launch probe = launch;
    probe.angle_deg = 45;
    validate(probe);
    if (launch.height < 0) {
        // the vertical throw rises highest: if it does not reach the landing level, no angle
        // does (the model throws invalid_input("height") naming how high the level may be)
        probe.angle_deg = 90;
        solve(probe, m, o);
    }
    if (auto a = newton_optimum(launch, optimum_guess(launch, m, o), m, o)) return {*a, range_at(launch, *a, m, o)};
    // bracketing: Brent, then the root of the five-point dL/dtheta by TOMS 748
    auto negL = [&](double a) { return -range_at(launch, a, m, o); };
    std::uintmax_t iters = 200;
    auto [a0, negL0] = boost::math::tools::brent_find_minima(negL, 1e-6, 90.0 - 1e-6, std::numeric_limits<double>::digits / 2, iters);
    // refine: root of dL/dtheta0 by the five-point central difference (step 1e-3 rad)
    const double h = 1e-3 / rad;  // in degrees
    auto dL = [&](double a) {
        return (-range_at(launch, a + 2 * h, m, o) + 8 * range_at(launch, a + h, m, o) - 8 * range_at(launch, a - h, m, o) +
                range_at(launch, a - 2 * h, m, o)) / (12 * h);
    };
    double lo = a0 - 0.01, hi = a0 + 0.01;  // Brent's answer is within ~1e-6 deg
    if (lo - 2 * h > 0 && hi + 2 * h < 90) {
        double flo = dL(lo), fhi = dL(hi);
        if (flo > 0 && fhi < 0) a0 = root(dL, lo, hi, flo, fhi);
    }
    return {a0, range_at(launch, a0, m, o)};
}

AnglesForRange angles_for_range(double range, const Launch& launch, Model m, const SolveOptions& o) {
    check_range(range);
    AnglesForRange out;
    out.max = optimal_angle(launch, m, o);
    if (range > out.max.range) return out;
    out.reachable = true;
    auto f = [&](double a) { return range_at(launch, a, m, o) - range; };
    const double fmax = out.max.range - range;
    if (fmax == 0) {
        out.low = out.high = out.max.angle;
        return out;
    }
    // low: L increases on (0, theta_opt]; L(0+) -> 0. With the landing level above the
    // launch, angles below a grazing one never land there: the search starts at the lowest
    // angle that does (bisection on that boundary), and if even that throw lands beyond the
    // range, only the high angle exists (then low = high).
    double a_min = 1e-9;
    if (launch.height < 0) {
        Launch l = launch;
        l.angle_deg = a_min;
        if (!landing_range(l, m, o)) {
            double bad = a_min, good = out.max.angle;
            for (int i = 0; i < 200 && good - bad > 4 * std::numeric_limits<double>::epsilon() * good; ++i) {
                l.angle_deg = 0.5 * (bad + good);
                (landing_range(l, m, o) ? good : bad) = l.angle_deg;
            }
            a_min = good;
        }
    }
    double fl = f(a_min);
    out.low = fl >= 0 ? a_min : root(f, a_min, out.max.angle, fl, fmax);
    // high: L decreases on [theta_opt, 90]; L(90) = 0
    double fh = f(90.0);
    out.high = fh >= 0 ? 90.0 : root(f, out.max.angle, 90.0, fmax, fh);
    if (launch.height < 0 && fl > 0) out.low = out.high;  // no low angle lands at this range
    return out;
}

std::optional<double> speed_for_range(double range, const Launch& launch, Model m, const SolveOptions& o) {
    check_range(range);
    Launch l = launch;
    l.v0 = 1;
    validate(l);
    // the largest speed of the domain at this k
    double vmax = 1e6;
    if (launch.k > 0) vmax = std::min(vmax, std::sqrt(max_drag_parameter / launch.k) * (1 - 1e-15));
    if (m == Model::rk4 && launch.k > 0) vmax = std::min(vmax, rk4_max_rate_step / (launch.g * launch.k * o.rk4_step) * (1 - 1e-12));
    auto f = [&](double v) {
        Launch x = launch;
        x.v0 = v;
        return landing_range(x, m, o).value_or(0.0) - range;
    };
    double fhi = f(vmax);
    if (fhi < 0) return std::nullopt;
    // a lower end with L < range: the drag-free speed for this range is a lower bound
    // (drag only shortens the flight); halve from there until below
    double s2 = 2 * std::sin(launch.angle_deg * rad) * std::cos(launch.angle_deg * rad);
    double vlo = std::min(vmax, s2 > 0 ? std::sqrt(range * launch.g / s2) : vmax) * 0.999;
    double flo = f(vlo);
    while (flo > 0) vlo *= 0.5, flo = f(vlo);
    if (flo == 0) return vlo;
    return root(f, vlo, vmax, flo, fhi);
}

std::optional<double> drag_for_range(double range, const Launch& launch, Model m, const SolveOptions& o) {
    check_range(range);
    if (m == Model::parabolic)
        throw invalid_input("model", "parabolic", "a model with drag (analytic, exact or rk4): the parabolic model's range does not depend on k");
    Launch l = launch;
    l.k = 0;
    validate(l);
    auto f = [&](double k) {
        Launch x = launch;
        x.k = k;
        return landing_range(x, m, o).value_or(0.0) - range;
    };
    double f0 = f(0);
    if (f0 < 0) return std::nullopt;
    if (f0 == 0) return 0.0;
    // k is solved in log space: ranges span decades of k
    double kmax = max_drag_parameter / (launch.v0 * launch.v0);
    if (m == Model::rk4) {
        // rk4's stability (midair/rk4.hpp): g k max(v0, 1/sqrt(k)) step <= limit, i.e. both
        // g k v0 step and g sqrt(k) step within it (wind adds to the speed: none here)
        const double gh = launch.g * o.rk4_step;
        kmax = std::min({kmax, rk4_max_rate_step / (gh * (launch.v0 + std::fabs(launch.wind))), std::pow(rk4_max_rate_step / gh, 2)}) * (1 - 1e-12);
    }
    double fhi = f(kmax);
    if (fhi > 0) return std::nullopt;  // even the heaviest drag of the domain falls short
    if (fhi == 0) return kmax;
    // walk down by decades to a k with L >= range (L(0) > range, so one exists), then
    // solve in log k: ranges span decades of k
    double khi = kmax, klo = kmax / 10, flo = f(klo);
    while (flo < 0 && klo > 1e-300) khi = klo, fhi = flo, klo /= 10, flo = f(klo);
    if (flo == 0) return klo;
    if (flo < 0) return std::nullopt;
    auto g = [&](double lk) { return f(std::exp(lk)); };
    return std::exp(root(g, std::log(klo), std::log(khi), flo, fhi));
}

}  // namespace midair
