// Exact solution by quadrature of (3) with theta as the independent variable.
//
// Notation: s0, c0 = sin, cos theta0; u = tan theta; p = k V0^2; c = p c0^2;
// f(theta) = sin/cos^2 + atanh(sin) of (2); f0 = f(theta0); P1 = 1 + c f0.
// From (2), V^2 = V0^2 c0^2 / Den with Den = cos^2(theta) (1 + c (f0 - f(theta))).
// Ascending branch, delta = theta0 - theta in [0, theta0]: f0 - f = (u0 - u) f[u, u0]
// (divided difference, evaluated without cancellation) and u0 - u = sin(delta) /
// (c0 cos theta), so Den = cos^2 theta + p c0 sin(delta) cos(theta) f[u, u0].
// Descending branch, phi = -theta in [0, 90 deg): f0 - f = f0 + f(phi), so
// Den = cos^2(phi) P1 + p c0^2 (sin phi + cos^2(phi) atanh(sin phi)), finite at 90 deg.
#include "midair/exact.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <boost/math/tools/roots.hpp>
#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "angles.hpp"
#include "midair/analytic.hpp"
#include "midair/error.hpp"
#include "series.hpp"

namespace midair {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double rad2deg = 180 / pi;

// Quadrature tolerance on Boost's error estimate, relative to each piece's L1 norm. The
// estimate |K21 - G10| measures the error of the 10-point Gauss rule, while the 21-point
// Kronrod result is returned, which on these analytic integrands is far more accurate: a
// tolerance of 1e-11 yields results within a few ulps of the 30-digit reference
// (tests/test_exact_reference.cpp). A tighter one only makes the recursion chase the
// rounding floor of the estimate (measured: 1e-12 is 300x slower, no more accurate).
constexpr double quad_tol = 1e-11;
constexpr unsigned quad_depth = 12;

/// atanh(s) for 0 <= s < 1, accurate as s -> 1 (given c = sqrt(1 - s^2) accurately).
double atanh_sc(double s, double c) { return s < 0.5 ? std::atanh(s) : std::log1p(s) - std::log(c); }

/// f[u, v] = (f(v) - f(u)) / (v - u) for 0 <= u <= v, f(u) = u sqrt(1 + u^2) + asinh(u).
double f_divdiff(double u, double v) {
    double Su = std::sqrt(1 + u * u), Sv = std::sqrt(1 + v * v);
    double first = (u + v) * (1 + u * u + v * v) / (v * Sv + u * Su);
    double sigma = (u + v) / (v * Su + u * Sv);
    return first + sigma * detail::asinh_ratio((v - u) * sigma);
}

template <class F>
double gk(F f, double a, double b) {
    return boost::math::quadrature::gauss_kronrod<double, 21>::integrate(f, a, b, quad_depth, quad_tol);
}

/// Integral over [a, b] split geometrically toward a where a layer of width w sits there:
/// pieces [a, a + w], [a + w, a + 4w], ... so that each piece sees a smooth integrand.
template <class F>
double integrate_layered(F f, double a, double b, double w) {
    double len = b - a;
    if (!(w > 0) || w >= len / 4) return gk(f, a, b);
    double sum = 0, lo = a, hi = a + w;
    while (hi < b) {
        sum += gk(f, lo, hi);
        lo = hi;
        hi = a + 4 * (hi - a);
    }
    return sum + gk(f, lo, b);
}

struct Flight {
    double V0, g, s0, c0, u0, p, P1;

    // Den on the ascending branch at delta = theta0 - theta; cos(theta0 - delta) as
    // c0 cos(delta) + s0 sin(delta), a sum of positive terms, keeps precision near 90 deg.
    double den_up(double delta, double& cs, double& tn) const {
        double sd = std::sin(delta), cd = std::cos(delta);
        cs = c0 * cd + s0 * sd;
        tn = (s0 * cd - c0 * sd) / cs;
        return cs * cs + p * c0 * sd * cs * f_divdiff(std::max(tn, 0.0), u0);
    }
    // Den on the descending branch from sin(phi), cos(phi), phi = -theta
    double den_down_sc(double sphi, double cphi) const {
        return cphi * cphi * P1 + p * c0 * c0 * (sphi + cphi * cphi * atanh_sc(sphi, cphi));
    }
};

}  // namespace

