// midair/paper.hpp -- the paper itself: its printed tables, their comparison with midair's
// exact and analytic models, its section-4 checks, the nomogram's definition and the data
// of Figures 2-8. `midair paper` (and any other front end) only prints what is here.
//
// Table 1 as printed (strings, so that the printed precision is known). Rows: the seven
// characteristics; for each, the three angles 20, 45, 70 degrees; in each cell the three
// balls in the paper's order: baseball, shuttlecock, tennis.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "midair/characteristics.hpp"
#include "midair/optimize.hpp"

namespace midair::paper {

struct Ball {
    std::string_view name;
    double v0, k;
};
// The paper's speeds and printed k (section 4).
inline constexpr std::array<Ball, 3> table1_balls{{{"baseball", 55, 0.000625}, {"shuttlecock", 80, 0.022}, {"tennis", 70, 0.002}}};
inline constexpr std::array<double, 3> table1_angles{20, 45, 70};

struct Cell {
    std::string_view numeric, analytic;
};
struct Row {
    std::string_view key, symbol, unit;
    std::array<std::array<Cell, 3>, 3> cells;  // [angle][ball]
};

inline constexpr std::array<Row, 7> table1{{
    {"range", "L", "m",
     {{{{{"114.88", "115.17"}, {"14.17", "14.10"}, {"79.46", "79.69"}}},
       {{{"137.63", "137.04"}, {"12.54", "12.57"}, {"80.86", "80.62"}}},
       {{{"84.72", "84.22"}, {"6.86", "7.05"}, {"47.27", "47.58"}}}}}},
    {"apex_x", "x_a", "m",
     {{{{{"64.13", "64.08"}, {"10.06", "10.05"}, {"49.48", "49.40"}}},
       {{{"79.05", "78.57"}, {"9.07", "9.01"}, {"51.62", "51.18"}}},
       {{{"47.6", "47.2"}, {"4.84", "4.80"}, {"29.32", "29.04"}}}}}},
    {"max_height", "H", "m",
     {{{{{"13.22", "13.21"}, {"2.89", "2.89"}, {"11.82", "11.81"}}},
       {{{"46.84", "46.61"}, {"7.28", "7.24"}, {"35.39", "35.15"}}},
       {{{"77.20", "76.74"}, {"10.54", "10.49"}, {"54.81", "54.42"}}}}}},
    {"flight_time", "T", "s",
     {{{{{"3.263", "3.282"}, {"1.428", "1.534"}, {"3.020", "3.103"}}},
       {{{"6.137", "6.166"}, {"2.386", "2.43"}, {"5.275", "5.355"}}},
       {{{"7.932", "7.911"}, {"3.022", "2.925"}, {"6.712", "6.662"}}}}}},
    {"impact_angle", "theta_d", "deg",
     {{{{{"-30.3", "-30.2"}, {"-65.5", "-68.0"}, {"-45.0", "-45.7"}}},
       {{{"-62.2", "-61.8"}, {"-84.0", "-82.1"}, {"-74.1", "-73.0"}}},
       {{{"-78.8", "-78.0"}, {"-88.3", "-86.1"}, {"-84.2", "-82.4"}}}}}},
    {"ascent_time", "t_a", "s",
     {{{{{"1.532", "1.532"}, {"0.518", "0.517"}, {"1.303", "1.301"}}},
       {{{"2.801", "2.792"}, {"0.793", "0.789"}, {"2.164", "2.153"}}},
       {{{"3.603", "3.587"}, {"0.967", "0.961"}, {"2.707", "2.690"}}}}}},
    {"asymptote_x", "x_as", "m",
     {{{{{"234.0", "233.8"}, {"15.9", "15.9"}, {"111.4", "111.3"}}},
       {{{"199.0", "198.8"}, {"13.0", "13.0"}, {"93.7", "93.5"}}},
       {{{"111.6", "111.5"}, {"7.0", "7.0"}, {"52.2", "52.0"}}}}}},
}};

/// One unit of the last printed digit of a printed number ("114.88" -> 0.01).
double last_digit_unit(std::string_view s);

/// One cell of Table 1 next to midair's values.
struct Table1Cell {
    std::string_view key, symbol, unit;   ///< the characteristic (characteristic_table's key)
    std::string_view ball;
    double v0 = 0, k = 0, angle = 0;
    std::string_view printed_numeric, printed_analytic;  ///< as printed
    double exact = 0, analytic = 0;       ///< midair's exact and analytic models
    double error_percent = 0;             ///< 100 (analytic - exact) / |exact|
    /// the printed numeric value differs from the exact one by more than half a unit of its
    /// last printed digit: beyond rounding
    bool numeric_off = false;
    int decimals = 0;                     ///< printed decimals
};

/// The 63 cells in the paper's row order: quantity, then ball (baseball, shuttlecock,
/// tennis), then angle.
std::vector<Table1Cell> table1_comparison();

/// The largest |midair analytic - printed analytic| in units of the last printed digit.
double table1_worst_analytic_vs_printed(const std::vector<Table1Cell>& cells);

/// Table 2 as printed: optimal angle (deg) and maximal range (m), numeric and analytic.
struct Table2Row {
    std::string_view ball;
    double v0, k, numeric_angle, numeric_range, analytic_angle, analytic_range;
};
inline constexpr std::array<Table2Row, 3> table2{{{"baseball", 55, 0.000625, 38.9, 139.8, 38.7, 139.4},
                                                  {"tennis", 70, 0.002, 32.6, 85.4, 32.4, 85.1},
                                                  {"shuttlecock", 80, 0.022, 24.1, 14.3, 24.1, 14.2}}};

struct Table2Comparison {
    Table2Row printed;
    Optimum exact, analytic;
    double angle_error_percent = 0, range_error_percent = 0;  ///< analytic against exact
};
std::vector<Table2Comparison> table2_comparison();

/// The two angles for L = 60 m read off Figure 4.
struct TwoAnglesRow {
    std::string_view ball;
    double v0, k, read_low, read_high;
};
inline constexpr double figure4_range = 60;
inline constexpr std::array<TwoAnglesRow, 2> figure4_angles{{{"tennis", 70, 0.002, 9, 63}, {"baseball", 55, 0.000625, 7, 77}}};
struct TwoAnglesComparison {
    TwoAnglesRow printed;
    AnglesForRange analytic, exact;
};
std::vector<TwoAnglesComparison> figure4_comparison();

/// Figure 7, the nomogram: lines k = k0 x multiplier, points V0 = 10, 20, ..., 80 m/s,
/// and the reading example, point A (11).
inline constexpr double nomogram_k0 = 0.000625;
inline constexpr std::array<double, 7> nomogram_multipliers{1, 1.5, 2, 3, 4, 6, 10};
inline constexpr std::array<double, 8> nomogram_speeds{10, 20, 30, 40, 50, 60, 70, 80};
struct NomogramExample {
    double v0, k;
    double read_range, read_angle;        ///< read off the figure: 87 m, 35.9 deg
    double numeric_range, numeric_angle;  ///< the paper's numerical values: 86.8 m, 35.7 deg
};
inline constexpr NomogramExample nomogram_point_a{55, 0.0015, 87, 35.9, 86.8, 35.7};
struct NomogramPoint {
    int line = 0;
    double multiplier = 0, k = 0, v0 = 0;
    Optimum optimum;
};
/// 7 x 8 points, line by line, speeds ascending (g = 9.81); progress(done, total) after
/// each point, for a front end's progress bar (the rk4 model takes seconds).
std::vector<NomogramPoint> nomogram_points(Model m, const std::function<void(std::size_t, std::size_t)>& progress = {});

/// Section 4's single-number checks: the shuttlecock at 45 deg (formulas H = 7.2 m,
/// L = 12.5 m as printed, truncated; without drag 163.1 m, 652.4 m, 11.533 s), and the same
/// launch with k = 1e-13, where the formulas must give the parabola's values.
struct SectionFourCheck {
    Launch launch;
    Characteristics analytic, parabolic;
    double printed_H, printed_L;                                   ///< the formulas, as printed
    double printed_parabolic_H, printed_parabolic_L, printed_parabolic_T;
};
SectionFourCheck check_shuttlecock();
SectionFourCheck check_tiny_k();

// ---------------------------------------------------------------- Figures 2-8, as data
/// One curve of a figure. `role` says what it is, for a renderer's style: a model name
/// ("exact", "analytic", "parabolic", "rk4"), a ball ("baseball", "tennis",
/// "shuttlecock"), or "marks", "surface", "plane", "intersection", "point".
struct Curve {
    std::string title, role;
    std::vector<std::vector<double>> rows;  ///< columns x y (z); an empty row separates scan lines
};
struct Panel {
    std::string title, xlabel, ylabel, zlabel;
    std::vector<Curve> curves;
    std::vector<std::pair<double, std::string>> vlines;  ///< x, label
    std::optional<double> hline;
    bool surface = false;
};
struct Figure {
    std::string name, title;  ///< "fig2", "Figure 2. Trajectories ..."
    std::vector<Panel> panels;
};

/// Points of one model's trajectory y(x) (or y(t) with height_time), n points.
Curve trajectory_curve(const Launch& l, Model m, const SolveOptions& o, bool height_time, const std::string& title, int n = 201);
/// L(theta0) of one model for theta0 in [0.5, 90] deg every 0.5 deg, times scale.
Curve range_angle_curve(const Launch& l, Model m, const SolveOptions& o, double scale, const std::string& title);
/// The paper's Figures 2-8: fig2 ... fig8.
std::vector<Figure> figures();

}  // namespace midair::paper
