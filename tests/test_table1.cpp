// The paper's Table 1: all 63 analytic cells, and the numeric column against our exact
// and rk4 models wherever the paper's numbers are right.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "midair/paper.hpp"
#include "midair/midair.hpp"
#include "reference.hpp"

namespace {

using namespace midair;

double pick(const Characteristics& c, std::string_view key) {
    auto v = test::values(c);
    for (int i = 0; i < 7; ++i)
        if (key == test::names[i]) return *v[i];
    ADD_FAILURE() << "no key " << key;
    return 0;
}

struct CellRun {
    const paper::Row* row;
    const paper::Ball* ball;
    double angle;
    const paper::Cell* cell;
};

template <class F>
void for_each_cell(F f) {
    for (const auto& row : paper::table1)
        for (std::size_t ai = 0; ai < 3; ++ai)
            for (std::size_t bi = 0; bi < 3; ++bi)
                f(CellRun{&row, &paper::table1_balls[bi], paper::table1_angles[ai], &row.cells[ai][bi]});
}

Launch launch_of(const CellRun& c) { return Launch{c.ball->v0, c.angle, c.ball->k, 9.81}; }

std::string where(const CellRun& c) {
    return std::string(c.row->key) + " " + std::string(c.ball->name) + " " + std::to_string(int(c.angle));
}

// Every analytic cell to within one unit of its last printed digit (the paper truncates
// some values, e.g. tennis 45 deg x_a = 51.186 printed as 51.18, so half a unit is too
// tight; one unit is the requirement).
TEST(Table1, AllSixtyThreeAnalyticCells) {
    int n = 0;
    for_each_cell([&](const CellRun& c) {
        double printed = std::stod(std::string(c.cell->analytic));
        double unit = paper::last_digit_unit(c.cell->analytic);
        double ours = pick(solve_analytic(launch_of(c)), c.row->key);
        EXPECT_LE(std::fabs(ours - printed), unit * (1 + 1e-9)) << where(c) << ": ours " << ours << " printed " << printed;
        ++n;
    });
    EXPECT_EQ(n, 63);
}

// The numeric column: the cells where the printed value is within rounding (half a unit)
// of the exact solution, and how many are not. The notes (formulas.md, section 5) found 6
// such cells, mostly x_a; an exact solver that disagreed would change this count.
TEST(Table1, NumericColumnAgainstExactAndRk4) {
    int off = 0;
    for_each_cell([&](const CellRun& c) {
        double printed = std::stod(std::string(c.cell->numeric));
        double unit = paper::last_digit_unit(c.cell->numeric);
        double exact = pick(solve_exact(launch_of(c)), c.row->key);
        double rk4 = pick(solve_rk4(launch_of(c)), c.row->key);
        bool right = std::fabs(exact - printed) <= 0.5 * unit * (1 + 1e-9);
        if (!right) {
            ++off;
            return;
        }
        // rk4 at its default step reproduces the printed digits wherever the paper is right
        EXPECT_LE(std::fabs(rk4 - printed), 0.5 * unit * (1 + 1e-6)) << where(c) << ": rk4 " << rk4;
    });
    EXPECT_EQ(off, 6);
}

// The two single-number checks of section 4.
TEST(Table1, PaperChecks) {
    auto s = solve_analytic({80, 45, 0.022, 9.81});
    EXPECT_NEAR(s.max_height, 7.2, 0.05);  // "H = 7.2 m"
    EXPECT_NEAR(s.range, 12.5, 0.1);       // "L = 12.5 m" (12.57, truncated)
    auto p = solve_parabolic({80, 45, 0.022, 9.81});
    EXPECT_NEAR(p.max_height, 163.1, 0.05);
    EXPECT_NEAR(p.range, 652.4, 0.05);
    EXPECT_NEAR(p.flight_time, 11.533, 0.0005);
    auto t = solve_analytic({80, 45, 1e-13, 9.81});
    EXPECT_NEAR(t.max_height, 163.1, 0.05);
    EXPECT_NEAR(t.range, 652.4, 0.05);
    EXPECT_NEAR(t.flight_time, 11.533, 0.0005);
}

}  // namespace