ExactLaunch::ExactLaunch(const Launch& launch) : launch_(launch) {
    validate(launch);
    Characteristics& r = result_;
    r.model = Model::exact;
    const double V0 = launch.v0, g = launch.g, k = launch.k;
    const double p = k * V0 * V0;
    const auto [s0, c0] = detail::sincos_deg(launch.angle_deg);

    if (k == 0 || c0 == 0) {
        // Closed forms: the parabola, or the vertical throw (notes, section 3).
        if (k == 0) {
            const double V02g = V0 * V0 / g;
            r.range = 2 * V02g * s0 * c0;
            r.apex_x = V02g * s0 * c0;
            r.max_height = V02g * s0 * s0 / 2;
            r.ascent_time = V0 * s0 / g;
            r.flight_time = 2 * r.ascent_time;
            r.impact_angle = -launch.angle_deg;
            r.asymptote_x.reset();
        } else {
            const double sp = std::sqrt(p), sk = std::sqrt(k);
            r.range = r.apex_x = 0;
            r.max_height = std::log1p(p) / (2 * g * k);
            r.ascent_time = std::atan(sp) / (g * sk);
            r.flight_time = r.ascent_time + std::asinh(sp) / (g * sk);
            r.impact_angle = -90;
            r.asymptote_x = 0.0;
        }
        return;
    }

    const double A = c0 * c0 * atanh_sc(s0, c0);
    const Flight F{V0, g, s0, c0, s0 / c0, p, 1 + p * (s0 + A)};
    const double th0r = launch.angle_deg * (pi / 180);  // theta0 in radians
    const double W2 = V0 * V0 * c0 * c0;                 // V^2 = W2 / Den

    // ascending: delta in [0, theta0]; boundary layer at delta = 0 of width about
    // c0 / (1 + 2 p) (heavy drag, near-vertical throws)
    const double w_up = c0 / (4 * (1 + 2 * p));
    auto xa_f = [&](double d) { double cs, tn; return W2 / F.den_up(d, cs, tn); };
    auto ya_f = [&](double d) { double cs, tn; double den = F.den_up(d, cs, tn); return W2 / den * tn; };
    auto ta_f = [&](double d) { double cs, tn; double den = F.den_up(d, cs, tn); return V0 * c0 / (std::sqrt(den) * cs); };
    const double x_a = integrate_layered(xa_f, 0.0, th0r, w_up) / g;
    const double H = integrate_layered(ya_f, 0.0, th0r, w_up) / g;
    const double t_a = integrate_layered(ta_f, 0.0, th0r, w_up) / g;

    // descending: phi = -theta. The impact angle is solved for in phi when it is below 45
    // degrees and in psi = 90 deg - phi otherwise, so that the unknown keeps its relative
    // precision whether the impact is near horizontal (tiny theta0) or near vertical.
    // Near-vertical impacts have a layer at psi ~ c0 sqrt(p / P1).
    const double phi_guess = -AnalyticLaunch(launch).characteristics().impact_angle / rad2deg;
    const bool by_psi = phi_guess > pi / 4;
    // sin and cos of phi at the integration variable v (phi, or psi)
    auto sc = [by_psi](double v) {
        return by_psi ? std::pair(std::cos(v), std::sin(v)) : std::pair(std::sin(v), std::cos(v));
    };
    auto den = [&](double v) { auto [sp, cp] = sc(v); return F.den_down_sc(sp, cp); };
    auto yd_f = [&](double v) { auto [sp, cp] = sc(v); return W2 / F.den_down_sc(sp, cp) * (sp / cp); };
    auto xd_f = [&](double v) { return W2 / den(v); };
    auto td_f = [&](double v) { auto [sp, cp] = sc(v); return V0 * c0 / (std::sqrt(F.den_down_sc(sp, cp)) * cp); };
    const double w_down = 0.25 * c0 * std::min(1.0, std::sqrt(p / F.P1)) + 1e-300;
    // (1/g) times the integral from the apex (phi = 0) to v
    auto descent = [&](auto f, double v) {
        return (by_psi ? integrate_layered(f, v, pi / 2, w_down) : gk(f, 0.0, v)) / g;
    };

    // impact: (1/g) int V^2 tan(phi) dphi from 0 to phi_d equals H; bracketed Newton
    double v_guess = by_psi ? pi / 2 - phi_guess : phi_guess;
    double v_lo, v_hi;
    if (by_psi) {
        v_lo = 1e-3 * v_guess, v_hi = pi / 2;
        while (descent(yd_f, v_lo) < H) v_lo *= 1e-3;
    } else {
        v_lo = 0, v_hi = std::min(4 * v_guess, pi / 2 * (1 - 1e-9));
        while (descent(yd_f, v_hi) < H) v_hi = 0.5 * (v_hi + pi / 2);
    }
    const double sgn = by_psi ? -1 : 1;  // d(descent)/dv
    auto fn = [&](double v) { return std::pair<double, double>(descent(yd_f, v) - H, sgn * yd_f(v) / g); };
    std::uintmax_t iters = 60;
    const double vd = boost::math::tools::newton_raphson_iterate(fn, v_guess, v_lo, v_hi, 50, iters);
    const double phid = by_psi ? pi / 2 - vd : vd;

    const double L = x_a + descent(xd_f, vd);
    const double T = t_a + descent(td_f, vd);
    // asymptote x(-90 deg) = L + (1/g) int_(phi_d)^(90 deg) V^2, by tanh-sinh in psi,
    // which copes with the endpoint psi = 0
    static thread_local boost::math::quadrature::tanh_sinh<double> ts;  // abscissae computed once
    auto xas_f = [&](double psi) { return W2 / F.den_down_sc(std::cos(psi), std::sin(psi)); };
    const double psid = by_psi ? vd : pi / 2 - vd;
    const double xas = L + ts.integrate(xas_f, 0.0, psid, quad_tol) / g;

    r.range = L;
    r.apex_x = x_a;
    r.max_height = H;
    r.flight_time = T;
    r.ascent_time = t_a;
    r.impact_angle = -phid * rad2deg;
    r.asymptote_x = xas;
}

