// Test helper: reads the committed high-precision reference tables (scripts/gen_reference.py).
#pragma once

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
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line.rfind("category", 0) == 0) continue;
        std::stringstream ss(line);
        std::vector<std::string> c;
        std::string cell;
        while (std::getline(ss, cell, ',')) c.push_back(cell);
        c.resize(12);
        RefCase r;
        r.category = c[0];
        r.launch = Launch{std::stod(c[1]), std::stod(c[2]), std::stod(c[3]), std::stod(c[4])};
        for (int i = 0; i < 7; ++i)
            if (!c[5 + i].empty()) r.value[i] = std::stod(c[5 + i]);
        out.push_back(r);
    }
    return out;
}

inline std::array<std::optional<double>, 7> values(const Characteristics& c) {
    return {c.range, c.apex_x, c.max_height, c.flight_time, c.ascent_time, c.impact_angle, c.asymptote_x};
}

}  // namespace midair::test
