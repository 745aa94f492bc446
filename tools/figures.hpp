// The paper's Figures 2-8 and the `plot` command's figures: the library's figure data
// (midair/paper.hpp) dressed in gnuplot styles for tools/plot.hpp. Only presentation here.
#pragma once

#include <string>
#include <vector>

#include "midair/paper.hpp"
#include "plot.hpp"

namespace midair::figures {

/// A curve of the library with the gnuplot style of its role.
plot::Series styled(const paper::Curve& c);

/// The seven figures of `midair paper --figures`: fig2 ... fig8.
std::vector<plot::Figure> paper_figures();

}  // namespace midair::figures
