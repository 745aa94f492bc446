// Figures with gnuplot: midair writes a data file and a readable gnuplot script per
// figure, runs gnuplot, and leaves script and data beside the image so that a figure can
// be restyled by editing its script. Nothing else in midair needs gnuplot.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace midair::plot {

struct Series {
    std::string title;
    std::string style;  // gnuplot "with ..." clause
    std::vector<std::vector<double>> rows;  // columns x y (z)
};

struct Panel {
    std::string title, xlabel, ylabel, zlabel;
    std::vector<Series> series;
    std::vector<std::pair<double, std::string>> vlines;  // x, label
    std::optional<double> hline;
    std::string extra;    // further gnuplot commands for this panel
    bool surface = false;  // splot
};

struct Figure {
    std::string name;   // file stem
    std::string title;  // figure title
    std::vector<Panel> panels;
};

/// The gnuplot executable on PATH, or empty.
std::string find_gnuplot();

/// The message for a missing gnuplot (names the Debian package).
std::string missing_gnuplot_message();

/// Writes DIR/NAME.dat and DIR/NAME.gp and runs gnuplot to make each of the outputs
/// (file names ending in .svg, .png or .pdf, in DIR). Returns "" or an error message.
std::string render(const Figure& fig, const std::string& dir, const std::vector<std::string>& outputs);

/// Style of each model's curve (the paper's convention: exact solid black, formulas red dots).
std::string model_style(const std::string& model);

}  // namespace midair::plot
