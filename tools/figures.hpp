// The paper's Figures 2-8 and the `plot` command's figures, as data for tools/plot.hpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "midair/midair.hpp"
#include "plot.hpp"

namespace midair::figures {

/// Points of one model's trajectory y(x) or height y(t) (n points).
plot::Series trajectory(const Launch& l, Model m, const SolveOptions& o, bool height_time, const std::string& title, int n = 201);

/// L(theta0) of one model for theta0 in [0.5, 90] deg every 0.5 deg, times scale.
plot::Series range_angle(const Launch& l, Model m, const SolveOptions& o, double scale, const std::string& title);

/// The seven figures of `midair paper --figures`: fig2 ... fig8.
std::vector<plot::Figure> paper_figures();

}  // namespace midair::figures
