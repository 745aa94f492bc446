// Test helper: reads the committed high-precision reference tables (scripts/gen_reference.py).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "midair/characteristics.hpp"
#include "midair/launch.hpp"

namespace midair::test {

inline const char* const names[7] = {"range", "apex_x", "max_height", "flight_time", "ascent_time", "impact_angle", "asymptote_x"};

struct RefCase {
    std::string category;
    Launch launch;
    std::array<std::optional<double>, 7> value;  // none where the table is empty (no asymptote)
};

inline std::vector<RefCase> read_reference(const std::string& file) {
    std::ifstream in(std::string(MIDAIR_TEST_DATA) + "/" + file);
    std::vector<RefCase> out;
    std::string line;
    int first = 5;  // the column of the first value: 6 in a table with a height column
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (line.rfind("category", 0) == 0) {
            if (line.rfind("category,v0,angle,k,g,height,", 0) == 0) first = 6;
            continue;
        }
        std::stringstream ss(line);
        std::vector<std::string> c;
        std::string cell;
        while (std::getline(ss, cell, ',')) c.push_back(cell);
        c.resize(first + 7);
        RefCase r;
        r.category = c[0];
        r.launch = Launch{std::stod(c[1]), std::stod(c[2]), std::stod(c[3]), std::stod(c[4])};
        if (first == 6) r.launch.height = std::stod(c[5]);
        for (int i = 0; i < 7; ++i)
            if (!c[first + i].empty()) r.value[i] = std::stod(c[first + i]);
        out.push_back(r);
    }
    return out;
}

inline std::array<std::optional<double>, 7> values(const Characteristics& c) {
    return {c.range, c.apex_x, c.max_height, c.flight_time, c.ascent_time, c.impact_angle, c.asymptote_x};
}

/// Compares solver(launch) with every case of a reference table, output by output, with
/// tolerance tol(i) for output i (relative; absolute against V0^2/g where the reference
/// is exactly 0). Returns the worst error of each output; counts the comparisons in *n.
template <class Solver, class Tol>
std::array<double, 7> compare_with_reference(const std::string& file, Solver solver, Tol tol, int* n = nullptr) {
    std::array<double, 7> worst{};
    int checked = 0;
    for (const auto& c : read_reference(file)) {
        auto got = values(solver(c.launch));
        for (int i = 0; i < 7; ++i) {
            SCOPED_TRACE(c.category + " " + names[i] + " v0=" + std::to_string(c.launch.v0) + " angle=" +
                         std::to_string(c.launch.angle_deg) + " k=" + std::to_string(c.launch.k) + " height=" + std::to_string(c.launch.height));
            EXPECT_EQ(got[i].has_value(), c.value[i].has_value());
            if (!got[i] || !c.value[i]) continue;
            double ref = *c.value[i], v = *got[i];
            EXPECT_TRUE(std::isfinite(v));
            double err = ref == 0 ? std::fabs(v) / (c.launch.v0 * c.launch.v0 / c.launch.g) : std::fabs(v / ref - 1);
            EXPECT_LE(err, tol(i)) << "got " << v << " reference " << ref;
            worst[i] = std::max(worst[i], err);
            ++checked;
        }
    }
    if (n) *n = checked;
    return worst;
}

}  // namespace midair::test
