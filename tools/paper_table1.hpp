// The paper's Table 1 as printed (strings, so that the printed precision is known).
// Rows: the seven characteristics; for each, the three angles 20, 45, 70 degrees; in
// each cell the three balls in the paper's order: baseball, shuttlecock, tennis.
#pragma once

#include <array>
#include <string_view>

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
inline double last_digit_unit(std::string_view s) {
    auto dot = s.find('.');
    double u = 1;
    if (dot != std::string_view::npos)
        for (std::size_t i = dot + 1; i < s.size(); ++i) u /= 10;
    return u;
}

}  // namespace midair::paper
