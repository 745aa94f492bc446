#include "figures.hpp"

#include <fmt/format.h>

#include <cmath>

namespace midair::figures {

plot::Series trajectory(const Launch& l, Model m, const SolveOptions& o, bool height_time, const std::string& title, int n) {
    plot::Series s{title, plot::model_style(std::string(to_string(m))), {}};
    if (m == Model::analytic) {
        AnalyticLaunch a(l);
        const auto& c = a.characteristics();
        double end = height_time ? c.flight_time : c.range;
        for (int i = 0; i < n; ++i) {
            double v = end * i / (n - 1);
            s.rows.push_back({v, height_time ? a.height_at_t(v) : a.height_at_x(v)});
        }
        return s;
    }
    std::vector<State> pts;
    if (m == Model::exact) {
        pts = ExactLaunch(l).sample(n);
    } else if (m == Model::rk4) {
        pts = sample_rk4(l, n, o.rk4_step);
    } else {
        auto c = solve_parabolic(l);
        double vx = c.apex_x / c.ascent_time, vy = c.ascent_time * l.g;
        for (int i = 0; i < n; ++i) {
            double t = c.flight_time * i / (n - 1);
            pts.push_back({t, vx * t, l.height + vy * t - l.g * t * t / 2, vx, vy - l.g * t});
        }
    }
    for (const auto& p : pts) s.rows.push_back({height_time ? p.t : p.x, p.y});
    return s;
}

plot::Series range_angle(const Launch& l, Model m, const SolveOptions& o, double scale, const std::string& title) {
    plot::Series s{title, plot::model_style(std::string(to_string(m))), {}};
    for (int i = 1; i <= 180; ++i) {
        Launch x = l;
        x.angle_deg = 0.5 * i;
        s.rows.push_back({x.angle_deg, scale * solve(x, m, o).range});
    }
    return s;
}

namespace {

struct Ball {
    const char* name;
    double v0, k;
};
constexpr Ball baseball{"baseball", 55, 0.000625}, tennis{"tennis", 70, 0.002}, shuttlecock{"shuttlecock", 80, 0.022};
constexpr double angles[3] = {20, 45, 70};

plot::Panel trajectories_panel(const Ball& b, bool height_time) {
    plot::Panel p;
    p.title = fmt::format("{}: V0 = {:g} m/s, k = {:g} s^2/m^2", b.name, b.v0, b.k);
    p.xlabel = height_time ? "time t, s" : "distance x, m";
    p.ylabel = "height y, m";
    for (double a : angles) {
        Launch l{b.v0, a, b.k, 9.81};
        p.series.push_back(trajectory(l, Model::exact, {}, height_time, fmt::format("{:g}° exact (numerical)", a)));
        p.series.push_back(trajectory(l, Model::analytic, {}, height_time, fmt::format("{:g}° formulas ({})", a, height_time ? 9 : 5)));
    }
    // headroom above the curves for the key
    p.extra = "set yrange [0:*]\nset offsets 0, 0, graph 0.45, 0\nset key top right font ',11' samplen 2 spacing 0.9\n";
    return p;
}

}  // namespace

std::vector<plot::Figure> paper_figures() {
    std::vector<plot::Figure> figs;
    figs.push_back({"fig2", "Figure 2. Trajectories y(x), exact (black) and formulas (4)-(8) (red dots), θ0 = 20°, 45°, 70°",
                    {trajectories_panel(baseball, false), trajectories_panel(tennis, false)}});
    figs.push_back({"fig3", "Figure 3. Shuttlecock trajectories y(x), exact (black) and formulas (red dots)",
                    {trajectories_panel(shuttlecock, false)}});
    {
        plot::Panel p;
        p.xlabel = "launch angle θ0, degrees";
        p.ylabel = "range L, m";
        p.series.push_back(range_angle({baseball.v0, 45, baseball.k, 9.81}, Model::analytic, {}, 1, "baseball, V0 = 55 m/s"));
        p.series.back().style = "lines lw 2.5 lc rgb 'black'";
        p.series.push_back(range_angle({tennis.v0, 45, tennis.k, 9.81}, Model::analytic, {}, 1, "tennis, V0 = 70 m/s"));
        p.series.back().style = "lines lw 2.5 lc rgb '#1a9a3a'";
        p.series.push_back(range_angle({shuttlecock.v0, 45, shuttlecock.k, 9.81}, Model::analytic, {}, 10, "shuttlecock ×10, V0 = 80 m/s"));
        p.series.back().style = "lines lw 2.5 lc rgb '#d01010'";
        plot::Series marks{"two angles for L = 60 m", "points pt 7 ps 1.5 lc rgb '#1f5fbf'", {}};
        for (const Ball* b : {&tennis, &baseball}) {
            auto a = angles_for_range(60, {b->v0, 45, b->k, 9.81}, Model::analytic);
            marks.rows.push_back({a.low, 60});
            marks.rows.push_back({a.high, 60});
        }
        p.series.push_back(marks);
        p.hline = 60;
        p.extra = "set xrange [0:90]\nset yrange [0:*]\n";
        figs.push_back({"fig4", "Figure 4. Range L(θ0) by formulas (4)-(6)", {p}});
    }
    {
        plot::Panel p;
        p.surface = true;
        p.xlabel = "θ0, degrees";
        p.ylabel = "k, s^2/m^2";
        p.zlabel = "L, m";
        plot::Series surf{"L(θ0, k), V0 = 50 m/s", "pm3d", {}};
        for (int i = 0; i <= 44; ++i) {
            for (int j = 0; j <= 40; ++j) {
                double a = 1 + 2.0 * i, k = 0.002 * j / 40;
                surf.rows.push_back({a, k, solve_analytic({50, a, k, 9.81}).range});
            }
            surf.rows.push_back({});  // blank line between scan lines
        }
        p.series.push_back(surf);
        plot::Series plane{"plane L = 130 m", "lines lc rgb '#1f5fbf'", {}};
        for (int i = 0; i <= 8; ++i) {
            for (int j = 0; j <= 8; ++j) plane.rows.push_back({1 + 11.0 * i, 0.002 * j / 8, 130});
            plane.rows.push_back({});
        }
        p.series.push_back(plane);
        plot::Series cut{"intersection", "lines lw 4 lc rgb 'black'", {}};
        for (int i = 0; i <= 88; ++i) {
            double a = 1 + i;
            if (auto k = drag_for_range(130, {50, a, 0, 9.81}, Model::analytic)) cut.rows.push_back({a, *k, 130});
        }
        p.series.push_back(cut);
        p.extra = "set view 60, 30\nset pm3d depthorder\nset palette rgb 33,13,10\nunset colorbox\nset ticslevel 0\n";
        figs.push_back({"fig5", "Figure 5. Surface L(θ0, k) at V0 = 50 m/s and the plane L = 130 m", {p}});
    }
    {
        plot::Panel p;
        Launch l{shuttlecock.v0, 45, shuttlecock.k, 9.81};
        p.xlabel = "distance x, m";
        p.ylabel = "height y, m";
        p.series.push_back(trajectory(l, Model::exact, {}, false, "exact (numerical)"));
        p.series.push_back(trajectory(l, Model::analytic, {}, false, "formulas (5)"));
        double xas = *solve_analytic(l).asymptote_x;
        p.vlines.push_back({xas, fmt::format("x_{{as}} = {:.2f} m (7)", xas)});
        p.extra = "set yrange [0:*]\nset xrange [0:*]\nset key top left\n";
        figs.push_back({"fig6", "Figure 6. Shuttlecock at 45° and its vertical asymptote", {p}});
    }
    {
        plot::Panel p;
        p.xlabel = "maximum range L_{max}, m";
        p.ylabel = "optimal angle θ0^{opt}, degrees";
        const double mult[7] = {1, 1.5, 2, 3, 4, 6, 10};
        for (int li = 0; li < 7; ++li) {
            plot::Series s{fmt::format("{}: k = {:g} k0", li, mult[li]), "linespoints pt 7 ps 0.8 lw 1.5", {}};
            for (int v = 10; v <= 80; v += 10) {
                auto o = optimal_angle({double(v), 45, mult[li] * 0.000625, 9.81}, Model::analytic);
                s.rows.push_back({o.range, o.angle});
            }
            p.series.push_back(s);
        }
        auto a = optimal_angle({55, 45, 0.0015, 9.81}, Model::analytic);
        p.series.push_back({fmt::format("A: V0 = 55 m/s, k = 0.0015 ({:.1f} m, {:.1f}°)", a.range, a.angle),
                            "points pt 5 ps 2 lc rgb 'black'", {{a.range, a.angle}}});
        p.extra = "set key outside right top font ',11'\n";
        figs.push_back({"fig7", "Figure 7. Nomogram (L_{max}, θ0^{opt}), k0 = 0.000625 s^2/m^2, V0 = 10, 20, ..., 80 m/s", {p}});
    }
    figs.push_back({"fig8", "Figure 8. Height y(t), exact (black) and formula (9) (red dots), θ0 = 20°, 45°, 70°",
                    {trajectories_panel(tennis, true), trajectories_panel(baseball, true)}});
    return figs;
}

}  // namespace midair::figures
