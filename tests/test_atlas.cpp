// The accuracy atlas (midair/atlas.hpp): its cells are solve(approximation) against
// solve(exact) at any launch of the same (theta0, p), it reproduces the table of
// docs/accuracy.md, and its region summaries are what they say.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "midair/atlas.hpp"
#include "midair/characteristics.hpp"
#include "midair/error.hpp"
#include "midair/launch.hpp"

namespace {

using namespace midair;

// the 9 x 5 grid of docs/accuracy.md, section 2
const std::vector<double> doc_angles{5, 15, 25, 35, 45, 55, 65, 75, 85}, doc_ps{0.01, 0.1, 1, 10, 100};

Atlas doc_atlas() {
    AtlasSpec s;
    s.angles = doc_angles;
    s.ps = doc_ps;
    s.models = {Model::analytic};
    return accuracy_atlas(s);
}

// Scale invariance: the atlas evaluates V0 = 10 m/s, g = 9.81; a launch at V0 = 50 m/s,
// g = 1.62 with the same theta0 and p has the same relative errors up to the rounding of
// the two evaluations (each within ~10 eps of its model; the error, a difference of two
// nearly equal numbers, keeps ~1e-14 absolute): 1e-12 absolute on the relative error.
TEST(Atlas, CellsAreTheModelsAtAnyScale) {
    const Atlas a = doc_atlas();
    const AtlasModel& m = a.models.at(0);
    for (std::size_t i = 0; i < a.angles.size(); ++i)
        for (std::size_t j = 0; j < a.ps.size(); ++j) {
            const Launch l{50, a.angles[i], a.ps[j] / 2500, 1.62};
            const auto an = solve(l, Model::analytic), ex = solve(l, Model::exact);
            double worst = 0;
            for (std::size_t q = 0; q < 7; ++q) {
                const double e = (*value(an, q) - *value(ex, q)) / std::fabs(*value(ex, q));
                EXPECT_NEAR(m.error[q][a.index(i, j)], e, 1e-12) << a.angles[i] << " " << a.ps[j] << " " << q;
                worst = std::max(worst, std::fabs(e));
            }
            EXPECT_NEAR(m.error[atlas_worst][a.index(i, j)], worst, 1e-12);
        }
}

// docs/accuracy.md prints "error of L / worst |error|" in % with two decimals: the atlas
// must round to the same numbers (within half a unit of the last digit).
TEST(Atlas, ReproducesTheTableOfAccuracyMd) {
    std::ifstream in(std::string(MIDAIR_TEST_DATA) + "/../../docs/accuracy.md");
    ASSERT_TRUE(in) << "docs/accuracy.md";
    const Atlas a = doc_atlas();
    const AtlasModel& m = a.models.at(0);
    std::string line;
    int rows = 0;
    while (std::getline(in, line)) {
        // "| 5° | -0.00 / 0.84 | +0.00 / 1.46 | ..."
        double angle = 0;
        if (std::sscanf(line.c_str(), "| %lf° |", &angle) != 1) continue;
        std::size_t i = 0;
        while (i < a.angles.size() && a.angles[i] != angle) ++i;
        ASSERT_LT(i, a.angles.size()) << line;
        std::stringstream cells(line.substr(line.find('|', 1) + 1));
        std::string cell;
        for (std::size_t j = 0; j < a.ps.size() && std::getline(cells, cell, '|'); ++j) {
            double L = 0, worst = 0;
            ASSERT_EQ(std::sscanf(cell.c_str(), " %lf / %lf", &L, &worst), 2) << cell;
            EXPECT_NEAR(100 * m.error[0][a.index(i, j)], L, 0.005 + 1e-9) << line;
            EXPECT_NEAR(100 * m.error[atlas_worst][a.index(i, j)], worst, 0.005 + 1e-9) << line;
        }
        ++rows;
    }
    EXPECT_EQ(rows, 9);
}

TEST(Atlas, RegionSummaries) {
    AtlasSpec s;
    s.angles = {10, 30, 50, 70, 89};
    s.ps = {1e-3, 1e-2, 0.1, 1, 10, 100};
    const Atlas a = accuracy_atlas(s);
    ASSERT_EQ(a.models.size(), 2u);
    for (const auto& m : a.models)
        for (std::size_t q : {std::size_t(0), atlas_worst, atlas_worst_six}) {
            std::optional<double> prev;
            for (double tol : {0.001, 0.01, 0.05, 0.1}) {
                const auto lim = atlas_p_limit(a, m, q, tol, 0, 70);
                // every cell with p <= the limit and theta0 <= 70 is within; the next p is not
                std::size_t j = 0;
                for (; j < a.ps.size() && lim && a.ps[j] <= *lim; ++j)
                    for (std::size_t i = 0; i < 4; ++i) EXPECT_LE(std::fabs(m.error[q][a.index(i, j)]), tol);
                if (j < a.ps.size()) {
                    bool out = false;
                    for (std::size_t i = 0; i < 4; ++i) out = out || std::fabs(m.error[q][a.index(i, j)]) > tol;
                    EXPECT_TRUE(out) << tol;
                }
                if (prev && lim) {
                    EXPECT_GE(*lim, *prev);  // a looser tolerance reaches at least as far
                }
                if (lim) prev = lim;
                const double f = atlas_fraction_within(a, m, q, tol);
                EXPECT_GE(f, 0);
                EXPECT_LE(f, 1);
            }
        }
    // chudinov2014 has no asymptote: its x_as row is empty, the worst of seven is of six
    const AtlasModel& c = a.models[1];
    EXPECT_EQ(c.model, Model::chudinov2014);
    EXPECT_TRUE(c.error[6].empty());
    EXPECT_EQ(c.error[atlas_worst], c.error[atlas_worst_six]);
    // the optimum along p against optimal_angle of the exact model at another scale
    for (std::size_t j = 0; j < a.ps.size(); ++j) {
        const auto e = optimal_angle(Launch{30, 45, a.ps[j] / 900, 9.81}, Model::exact);
        EXPECT_NEAR(a.exact_optimum[j].angle, e.angle, 1e-8);
    }
}

TEST(Atlas, RefusesWhatItCannotMap) {
    AtlasSpec s;
    s.models = {Model::exact};
    EXPECT_THROW(accuracy_atlas(s), invalid_input);
    s.models = {Model::analytic};
    s.angles = {0};
    EXPECT_THROW(accuracy_atlas(s), invalid_input);
    s.angles = {45};
    s.ps = {-1};
    EXPECT_THROW(accuracy_atlas(s), invalid_input);
    s.ps = {1e9};
    EXPECT_THROW(accuracy_atlas(s), invalid_input);
}

}  // namespace
