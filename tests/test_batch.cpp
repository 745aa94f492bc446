// The batch path equals the scalar path lane by lane (it evaluates each lane with the
// scalar code, so the budget is 0 ulp), for lengths that are not a multiple of any vector
// width or thread split, with invalid lanes mixed in; it never throws.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "midair/midair.hpp"

namespace {

using namespace midair;

TEST(Batch, LaneByLaneEqualsScalarWithInvalidLanes) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t n : {1u, 3u, 7u, 130u, 1001u}) {
        std::vector<double> v0(n), ang(n), k(n);
        for (std::size_t i = 0; i < n; ++i) {
            v0[i] = 10 + 0.37 * i;
            ang[i] = 1 + std::fmod(7.3 * i, 89);
            k[i] = i % 5 == 0 ? 0 : 1e-4 * (1 + i % 17);
        }
        if (n > 2) v0[1] = nan, ang[2] = 95;  // invalid lanes
        std::vector<double> o[7];
        for (auto& x : o) x.assign(n, -1);
        std::vector<LaneStatus> st(n);
        for (Model m : {Model::analytic, Model::exact, Model::parabolic}) {
            for (unsigned threads : {1u, 2u}) {
                std::size_t done = solve_batch({v0, ang, k, 9.81}, {o[0], o[1], o[2], o[3], o[4], o[5], o[6], st}, m, threads);
                ASSERT_EQ(done, n);
                for (std::size_t i = 0; i < n; ++i) {
                    Launch l{v0[i], ang[i], k[i], 9.81};
                    bool valid = true;
                    try {
                        validate(l);
                    } catch (const invalid_input&) {
                        valid = false;
                    }
                    if (!valid) {
                        EXPECT_EQ(st[i], LaneStatus::invalid_input) << i;
                        for (auto& x : o) EXPECT_TRUE(std::isnan(x[i])) << i;
                        continue;
                    }
                    ASSERT_EQ(st[i], LaneStatus::ok) << i;
                    auto c = solve(l, m);
                    EXPECT_EQ(o[0][i], c.range);
                    EXPECT_EQ(o[2][i], c.max_height);
                    EXPECT_EQ(o[5][i], c.impact_angle);
                    EXPECT_EQ(o[6][i], c.asymptote_x.value_or(std::numeric_limits<double>::infinity()));
                }
            }
        }
    }
}

TEST(Batch, ShortOutputLimitsTheLanes) {
    std::vector<double> in(10, 45.0), v0(10, 30.0), k(10, 1e-3), out(4);
    std::vector<double> big[6];
    for (auto& b : big) b.assign(10, 0);
    std::vector<LaneStatus> st(10);
    EXPECT_EQ(solve_batch({v0, in, k}, {out, big[0], big[1], big[2], big[3], big[4], big[5], st}, Model::analytic), 4u);
}

}  // namespace
