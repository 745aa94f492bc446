// midair/characteristics.hpp -- the one result type of every model.
#pragma once

#include <optional>

#include "midair/model.hpp"

namespace midair {

/// The seven characteristics of a flight (paper, section 3), SI units, angles in degrees.
struct Characteristics {
    Model model = Model::analytic;
    double range = 0;         ///< L: distance to the return to y = 0, m
    double apex_x = 0;        ///< x_a: abscissa of the apex, m
    double max_height = 0;    ///< H: maximum height, m
    double flight_time = 0;   ///< T: time to the return to y = 0, s
    double ascent_time = 0;   ///< t_a: time to the apex, s
    double impact_angle = 0;  ///< theta_d: angle of the velocity at impact, degrees (< 0)
    /// x_as: the vertical asymptote of the trajectory, m; none without drag (k = 0).
    std::optional<double> asymptote_x;
};

}  // namespace midair
