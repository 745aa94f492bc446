#include "midair/paper.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "midair/analytic.hpp"
#include "midair/exact.hpp"
#include "midair/parabolic.hpp"
#include "midair/rk4.hpp"

namespace midair::paper {

double last_digit_unit(std::string_view s) {
    auto dot = s.find('.');
    double u = 1;
    if (dot != std::string_view::npos)
        for (std::size_t i = dot + 1; i < s.size(); ++i) u /= 10;
    return u;
}

std::vector<Table1Cell> table1_comparison() {
    std::vector<Table1Cell> cells;
    for (const Row& row : table1) {
        std::size_t idx = 0;
        while (characteristic_table[idx].key != row.key) ++idx;
        for (std::size_t bi = 0; bi < 3; ++bi)
            for (std::size_t ai = 0; ai < 3; ++ai) {
                const Ball& b = table1_balls[bi];
                const Launch l{b.v0, table1_angles[ai], b.k, 9.81};
                const Cell& cell = row.cells[ai][bi];
                Table1Cell c{row.key, row.symbol, row.unit, b.name, b.v0, b.k, table1_angles[ai], cell.numeric, cell.analytic};
                c.analytic = *value(solve_analytic(l), idx);
                c.exact = *value(solve_exact(l), idx);
                const double unit = last_digit_unit(cell.numeric);
                // beyond rounding: more than half a unit of the last printed digit away
                // (1e-9: the printed decimal is itself rounded to a double)
                c.numeric_off = std::fabs(std::stod(std::string(cell.numeric)) - c.exact) > 0.5 * unit * (1 + 1e-9);
                c.error_percent = 100 * (c.analytic - c.exact) / std::fabs(c.exact);
                for (double u = unit; u < 0.99; u *= 10) ++c.decimals;
                cells.push_back(c);
            }
    }
    return cells;
}

double table1_worst_analytic_vs_printed(const std::vector<Table1Cell>& cells) {
    double worst = 0;
    for (const auto& c : cells)
        worst = std::max(worst, std::fabs(c.analytic - std::stod(std::string(c.printed_analytic))) / last_digit_unit(c.printed_analytic));
    return worst;
}

std::vector<Table2Comparison> table2_comparison() {
    std::vector<Table2Comparison> out;
    for (const auto& r : table2) {
        Table2Comparison c{r, optimal_angle({r.v0, 45, r.k, 9.81}, Model::exact), optimal_angle({r.v0, 45, r.k, 9.81}, Model::analytic)};
        c.angle_error_percent = 100 * (c.analytic.angle - c.exact.angle) / c.exact.angle;
        c.range_error_percent = 100 * (c.analytic.range - c.exact.range) / c.exact.range;
        out.push_back(c);
    }
    return out;
}

std::vector<TwoAnglesComparison> figure4_comparison() {
    std::vector<TwoAnglesComparison> out;
    for (const auto& r : figure4_angles)
        out.push_back({r, angles_for_range(figure4_range, {r.v0, 45, r.k, 9.81}, Model::analytic),
                       angles_for_range(figure4_range, {r.v0, 45, r.k, 9.81}, Model::exact)});
    return out;
}

std::vector<NomogramPoint> nomogram_points(Model m, const std::function<void(std::size_t, std::size_t)>& progress) {
    std::vector<NomogramPoint> pts;
    const std::size_t total = nomogram_multipliers.size() * nomogram_speeds.size();
    for (std::size_t li = 0; li < nomogram_multipliers.size(); ++li)
        for (double v : nomogram_speeds) {
            const double k = nomogram_multipliers[li] * nomogram_k0;
            pts.push_back({int(li), nomogram_multipliers[li], k, v, optimal_angle({v, 45, k, 9.81}, m)});
            if (progress) progress(pts.size(), total);
        }
    return pts;
}

SectionFourCheck check_shuttlecock() {
    const Launch l{80, 45, 0.022, 9.81};
    return {l, solve_analytic(l), solve_parabolic(l), 7.2, 12.5, 163.1, 652.4, 11.533};
}

SectionFourCheck check_tiny_k() {
    const Launch l{80, 45, 1e-13, 9.81};
    return {l, solve_analytic(l), solve_parabolic(l), 163.1, 652.4, 163.1, 652.4, 11.533};
}

// ---------------------------------------------------------------- figures
Curve trajectory_curve(const Launch& l, Model m, const SolveOptions& o, bool height_time, const std::string& title, int n) {
    Curve s{title, std::string(to_string(m)), {}};
    if (m == Model::analytic) {
        AnalyticLaunch a(l);
        const auto& c = a.characteristics();
        const double end = height_time ? c.flight_time : c.range;
        for (int i = 0; i < n; ++i) {
            const double v = end * i / (n - 1);
            s.rows.push_back({v, height_time ? a.height_at_t(v) : a.height_at_x(v)});
        }
        return s;
    }
    std::vector<State> pts = m == Model::exact ? ExactLaunch(l).sample(n) : m == Model::rk4 ? sample_rk4(l, n, o.rk4_step) : sample_parabolic(l, n);
    for (const auto& p : pts) s.rows.push_back({height_time ? p.t : p.x, p.y});
    return s;
}

Curve range_angle_curve(const Launch& l, Model m, const SolveOptions& o, double scale, const std::string& title) {
    Curve s{title, std::string(to_string(m)), {}};
    for (int i = 1; i <= 180; ++i) {
        Launch x = l;
        x.angle_deg = 0.5 * i;
        s.rows.push_back({x.angle_deg, scale * solve(x, m, o).range});
    }
    return s;
}

namespace {

constexpr Ball baseball = table1_balls[0], shuttlecock = table1_balls[1], tennis = table1_balls[2];

Panel trajectories_panel(const Ball& b, bool height_time) {
    Panel p;
    p.title = fmt::format("{}: V0 = {:g} m/s, k = {:g} s^2/m^2", b.name, b.v0, b.k);
    p.xlabel = height_time ? "time t, s" : "distance x, m";
    p.ylabel = "height y, m";
    for (double a : table1_angles) {
        const Launch l{b.v0, a, b.k, 9.81};
        p.curves.push_back(trajectory_curve(l, Model::exact, {}, height_time, fmt::format("{:g}° exact (numerical)", a)));
        p.curves.push_back(trajectory_curve(l, Model::analytic, {}, height_time, fmt::format("{:g}° formulas ({})", a, height_time ? 9 : 5)));
    }
    return p;
}

}  // namespace

std::vector<Figure> figures() {
    std::vector<Figure> figs;
    figs.push_back({"fig2", "Figure 2. Trajectories y(x), exact (black) and formulas (4)-(8) (red dots), θ0 = 20°, 45°, 70°",
                    {trajectories_panel(baseball, false), trajectories_panel(tennis, false)}});
    figs.push_back({"fig3", "Figure 3. Shuttlecock trajectories y(x), exact (black) and formulas (red dots)", {trajectories_panel(shuttlecock, false)}});
    {
        Panel p;
        p.xlabel = "launch angle θ0, degrees";
        p.ylabel = "range L, m";
        p.curves.push_back(range_angle_curve({baseball.v0, 45, baseball.k, 9.81}, Model::analytic, {}, 1, "baseball, V0 = 55 m/s"));
        p.curves.back().role = "baseball";
        p.curves.push_back(range_angle_curve({tennis.v0, 45, tennis.k, 9.81}, Model::analytic, {}, 1, "tennis, V0 = 70 m/s"));
        p.curves.back().role = "tennis";
        p.curves.push_back(range_angle_curve({shuttlecock.v0, 45, shuttlecock.k, 9.81}, Model::analytic, {}, 10, "shuttlecock ×10, V0 = 80 m/s"));
        p.curves.back().role = "shuttlecock";
        Curve marks{"two angles for L = 60 m", "marks", {}};
        for (const auto& c : figure4_comparison()) {
            marks.rows.push_back({c.analytic.low, figure4_range});
            marks.rows.push_back({c.analytic.high, figure4_range});
        }
        p.curves.push_back(marks);
        p.hline = figure4_range;
        figs.push_back({"fig4", "Figure 4. Range L(θ0) by formulas (4)-(6)", {p}});
    }
    {
        Panel p;
        p.surface = true;
        p.xlabel = "θ0, degrees";
        p.ylabel = "k, s^2/m^2";
        p.zlabel = "L, m";
        Curve surf{"L(θ0, k), V0 = 50 m/s", "surface", {}};
        for (int i = 0; i <= 44; ++i) {
            for (int j = 0; j <= 40; ++j) {
                const double a = 1 + 2.0 * i, k = 0.002 * j / 40;
                surf.rows.push_back({a, k, solve_analytic({50, a, k, 9.81}).range});
            }
            surf.rows.push_back({});  // blank line between scan lines
        }
        p.curves.push_back(surf);
        Curve plane{"plane L = 130 m", "plane", {}};
        for (int i = 0; i <= 8; ++i) {
            for (int j = 0; j <= 8; ++j) plane.rows.push_back({1 + 11.0 * i, 0.002 * j / 8, 130});
            plane.rows.push_back({});
        }
        p.curves.push_back(plane);
        Curve cut{"intersection", "intersection", {}};
        for (int i = 0; i <= 88; ++i) {
            const double a = 1 + i;
            if (auto k = drag_for_range(130, {50, a, 0, 9.81}, Model::analytic)) cut.rows.push_back({a, *k, 130});
        }
        p.curves.push_back(cut);
        figs.push_back({"fig5", "Figure 5. Surface L(θ0, k) at V0 = 50 m/s and the plane L = 130 m", {p}});
    }
    {
        Panel p;
        const Launch l{shuttlecock.v0, 45, shuttlecock.k, 9.81};
        p.xlabel = "distance x, m";
        p.ylabel = "height y, m";
        p.curves.push_back(trajectory_curve(l, Model::exact, {}, false, "exact (numerical)"));
        p.curves.push_back(trajectory_curve(l, Model::analytic, {}, false, "formulas (5)"));
        const double xas = *solve_analytic(l).asymptote_x;
        p.vlines.push_back({xas, fmt::format("x_{{as}} = {:.2f} m (7)", xas)});
        figs.push_back({"fig6", "Figure 6. Shuttlecock at 45° and its vertical asymptote", {p}});
    }
    {
        Panel p;
        p.xlabel = "maximum range L_{max}, m";
        p.ylabel = "optimal angle θ0^{opt}, degrees";
        const auto pts = nomogram_points(Model::analytic);
        for (std::size_t li = 0; li < nomogram_multipliers.size(); ++li) {
            Curve s{fmt::format("{}: k = {:g} k0", li, nomogram_multipliers[li]), "line", {}};
            for (const auto& pt : pts)
                if (pt.line == int(li)) s.rows.push_back({pt.optimum.range, pt.optimum.angle});
            p.curves.push_back(s);
        }
        const auto a = optimal_angle({nomogram_point_a.v0, 45, nomogram_point_a.k, 9.81}, Model::analytic);
        p.curves.push_back({fmt::format("A: V0 = 55 m/s, k = 0.0015 ({:.1f} m, {:.1f}°)", a.range, a.angle), "point", {{a.range, a.angle}}});
        figs.push_back({"fig7", "Figure 7. Nomogram (L_{max}, θ0^{opt}), k0 = 0.000625 s^2/m^2, V0 = 10, 20, ..., 80 m/s", {p}});
    }
    figs.push_back({"fig8", "Figure 8. Height y(t), exact (black) and formula (9) (red dots), θ0 = 20°, 45°, 70°",
                    {trajectories_panel(tennis, true), trajectories_panel(baseball, true)}});
    return figs;
}

}  // namespace midair::paper