std::vector<State> ExactLaunch::sample(int n) const {
    if (n < 2) throw invalid_input("points", std::to_string(n), "an integer >= 2");
    namespace odeint = boost::numeric::odeint;
    using S = std::array<double, 4>;  // x, y, vx, vy
    const double g = launch_.g, k = launch_.k;
    auto rhs = [g, k](const S& s, S& ds, double) {
        double V = std::hypot(s[2], s[3]);
        ds[0] = s[2];
        ds[1] = s[3];
        ds[2] = -g * k * V * s[2];
        ds[3] = -g - g * k * V * s[3];
    };
    const auto [s0, c0] = detail::sincos_deg(launch_.angle_deg);
    S s{0, 0, launch_.v0 * c0, launch_.v0 * s0};
    const double T = result_.flight_time;
    std::vector<double> times(n);
    for (int i = 0; i < n; ++i) times[i] = T * i / (n - 1);
    std::vector<State> out;
    out.reserve(n);
    auto stepper = odeint::make_dense_output(1e-12, 1e-12, odeint::runge_kutta_dopri5<S>());
    odeint::integrate_times(stepper, rhs, s, times.begin(), times.end(), T / (100.0 * n),
                            [&](const S& st, double t) { out.push_back({t, st[0], st[1], st[2], st[3]}); });
    return out;
}

Characteristics solve_exact(const Launch& launch) { return ExactLaunch(launch).characteristics(); }

}  // namespace midair
