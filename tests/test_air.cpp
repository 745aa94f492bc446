// Air density against published tables: the ICAO standard atmosphere (ISA) and moist air.
#include <gtest/gtest.h>

#include "midair/midair.hpp"

namespace {

using namespace midair;

// ISA table values (ICAO Doc 7488 / U.S. Standard Atmosphere 1976): rho(0) = 1.2250,
// rho(1000 m) = 1.1117, rho(1200 m) = 1.0895, rho(2000 m) = 1.0066, rho(5000 m) = 0.7364
// kg/m^3; 0.2 % (the tolerance; the tables print 4-5 digits).
TEST(Air, StandardAtmosphere) {
    EXPECT_NEAR(standard_atmosphere(0).density, 1.2250, 1.2250 * 2e-3);
    EXPECT_NEAR(standard_atmosphere(1000).density, 1.1117, 1.1117 * 2e-3);
    EXPECT_NEAR(standard_atmosphere(1200).density, 1.0895, 1.0895 * 2e-3);
    EXPECT_NEAR(standard_atmosphere(2000).density, 1.0066, 1.0066 * 2e-3);
    EXPECT_NEAR(standard_atmosphere(5000).density, 0.7364, 0.7364 * 2e-3);
    EXPECT_NEAR(standard_atmosphere(1200).pressure, 87716, 87716 * 2e-3);
    // kinematic viscosity at sea level: 1.4607e-5 m^2/s (ISA)
    EXPECT_NEAR(standard_atmosphere(0).kinematic_viscosity, 1.4607e-5, 1.4607e-5 * 2e-3);
    EXPECT_THROW(standard_atmosphere(-1), invalid_input);
}

// Moist air: dry air at 20 deg C and 101325 Pa is 1.2041 kg/m^3; humidity lowers it (water
// vapour is lighter): 1.1988 at 50 % (CIPM-2007 formula, as tabulated). 30 deg C,
// 87520 Pa, 40 %: the two-gas formula with e_s(30 deg C) = 4246 Pa (Buck) gives 0.99836.
TEST(Air, HumidAir) {
    EXPECT_NEAR(humid_air(20, 101325, 0).density, 1.2041, 1.2041 * 2e-3);
    EXPECT_NEAR(humid_air(20, 101325, 0.5).density, 1.1988, 1.1988 * 2e-3);
    EXPECT_NEAR(humid_air(30, 87520, 0.4).density, 0.99836, 0.99836 * 2e-3);
    EXPECT_LT(humid_air(30, 87520, 0.9).density, humid_air(30, 87520, 0.1).density);
    EXPECT_THROW(humid_air(20, 101325, 1.5), invalid_input);
    EXPECT_THROW(humid_air(80, 101325, 0.5), invalid_input);
}

}  // namespace
