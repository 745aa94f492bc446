// Every invalid input class throws midair::invalid_input naming the parameter.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "midair/midair.hpp"

namespace {

using namespace midair;
const double nan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();

void expect_invalid(const Launch& l, const std::string& param) {
    for (Model m : {Model::analytic, Model::exact, Model::rk4, Model::parabolic}) {
        try {
            solve(l, m);
            ADD_FAILURE() << "no exception for " << param << " with " << to_string(m);
        } catch (const invalid_input& e) {
            EXPECT_EQ(e.parameter(), param);
            EXPECT_NE(std::string(e.what()).find(param), std::string::npos);
            EXPECT_FALSE(e.valid_range().empty());
        }
    }
}

TEST(Validation, EachParameterEachClass) {
    for (double v : {0.0, -1.0, nan, inf, 2e6}) expect_invalid({v, 45, 0.001, 9.81}, "v0");
    for (double a : {0.0, -10.0, 90.0000001, nan, inf}) expect_invalid({10, a, 0.001, 9.81}, "angle");
    for (double k : {-1e-9, nan, inf, 1e9}) expect_invalid({10, 45, k, 9.81}, "k");
    for (double g : {0.0, -9.81, nan, inf}) expect_invalid({10, 45, 0.001, g}, "g");
}

TEST(Validation, DragSpecifications) {
    EXPECT_THROW(k_from_terminal_speed(0), invalid_input);
    EXPECT_THROW(k_from_terminal_speed(nan), invalid_input);
    EXPECT_DOUBLE_EQ(k_from_terminal_speed(40), 0.000625);
    EXPECT_THROW(k_from_physical(0.145, -0.07, 0.35, 1.2, 9.81), invalid_input);
    // k = rho c_d S / (2 m g): a tennis ball, 57 g, 6.7 cm, c_d 0.55 at 1.225 kg/m^3
    double S = M_PI * 0.067 * 0.067 / 4;
    EXPECT_DOUBLE_EQ(k_from_physical(0.057, 0.067, 0.55, 1.225, 9.81), 1.225 * 0.55 * S / (2 * 0.057 * 9.81));
    ASSERT_TRUE(find_ball("tennis"));
    EXPECT_EQ(find_ball("tennis")->k, 0.002);
    EXPECT_FALSE(find_ball("cricket"));  // a physical preset (balls.hpp), not one of the paper's
}

TEST(Validation, Rk4Step) {
    for (double h : {0.0, -1e-3, 2.0, nan}) EXPECT_THROW(solve_rk4({10, 45, 0.001, 9.81}, h), invalid_input);
}

}  // namespace
