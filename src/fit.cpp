// Fit of (v0, theta0, k[, h0]) to measured points by Levenberg-Marquardt on the exact
// model (midair/fit.hpp).
//
// Notation: q = (v0, theta0 in degrees, k[, h0]) the parameters, r(q) the residuals
// (model minus data), J = dr/dq, m = size of r, n = size of q.
#include "midair/fit.hpp"
#include "midair/launch.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/NonLinearOptimization>
#include <boost/numeric/odeint.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>

#include "midair/error.hpp"

namespace midair {
namespace {

constexpr double deg = std::numbers::pi / 180;

struct Data {
    std::vector<double> t, x, y;  // t empty: (x, y) data; sorted by t (or x)
    double g;
    bool fit_height;
};

/// Residuals of the exact model at q: x and y at each time, or y at each abscissa.
/// Returns false where the model cannot be evaluated (v0 <= 0; for (x, y) data an angle
/// at which the flight does not move forward), so that the optimizer can step back.
bool residuals(const Data& d, const Eigen::VectorXd& q, Eigen::VectorXd& r) {
    namespace odeint = boost::numeric::odeint;
    using S = std::array<double, 4>;
    const double v0 = q[0], th = q[1] * deg, k = q[2], h0 = d.fit_height ? q[3] : 0.0, g = d.g;
    if (!(v0 > 0 && std::isfinite(v0) && std::isfinite(th) && std::isfinite(k) && std::isfinite(h0))) return false;
    const double vx0 = v0 * std::cos(th), vy0 = v0 * std::sin(th);
    auto stepper = odeint::make_dense_output(1e-12, 1e-12, odeint::runge_kutta_dopri5<S>());
    std::size_t i = 0;
    S s0{0, h0, vx0, vy0};
    if (!d.t.empty()) {
        // in time: state (x, y, vx, vy)
        auto rhs = [g, k](const S& s, S& ds, double) {
            double V = std::hypot(s[2], s[3]);
            ds = {s[2], s[3], -g * k * V * s[2], -g - g * k * V * s[3]};
        };
        std::vector<double> times{0.0};
        times.insert(times.end(), d.t.begin(), d.t.end());
        bool first = true;
        odeint::integrate_times(stepper, rhs, s0, times.begin(), times.end(), 1e-3 * (d.t.back() + 1e-9),
                                [&](const S& s, double) {
                                    if (first) { first = false; return; }
                                    r[2 * i] = s[0] - d.x[i];
                                    r[2 * i + 1] = s[1] - d.y[i];
                                    ++i;
                                });
    } else {
        // in x (the flight moves forward: vx > 0 stays so under drag): state (t, y, vx, vy)
        if (!(vx0 > 1e-6 * v0)) return false;
        auto rhs = [g, k](const S& s, S& ds, double) {
            double V = std::hypot(s[2], s[3]);
            ds = {1 / s[2], s[3] / s[2], -g * k * V, (-g - g * k * V * s[3]) / s[2]};
        };
        std::vector<double> xs{0.0};
        xs.insert(xs.end(), d.x.begin(), d.x.end());
        bool first = true;
        odeint::integrate_times(stepper, rhs, s0, xs.begin(), xs.end(), 1e-3 * (d.x.back() + 1e-9),
                                [&](const S& s, double) {
                                    if (first) { first = false; return; }
                                    r[i] = s[1] - d.y[i];
                                    ++i;
                                });
    }
    return r.allFinite();
}

/// Residuals and their Jacobian for Eigen's Levenberg-Marquardt. With fix_k the parameter
/// vector omits k (held at 0: the fit on the bound k >= 0).
struct Functor {
    using Scalar = double;
    using InputType = Eigen::VectorXd;
    using ValueType = Eigen::VectorXd;
    using JacobianType = Eigen::MatrixXd;
    enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
    const Data* d = nullptr;
    int n = 3, m = 0;
    bool fix_k = false;
    int inputs() const { return n; }
    int values() const { return m; }
    /// the full parameter vector (v0, angle, k[, h0]) of a reduced one
    Eigen::VectorXd full(const Eigen::VectorXd& q) const {
        if (!fix_k) return q;
        Eigen::VectorXd f(n + 1);
        f << q[0], q[1], 0.0, q.tail(n - 2);
        return f;
    }
    int operator()(const Eigen::VectorXd& q, Eigen::VectorXd& r) const {
        if (!residuals(*d, full(q), r)) r.setConstant(1e12);  // a wall: the optimizer shortens its step
        return 0;
    }
    /// Central differences with a step of 1e-6 of each parameter's own scale, floored by its
    /// natural scale (v0 itself; 1 degree; k: 1/v0^2, i.e. 1e-6 in p = k v0^2; height:
    /// v0^2/g): truncation ~1e-12 relative, against the integration's 1e-12 noise a
    /// Jacobian good to ~1e-6. The floor matters at k ~ 0 (drag-free data), where a step
    /// relative to k alone vanishes into the noise.
    int df(const Eigen::VectorXd& q, Eigen::MatrixXd& J) const {
        J.resize(m, n);
        Eigen::VectorXd qp = q, rp(m), rm(m);
        const double v0 = std::max(std::fabs(q[0]), 1e-3);
        for (int j = 0; j < n; ++j) {
            const int role = fix_k && j >= 2 ? j + 1 : j;  // 0 v0, 1 angle, 2 k, 3 height
            const double natural = role == 0 ? v0 : role == 1 ? 1.0 : role == 2 ? 1 / (v0 * v0) : v0 * v0 / d->g;
            const double h = 1e-6 * std::max(std::fabs(q[j]), natural);
            qp[j] = q[j] + h;
            (*this)(qp, rp);
            qp[j] = q[j] - h;
            (*this)(qp, rm);
            qp[j] = q[j];
            J.col(j) = (rp - rm) / (2 * h);
        }
        return 0;
    }
};

/// The drag-free start: linear least squares of the parabola through the data.
Eigen::VectorXd start(const Data& d) {
    const int n = int(d.x.size()), np = d.fit_height ? 4 : 3;
    Eigen::VectorXd q(np);
    q.setZero();
    if (!d.t.empty()) {
        // x = vx t + a t^2, y = [h0] + vy t + b t^2
        Eigen::MatrixXd A(n, 2), B(n, d.fit_height ? 3 : 2);
        Eigen::VectorXd X(n), Y(n);
        for (int i = 0; i < n; ++i) {
            double t = d.t[i];
            A.row(i) << t, t * t;
            if (d.fit_height) B.row(i) << 1, t, t * t;
            else B.row(i) << t, t * t;
            X[i] = d.x[i];
            Y[i] = d.y[i];
        }
        Eigen::VectorXd a = A.colPivHouseholderQr().solve(X), b = B.colPivHouseholderQr().solve(Y);
        double vx = a[0], vy = d.fit_height ? b[1] : b[0];
        q[0] = std::hypot(vx, vy);
        q[1] = std::atan2(vy, vx) / deg;
        if (d.fit_height) q[3] = b[0];
    } else {
        // y = [h0] + u x + w x^2, u = tan theta0, w = -g / (2 v0^2 cos^2 theta0)
        Eigen::MatrixXd B(n, d.fit_height ? 3 : 2);
        Eigen::VectorXd Y(n);
        for (int i = 0; i < n; ++i) {
            double x = d.x[i];
            if (d.fit_height) B.row(i) << 1, x, x * x;
            else B.row(i) << x, x * x;
            Y[i] = d.y[i];
        }
        Eigen::VectorXd b = B.colPivHouseholderQr().solve(Y);
        double u = d.fit_height ? b[1] : b[0], w = d.fit_height ? b[2] : b[1];
        double c = 1 / std::sqrt(1 + u * u);
        q[0] = std::sqrt(-d.g / (2 * w)) / c;
        // a drag-free speed beyond the domain of midair/launch.hpp: the points lie on a line
        if (!(w < 0 && q[0] <= 1e6)) throw fit_failure("the points do not curve downward: they cannot be a flight under gravity");
        q[1] = std::atan(u) / deg;
        if (d.fit_height) q[3] = b[0];
    }
    if (!(q.allFinite() && q[0] > 0)) throw fit_failure("the points do not determine a launch (no drag-free start could be found)");
    return q;
}

}  // namespace

FitResult fit_trajectory(std::span<const double> t, std::span<const double> x, std::span<const double> y, const FitOptions& options) {
    if (x.size() != y.size() || (!t.empty() && t.size() != x.size()))
        throw invalid_input("data", fmt::format("{} t, {} x, {} y values", t.size(), x.size(), y.size()), "columns of equal length");
    if (!(options.g >= min_gravity && options.g <= 1e4)) throw invalid_input("g", format_value(options.g), domain::g);
    const bool timed = !t.empty();
    const std::size_t npts = x.size();
    for (std::size_t i = 0; i < npts; ++i) {
        for (auto [name, v] : {std::pair{"x", x[i]}, {"y", y[i]}, {"t", timed ? t[i] : 0.0}})
            if (!std::isfinite(v)) throw invalid_input(name, format_value(v), fmt::format("a finite number (point {})", i + 1));
        if ((timed ? t[i] : x[i]) < 0)
            throw invalid_input(timed ? "t" : "x", format_value(timed ? t[i] : x[i]),
                                fmt::format("a number >= 0, measured from the launch (point {})", i + 1));
    }
    Data d;
    d.g = options.g;
    d.fit_height = options.fit_height;
    // sorted by the independent variable (the integration visits the points in order)
    std::vector<std::size_t> order(npts);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return timed ? t[a] < t[b] : x[a] < x[b]; });
    for (auto i : order) {
        if (timed) d.t.push_back(t[i]);
        d.x.push_back(x[i]);
        d.y.push_back(y[i]);
    }
    const int n = options.fit_height ? 4 : 3;
    const int m = int(timed ? 2 * npts : npts);
    if (m < n + 1)
        throw fit_failure(fmt::format("{} point{} give{} {} residuals for {} parameters: at least {} points are needed", npts,
                                      npts == 1 ? "" : "s", npts == 1 ? "s" : "", m, n,
                                      timed ? (n + 2) / 2 : n + 1));
    const std::vector<double>& indep = timed ? d.t : d.x;
    if (!(indep.back() > indep.front()))
        throw fit_failure(fmt::format("all points have the same {}: the data span no flight", timed ? "t" : "x"));

    using namespace Eigen::LevenbergMarquardtSpace;
    auto minimize = [&](Functor& f, Eigen::VectorXd& q) {
        Eigen::LevenbergMarquardt<Functor> lm(f);
        lm.parameters.maxfev = 4000;
        lm.parameters.xtol = 1e-12;
        lm.parameters.ftol = 1e-12;
        auto status = lm.minimize(q);
        if (status == ImproperInputParameters || status == TooManyFunctionEvaluation || status == UserAsked)
            throw fit_failure(fmt::format("the fit did not converge (Levenberg-Marquardt status {})", int(status)));
        return int(lm.iter);
    };
    Eigen::VectorXd q = start(d);
    Functor f{&d, n, m, false};
    int iterations = minimize(f, q);
    // k >= 0: an optimum below 0 means the constrained optimum lies on the bound; refit
    // the other parameters with k = 0 (drag-free data give k = 0, not a failure)
    bool at_bound = false;
    if (q[2] < 0) {
        Functor fr{&d, n - 1, m, true};
        Eigen::VectorXd qr(n - 1);
        qr << q[0], q[1], q.tail(n - 3);
        iterations += minimize(fr, qr);
        q = fr.full(qr);
        at_bound = true;
    }

    Eigen::VectorXd r(m);
    if (!residuals(d, q, r)) throw fit_failure("the fit ended where the model cannot be evaluated");
    Eigen::MatrixXd J(m, n);
    f.df(q, J);
    // rank: singular values of J with equilibrated columns; below 1e-9 of the largest the
    // data cannot tell the parameters apart (their errors would exceed 1e9 times the noise)
    Eigen::VectorXd scale = J.colwise().norm().transpose();
    constexpr const char* names[4] = {"v0", "angle", "k", "height"};
    for (int j = 0; j < n; ++j)
        if (!(scale[j] > 0)) throw fit_failure(fmt::format("the data do not depend on {} at the fitted point", names[j]));
    Eigen::MatrixXd Js = J * scale.cwiseInverse().asDiagonal();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(Js, Eigen::ComputeThinV);
    const auto& sv = svd.singularValues();
    if (!(sv[n - 1] > 1e-9 * sv[0]))
        throw fit_failure(fmt::format("the data cannot determine v0, angle and k{} (condition number {:.3g})",
                                      options.fit_height ? " and the height" : "", sv[0] / sv[n - 1]));
    // s^2 = RSS / (m - n): with k on its bound the fit has one parameter less
    const double rss = r.squaredNorm(), s2 = rss / (m - n + (at_bound ? 1 : 0));
    // covariance s^2 (J^T J)^-1 = s^2 D^-1 V S^-2 V^T D^-1 (D = diag(scale)); at the bound
    // the k row is the one-sided spread of the unconstrained problem
    Eigen::MatrixXd Vs = svd.matrixV() * sv.cwiseInverse().asDiagonal();
    Eigen::MatrixXd cov = s2 * scale.cwiseInverse().asDiagonal() * (Vs * Vs.transpose()) * scale.cwiseInverse().asDiagonal();

    FitResult res;
    auto est = [&](int j) { return Estimate{q[j], std::sqrt(cov(j, j))}; };
    res.v0 = est(0);
    res.angle = est(1);
    res.k = est(2);
    if (options.fit_height) res.height = est(3);
    res.covariance.resize(std::size_t(n) * n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) res.covariance[std::size_t(i) * n + j] = cov(i, j);
    res.residual_rms = std::sqrt(rss / m);
    res.points = int(npts);
    res.iterations = iterations;
    res.k_at_bound = at_bound;
    // residuals in the order of the input points
    res.residuals.assign(std::size_t(m), 0.0);
    for (std::size_t s = 0; s < npts; ++s) {
        if (timed) {
            res.residuals[2 * order[s]] = r[2 * s];
            res.residuals[2 * order[s] + 1] = r[2 * s + 1];
        } else {
            res.residuals[order[s]] = r[s];
        }
    }
    return res;
}

}  // namespace midair
