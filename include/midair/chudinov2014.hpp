// midair/chudinov2014.hpp -- the author's earlier, simpler formulas (model chudinov2014).
//
// P. S. Chudinov, "Approximate analytical description of the projectile motion with a
// quadratic drag force", Athens Journal of Natural & Formal Sciences 1(2), 97-106 (2014),
// doi 10.30958/ajs.1-2-2. Stated range of use: 0 <= theta0 <= 70 deg, V0 <= 50 m/s,
// p = k V0^2 <= 1.5. With lambda(theta) = ln tan(theta/2 + pi/4) = atanh(sin theta):
//
//   H   = V0^2 sin^2 theta0 / (g (2 + p sin theta0))
//   T   = 2 sqrt(2 H / g)
//   V_a = V0 cos theta0 / sqrt(1 + p (sin theta0 + cos^2 theta0 lambda(theta0)))   (apex speed)
//   L   = V_a T,   t_a = (T - k H V_a) / 2,   x_a = sqrt(L H cot theta0)
//   theta_d = -arctan(L H / (L - x_a)^2)
//   y(x) = H x (L - x) / (x_a^2 + (L - 2 x_a) x),  y(t) = H t (T - t) / (t_a^2 + (T - 2 t_a) t)
//   x(t) = L (w1^2 + w2 + w1 sqrt(w1^2 + c w2)) / (2 w1^2 + a1 w2),
//          a1 = L / x_a, w1 = t - t_a, w2 = 2 t (T - t) / a1, c = 2 (a1 - 1) / a1
//
// No vertical asymptote (asymptote_x is none). Like the 2015 paper's formulas these assume
// launch and landing at one level and still air. At k = 0 they are the parabola (10).
// Evaluation: cos^2 theta0 lambda = c0^2 atanh(s0) in the form of angles.hpp (accurate to
// 90 deg); x(t) before the apex as w2 (1 + c w1 / (s - w1)), s = sqrt(w1^2 + c w2), which is
// the same expression without the cancellation of w1^2 + w1 s for w1 < 0. Accuracy against
// an 80-digit mpmath evaluation of the formulas as printed: tests/test_chudinov2014.cpp.
#pragma once

#include "midair/characteristics.hpp"
#include "midair/launch.hpp"

namespace midair {

class Chudinov2014Launch {
public:
    /// Throws midair::invalid_input for an input outside the domain, a launch height or wind.
    explicit Chudinov2014Launch(const Launch& launch);
    const Launch& launch() const noexcept { return launch_; }
    const Characteristics& characteristics() const noexcept { return result_; }
    /// The speed at the apex V_a, m/s.
    double apex_speed() const noexcept { return va_; }
    /// y(x) for 0 <= x <= L.
    double height_at_x(double x) const noexcept;
    /// y(t) for 0 <= t <= T.
    double height_at_t(double t) const noexcept;
    /// x(t) for 0 <= t <= T.
    double x_at_t(double t) const noexcept;

private:
    Launch launch_;
    Characteristics result_;
    double va_ = 0;
};

/// Shorthand for Chudinov2014Launch(launch).characteristics().
Characteristics solve_chudinov2014(const Launch& launch);

}  // namespace midair
