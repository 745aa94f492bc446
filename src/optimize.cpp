#include "midair/optimize.hpp"

#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/roots.hpp>

#include <cmath>
#include <limits>
#include <numbers>

#include "midair/characteristics.hpp"
#include "midair/error.hpp"
#include "midair/rk4.hpp"

namespace midair {
namespace {

constexpr double rad = std::numbers::pi / 180;

void check_range(double range) {
    if (!(range > 0 && std::isfinite(range))) throw invalid_input("range", format_value(range), "a finite number > 0 (m)");
}

double range_at(Launch l, double angle, Model m, const SolveOptions& o) {
    l.angle_deg = angle;
    return solve(l, m, o).range;
}

/// TOMS 748 on a bracket [a, b] with f(a), f(b) of opposite signs, to a few ulps.
template <class F>
double root(F f, double a, double b, double fa, double fb) {
    std::uintmax_t iters = 200;
    auto r = boost::math::tools::toms748_solve(f, a, b, fa, fb, boost::math::tools::eps_tolerance<double>(50), iters);
    return 0.5 * (r.first + r.second);
}

}  // namespace

Optimum optimal_angle(const Launch& launch, Model m, const SolveOptions& o) {
    Launch probe = launch;
    probe.angle_deg = 45;
    validate(probe);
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
    // low: L increases on (0, theta_opt]; L(0+) -> 0
    const double a_min = 1e-9;
    double fl = f(a_min);
    out.low = fl >= 0 ? a_min : root(f, a_min, out.max.angle, fl, fmax);
    // high: L decreases on [theta_opt, 90]; L(90) = 0
    double fh = f(90.0);
    out.high = fh >= 0 ? 90.0 : root(f, out.max.angle, 90.0, fmax, fh);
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
        return solve(x, m, o).range - range;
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
    Launch l = launch;
    l.k = 0;
    validate(l);
    auto f = [&](double k) {
        Launch x = launch;
        x.k = k;
        return solve(x, m, o).range - range;
    };
    double f0 = f(0);
    if (f0 < 0) return std::nullopt;
    if (f0 == 0) return 0.0;
    // k is solved in log space: ranges span decades of k
    double kmax = max_drag_parameter / (launch.v0 * launch.v0);
    if (m == Model::rk4) kmax = std::min(kmax, rk4_max_rate_step / (launch.g * launch.v0 * o.rk4_step) * (1 - 1e-12));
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
