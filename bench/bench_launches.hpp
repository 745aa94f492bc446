// The benchmarks' inputs (bench/midair_bench.cpp, bench/kernel_ab.cpp): a fixed spread of
// launches over the paper's range (angles 5..85 deg, the three balls' k at their speeds),
// so that no model is measured on a single lucky input.
#pragma once

#include <vector>

#include "midair/launch.hpp"

namespace midair::bench {

inline std::vector<Launch> launches() {
    std::vector<Launch> v;
    const double balls[3][2] = {{55, 0.000625}, {80, 0.022}, {70, 0.002}};
    for (auto& b : balls)
        for (double a = 5; a < 90; a += 10) v.push_back({b[0], a, b[1], 9.81});
    return v;
}

}  // namespace midair::bench
