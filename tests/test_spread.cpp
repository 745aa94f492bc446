// midair::spread (midair/spread.hpp): Monte Carlo against the linearisation for small
// uncertainty, a zero standard deviation reproduces solve(), a seed reproduces the samples,
// and samples outside the domain are rejected and counted.
#include <gtest/gtest.h>

#include <cmath>

#include "midair/error.hpp"
#include "midair/model.hpp"
#include "midair/spread.hpp"

namespace {

using namespace midair;

SpreadSpec base() {
    SpreadSpec s;
    s.throw_input.v0 = "30";
    s.throw_input.angle = "40";
    s.throw_input.ball = "soccer";
    s.samples = 100000;
    s.threads = 2;
    return s;
}

// Small uncertainty (0.2 % of v0, 0.1 deg): the characteristics are nearly linear in the
// inputs over the spread, so Monte Carlo and linearisation must agree to the sampling error.
// Mean: its standard error is sd/sqrt(N); 5 standard errors plus the second-order bias
// f'' sd^2 / 2 (< 1e-5 relative here: sd^2 ~ 4e-6 relative). Standard deviation: the
// sample sd's relative standard error is 1/sqrt(2(N-1)) = 0.22 %; 5 of them plus 0.5 % for
// the curvature of f over the spread.
TEST(Spread, MonteCarloAgreesWithTheLinearisation) {
    for (Model m : {Model::analytic, Model::exact, Model::chudinov2014}) {
        SpreadSpec s = base();
        s.throw_input.model = std::string(to_string(m));
        s.uncertain = {{"v0", 0.06}, {"angle", 0.1}};
        const SpreadResult r = spread(s);
        EXPECT_EQ(r.accepted, s.samples);
        for (std::size_t c = 0; c < 6; ++c) {
            ASSERT_TRUE(r.monte_carlo[c] && r.linear_sd[c]) << c;
            const auto& mc = *r.monte_carlo[c];
            const double f0 = *value(r.at_nominal, c), lsd = *r.linear_sd[c];
            EXPECT_NEAR(mc.mean, f0, 5 * lsd / std::sqrt(double(s.samples)) + 1e-5 * std::fabs(f0)) << to_string(m) << " " << c;
            EXPECT_NEAR(mc.sd / lsd, 1, 5 / std::sqrt(2.0 * double(s.samples - 1)) + 0.005) << to_string(m) << " " << c;
            EXPECT_LT(mc.q05, mc.q50);
            EXPECT_LT(mc.q50, mc.q95);
            // normal inputs, nearly linear f: the 5-95 % interval is 2 x 1.645 sd
            EXPECT_NEAR((mc.q95 - mc.q05) / (2 * 1.6448536 * mc.sd), 1, 0.02) << c;
        }
        EXPECT_GT(r.range_correlation.at(0), 0.9);  // the range follows v0
        if (m == Model::exact) EXPECT_FALSE(r.model_error[0]);
        else EXPECT_TRUE(r.model_error[0]);
    }
}

TEST(Spread, ZeroStandardDeviationReproducesSolve) {
    SpreadSpec s = base();
    s.samples = 1000;
    s.uncertain = {{"v0", 0.0}, {"angle", 0.0}};
    const SpreadResult r = spread(s);
    const Characteristics c = solve(r.nominal.launch, Model::analytic);
    for (std::size_t i = 0; i < 7; ++i) {
        ASSERT_TRUE(r.monte_carlo[i]);
        EXPECT_EQ(r.monte_carlo[i]->mean, *value(c, i));
        EXPECT_EQ(r.monte_carlo[i]->q05, *value(c, i));
        EXPECT_EQ(r.monte_carlo[i]->q95, *value(c, i));
        EXPECT_EQ(r.monte_carlo[i]->sd, 0);
    }
}

TEST(Spread, SeedReproducesDifferentSeedDiffers) {
    SpreadSpec s = base();
    s.samples = 5000;
    s.uncertain = {{"v0", 1.0}, {"k", 0.0001}};
    s.throw_input.ball.reset();
    s.throw_input.k = "0.0014";
    s.keep_samples = true;
    const SpreadResult a = spread(s), b = spread(s);
    EXPECT_EQ(a.samples, b.samples);
    s.seed = 2;
    const SpreadResult c = spread(s);
    EXPECT_NE(a.samples, c.samples);
    // uniform: the same standard deviation, bounded by sd sqrt(3)
    s.distribution = Distribution::uniform;
    const SpreadResult u = spread(s);
    double lo = 1e9, hi = -1e9, sum = 0, sum2 = 0;
    for (const auto& row : u.samples) lo = std::min(lo, row[0]), hi = std::max(hi, row[0]), sum += row[0], sum2 += row[0] * row[0];
    const double n = double(u.samples.size()), mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_GE(lo, 30 - std::sqrt(3.0) - 1e-12);
    EXPECT_LE(hi, 30 + std::sqrt(3.0) + 1e-12);
    EXPECT_NEAR(sd, 1.0, 5 * 0.9 / std::sqrt(n));  // the sd of a sample sd of a uniform: ~0.9/sqrt(n)
}

// Near 90 deg a spread of the angle reaches beyond the domain: those samples are rejected
// and counted. P(angle > 90) = P(z > 0.5) = 0.30854 for angle 89 +- 2 deg; the count is
// binomial: 5 standard deviations sqrt(p (1-p) N).
TEST(Spread, SamplesOutsideTheDomainAreRejectedAndCounted) {
    SpreadSpec s = base();
    s.throw_input.angle = "89";
    s.uncertain = {{"angle", 2.0}};
    const SpreadResult r = spread(s);
    EXPECT_EQ(r.accepted + r.rejected, s.samples);
    const double p = 0.308537538725987, N = double(s.samples);
    EXPECT_NEAR(double(r.rejected), p * N, 5 * std::sqrt(p * (1 - p) * N));
}

TEST(Spread, RefusesBadSpecifications) {
    SpreadSpec s = base();
    s.uncertain = {{"v0", -1}};
    EXPECT_THROW(spread(s), invalid_input);
    s.uncertain = {{"mass", 0.01}};  // the ball gives the drag: there is no mass input to vary
    EXPECT_THROW(spread(s), invalid_input);
    s.uncertain = {{"colour", 1}};
    EXPECT_THROW(spread(s), invalid_input);
    s.uncertain = {{"v0", 1}, {"v0", 2}};
    EXPECT_THROW(spread(s), invalid_input);
    s.uncertain = {{"height", 0.5}};  // not given: defaults to 0 and is varied, but the analytic model takes no height
    EXPECT_NO_THROW({
        const auto r = spread(s);
        EXPECT_EQ(r.accepted, 0u);
        EXPECT_EQ(r.rejected, s.samples);
    });
    s.uncertain = {};
    s.samples = 0;
    EXPECT_THROW(spread(s), invalid_input);
}

}  // namespace
