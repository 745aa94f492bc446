#include "midair/air.hpp"

#include <cmath>

#include "midair/error.hpp"

namespace midair {
namespace {

constexpr double R_d = 287.05287;  // J/(kg K), dry air (ISA: R / M = 8.31446 / 0.0289644)
constexpr double R_v = 461.495;    // J/(kg K), water vapour
constexpr double g0 = 9.80665, L = 0.0065, T0 = 288.15, p0 = 101325;

/// Sutherland's law for the dynamic viscosity of air, Pa s (ISA constants).
double sutherland(double T) { return 1.458e-6 * T * std::sqrt(T) / (T + 110.4); }

}  // namespace

Air standard_atmosphere(double h) {
    if (!(h >= 0 && h <= 11000)) throw invalid_input("altitude", format_value(h), "a number in [0, 11000] (m, the troposphere)");
    const double T = T0 - L * h;
    const double p = p0 * std::pow(T / T0, g0 / (R_d * L));
    const double rho = p / (R_d * T);
    return {rho, sutherland(T) / rho, T, p};
}

Air humid_air(double tc, double p, double rh) {
    if (!(tc >= -50 && tc <= 60)) throw invalid_input("temperature", format_value(tc), "a number in [-50, 60] (deg C)");
    if (!(p >= 1e4 && p <= 1.2e5)) throw invalid_input("pressure", format_value(p), "a number in [10000, 120000] (Pa)");
    if (!(rh >= 0 && rh <= 1)) throw invalid_input("humidity", format_value(rh), "a number in [0, 1]");
    const double T = tc + 273.15;
    const double es = 611.21 * std::exp((18.678 - tc / 234.5) * (tc / (257.14 + tc)));  // Buck (1981), Pa
    const double e = rh * es;
    const double rho = (p - e) / (R_d * T) + e / (R_v * T);
    return {rho, sutherland(T) / rho, T, p};
}

}  // namespace midair
