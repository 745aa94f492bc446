// Ball presets (data/balls.csv): at least 15 cited objects, k from the physical formula,
// and terminal speeds that agree with the paper's reference [6] for its three balls.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "midair/midair.hpp"

namespace {

using namespace midair;

TEST(Balls, FifteenCitedPresetsWithDistinctNames) {
    auto all = balls();
    EXPECT_GE(all.size(), 15u);
    std::set<std::string> names;
    for (const auto& b : all) {
        EXPECT_FALSE(b.source.empty()) << b.name;
        EXPECT_GT(b.mass, 0);
        EXPECT_GT(b.diameter, 0);
        EXPECT_GT(b.cd, 0);
        EXPECT_TRUE(names.insert(b.name).second) << b.name;
        EXPECT_FALSE(find_ball(b.name)) << b.name << " clashes with a paper preset";
    }
}

TEST(Balls, KFromThePhysicalFormula) {
    auto s = *find_sports_ball("soccer");
    double S = std::numbers::pi * s.diameter * s.diameter / 4;
    EXPECT_DOUBLE_EQ(s.k(1.225, 9.81), 1.225 * s.cd * S / (2 * s.mass * 9.81));
    EXPECT_DOUBLE_EQ(s.k(1.0, 9.81) / s.k(1.225, 9.81), 1.0 / 1.225);  // k is proportional to rho
}

// The paper (from Cohen et al. 2014) gives V_term = 40, 22 and 6.7 m/s for baseball, tennis
// and shuttlecock. The physical presets come from rulebooks and c_d from other literature,
// so they are an independent check: within 5 % for the balls, 10 % for the shuttlecock
// (its c_d depends on the feather skirt).
TEST(Balls, TerminalSpeedsAgreeWithThePaper) {
    auto vterm = [](const char* n) { return 1 / std::sqrt(find_sports_ball(n)->k(1.225, 9.81)); };
    EXPECT_NEAR(vterm("baseball-mlb"), 40, 2.0);
    EXPECT_NEAR(vterm("tennis-itf"), 22, 1.1);
    EXPECT_NEAR(vterm("shuttlecock-bwf"), 6.7, 0.67);
}

}  // namespace
