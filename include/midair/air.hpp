// midair/air.hpp -- air density and kinematic viscosity, for the drag constant
// k = rho c_d S / (2 m g) of a physical ball (midair/balls.hpp, midair/drag.hpp).
//
//   standard_atmosphere(h)   ICAO/ISA troposphere, 0 <= h <= 11000 m: T = 288.15 - 0.0065 h,
//                            p = 101325 (T/288.15)^(g0 M / (R L)), dry air
//   humid_air(T, p, RH)      moist air as a mixture of ideal gases: rho = (p - e)/(R_d T) +
//                            e/(R_v T), e = RH e_s(T), e_s by Buck (1981)
// Kinematic viscosity nu = mu / rho with Sutherland's law for mu (dry air).
#pragma once

namespace midair {

struct Air {
    double density = 0;              ///< kg/m^3
    double kinematic_viscosity = 0;  ///< m^2/s
    double temperature = 0;          ///< K
    double pressure = 0;             ///< Pa
};

/// ISA at geometric altitude h (m), 0 <= h <= 11000. Throws invalid_input("altitude").
Air standard_atmosphere(double altitude);

/// Air at temperature (deg C, -50..60), pressure (Pa, 1e4..1.2e5), relative humidity
/// (0..1). Throws invalid_input naming the parameter.
Air humid_air(double temperature_c, double pressure, double relative_humidity);

}  // namespace midair
