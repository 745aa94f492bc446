// midair/fit.hpp -- launch speed, angle and drag (and launch height) fitted to measured
// points of one flight.
//
// Model: the exact model, system (1) of the paper (gravity and quadratic drag, still air),
// launched from x = 0 at t = 0 and height h0 (0 unless fitted). Data: points (t, x, y), or
// points (x, y) when no times were measured, x and t >= 0 from the launch point.
// Residuals: x and y at each t (t, x, y data), or y at each x (x, y data), in metres.
//
// Method: nonlinear least squares by Levenberg-Marquardt (Eigen's MINPACK port,
// unsupported/Eigen/NonLinearOptimization) with a central-difference Jacobian; the model
// is integrated by Boost.Odeint's Dormand-Prince 5(4) at tolerance 1e-12 (in t, or in x
// for x, y data). The start is the drag-free fit (linear least squares of a parabola,
// Eigen's QR). k >= 0 is a bound: when the free optimum lies at k < 0 the other
// parameters are refitted with k = 0 (k_at_bound). Uncertainties: the covariance s^2 (J^T J)^-1 with s^2 = RSS / (m - n), m
// residuals, n parameters: one standard deviation each, valid for independent errors of
// equal variance in the data.
//
// Failure (midair::fit_failure, with a reason): fewer residuals than parameters + 1,
// points that do not describe a flight (no time span, x not increasing), a Jacobian of
// numerically deficient rank (the data cannot separate the parameters), or no
// convergence.
#pragma once

#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace midair {

/// The data cannot determine the parameters, or the fit did not converge.
class fit_failure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct FitOptions {
    double g = 9.81;           ///< gravity, m/s^2
    bool fit_height = false;   ///< also fit the launch height h0 (else h0 = 0)
};

/// One fitted parameter: value and standard deviation.
struct Estimate {
    double value = 0, sigma = 0;
};

struct FitResult {
    Estimate v0;                    ///< launch speed, m/s
    Estimate angle;                 ///< launch angle, degrees
    Estimate k;                     ///< drag constant, s^2/m^2 (>= 0; 0 with k_at_bound for drag-free data)
    std::optional<Estimate> height; ///< launch height, m (when fitted)
    /// The covariance matrix s^2 (J^T J)^-1, row-major, n x n in the parameters' order
    /// v0 (m/s), angle (deg), k (s^2/m^2)[, height (m)]; its diagonal is the sigmas squared.
    std::vector<double> covariance;
    double residual_rms = 0;        ///< sqrt(RSS / m), m
    std::vector<double> residuals;  ///< model minus data, m (x then y per point for t, x, y data)
    int points = 0, iterations = 0;
    /// k is held at its bound 0: the unconstrained optimum lay at k < 0 (data without
    /// measurable drag); k.sigma is then the one-sided spread of the unconstrained fit.
    bool k_at_bound = false;
};

/// Fits to points (t[i], x[i], y[i]); t may be empty for (x, y) data. Throws
/// midair::invalid_input for non-finite values or spans of different lengths, and
/// midair::fit_failure when the data cannot determine the parameters.
FitResult fit_trajectory(std::span<const double> t, std::span<const double> x, std::span<const double> y,
                         const FitOptions& options = {});

}  // namespace midair
