// fit_trajectory: synthetic measurements of known flights (the exact model's trajectory,
// sampled, plus Gaussian noise from a fixed seed) must give back the truth within the
// stated uncertainties, and the stated uncertainties must be calibrated (about 68 % of
// fits within one sigma). Failures: data that cannot determine the parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "midair/midair.hpp"

namespace {

using namespace midair;

/// Standard normal deviates by Box-Muller from mt19937 (whose sequence the standard fixes,
/// unlike std::normal_distribution's), so that the data are the same on every platform.
struct Normal {
    std::mt19937 gen;
    explicit Normal(std::uint32_t seed) : gen(seed) {}
    double operator()() {
        double u1 = (gen() + 0.5) / 4294967296.0, u2 = (gen() + 0.5) / 4294967296.0;
        return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
    }
};

struct Samples {
    std::vector<double> t, x, y;
};

/// n points of the exact trajectory of l from t = T/(n+1) to n T/(n+1) (the ball in flight),
/// noise of standard deviation sigma (m) on x and y (on y only when untimed: x is then the
/// abscissa at which y was measured).
Samples synthetic(const Launch& l, int n, double sigma, std::uint32_t seed, bool timed = true) {
    auto pts = ExactLaunch(l).sample(n + 2);
    Normal noise(seed);
    Samples s;
    for (int i = 1; i <= n; ++i) {
        if (timed) s.t.push_back(pts[i].t);
        s.x.push_back(pts[i].x + (timed ? sigma * noise() : 0.0));
        s.y.push_back(pts[i].y + sigma * noise());
    }
    return s;
}

const Launch truth{30, 40, 0.002, 9.81};

TEST(Fit, NoiselessDataGiveTheTruth) {
    // without noise the fit is limited by the integration (1e-12) and the optimizer's
    // tolerances (1e-12 relative on q): 1e-7 relative leaves room for both
    auto s = synthetic(truth, 30, 0, 1);
    auto f = fit_trajectory(s.t, s.x, s.y);
    EXPECT_NEAR(f.v0.value / truth.v0, 1, 1e-7);
    EXPECT_NEAR(f.angle.value / truth.angle_deg, 1, 1e-7);
    EXPECT_NEAR(f.k.value / truth.k, 1, 1e-7);
    EXPECT_LT(f.residual_rms, 1e-8);
}

TEST(Fit, NoisyDataWithinStatedUncertainty) {
    // 3 sigma: a fixed seed, and a 0.3 % chance per parameter for a calibrated sigma
    for (bool timed : {true, false}) {
        auto s = synthetic(truth, 40, 0.05, 42, timed);
        auto f = fit_trajectory(timed ? std::span<const double>(s.t) : std::span<const double>(), s.x, s.y);
        SCOPED_TRACE(timed ? "t,x,y" : "x,y");
        EXPECT_LT(std::fabs(f.v0.value - truth.v0), 3 * f.v0.sigma);
        EXPECT_LT(std::fabs(f.angle.value - truth.angle_deg), 3 * f.angle.sigma);
        EXPECT_LT(std::fabs(f.k.value - truth.k), 3 * f.k.sigma);
        // the uncertainties are informative: k to better than 50 %, v0 to 1 %
        EXPECT_LT(f.k.sigma, 0.5 * truth.k);
        EXPECT_LT(f.v0.sigma, 0.01 * truth.v0);
        // residual RMS estimates the noise: within 25 % for 40-80 residuals
        EXPECT_NEAR(f.residual_rms / 0.05, 1, 0.25);
        EXPECT_EQ(f.points, 40);
        EXPECT_EQ(f.residuals.size(), std::size_t(timed ? 80 : 40));
    }
}

TEST(Fit, UncertaintiesAreCalibrated) {
    // 40 independent data sets: for a calibrated sigma the count within one sigma is
    // binomial(40, 0.683), mean 27.3, sd 2.9; [18, 36] is beyond 3 sd either side
    int within[3] = {0, 0, 0};
    const int sets = 40;
    for (int seed = 0; seed < sets; ++seed) {
        auto s = synthetic(truth, 25, 0.1, 1000 + seed);
        auto f = fit_trajectory(s.t, s.x, s.y);
        within[0] += std::fabs(f.v0.value - truth.v0) < f.v0.sigma;
        within[1] += std::fabs(f.angle.value - truth.angle_deg) < f.angle.sigma;
        within[2] += std::fabs(f.k.value - truth.k) < f.k.sigma;
    }
    for (int j = 0; j < 3; ++j) {
        EXPECT_GE(within[j], 18) << j;
        EXPECT_LE(within[j], 36) << j;
    }
}

TEST(Fit, LaunchHeight) {
    Launch l = truth;
    l.height = 1.8;
    auto s = synthetic(l, 40, 0.03, 7);
    FitOptions o;
    o.fit_height = true;
    auto f = fit_trajectory(s.t, s.x, s.y, o);
    ASSERT_TRUE(f.height);
    EXPECT_LT(std::fabs(f.height->value - 1.8), 3 * f.height->sigma);
    EXPECT_LT(std::fabs(f.v0.value - l.v0), 3 * f.v0.sigma);
    EXPECT_LT(std::fabs(f.k.value - l.k), 3 * f.k.sigma);
}

TEST(Fit, FailsWhenTheDataCannotDetermineTheParameters) {
    std::vector<double> t{0.1}, x{3}, y{2};
    EXPECT_THROW(fit_trajectory(t, x, y), fit_failure);  // 2 residuals, 3 parameters
    std::vector<double> t2{0.5, 0.5, 0.5}, x2{1, 2, 3}, y2{1, 1, 1};
    EXPECT_THROW(fit_trajectory(t2, x2, y2), fit_failure);  // no time span
    std::vector<double> xs{1, 2, 3, 4, 5}, ys{1, 2, 3, 4, 5};
    EXPECT_THROW(fit_trajectory({}, xs, ys), fit_failure);  // a straight line: no gravity
    // three points of a parabola determine no drag: four are needed for (x, y) data
    std::vector<double> x3{1, 2, 3}, y3{0.9, 1.6, 2.1};
    EXPECT_THROW(fit_trajectory({}, x3, y3), fit_failure);
    std::vector<double> bad{1, NAN, 3};
    EXPECT_THROW(fit_trajectory({}, bad, y3), invalid_input);                   // not finite
    std::vector<double> neg{-1, 2, 3, 4}, y4{1, 2, 2.5, 2.7};
    EXPECT_THROW(fit_trajectory({}, neg, y4), invalid_input);                   // before the launch
    EXPECT_THROW(fit_trajectory({}, x3, y4), invalid_input);                    // columns of unequal length
}

}  // namespace
