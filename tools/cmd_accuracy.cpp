// atlas: how good the approximations are, over the plane of inputs (midair/atlas.hpp).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "command.hpp"
#include "plot.hpp"

namespace midair::cli {
namespace {

/// The tolerances the atlas reports and draws as contour lines, relative.
constexpr double atlas_tolerances[] = {0.001, 0.01, 0.05, 0.10};

struct AtlasOptions {
    std::string model = "all", quantity = "worst", angles = "361", ps = "161";
    std::string angle_min = "0.1", angle_max = "89.9", p_min = "1e-4", p_max = "1e4";
    std::string format = "text", threads = "0";
    std::optional<std::string> figures;
};

/// "worst" or a characteristic's key: its index in AtlasModel::error.
std::size_t quantity_index(const std::string& q) {
    if (q == "worst") return atlas_worst;
    if (q == "worst6") return atlas_worst_six;
    for (std::size_t i = 0; i < characteristic_table.size(); ++i)
        if (q == characteristic_table[i].key) return i;
    std::string keys;
    for (const auto& c : characteristic_table) fmt::format_to(std::back_inserter(keys), "{}, ", c.key);
    throw UsageError{fmt::format("--quantity = '{}': must be one of {}worst, worst6", q, keys)};
}

std::string quantity_name(std::size_t q) {
    if (q == atlas_worst_six) return "the worst of L, x_a, H, T, t_a, theta_d (every approximation has them)";
    return q == atlas_worst ? std::string("the worst of the seven characteristics (of those the model has)")
                            : fmt::format("{} {}", characteristic_table[q].name, characteristic_table[q].symbol);
}

std::string pct(double v) { return std::isnan(v) ? "" : fmt::format("{:.6g}", 100 * v); }

json optional_number(std::optional<double> v) { return v ? json(*v) : json(nullptr); }

plot::Figure heat_map(const Atlas& a, const AtlasModel& m, std::size_t q) {
    const std::string model(to_string(m.model));
    plot::Figure fig;
    fig.name = fmt::format("atlas-{}-{}", model, q == atlas_worst ? "worst" : q == atlas_worst_six ? "worst6" : std::string(characteristic_table[q].key));
    fig.title = fmt::format("{}: |error| of {} against the exact solution, %", model, quantity_name(q));
    plot::Panel p;
    p.xlabel = "p = k V_0^2";
    p.ylabel = "θ_0, deg";
    p.zlabel = "|error|, %";
    p.surface = true;
    plot::Series s;
    s.title = "";  // the colours: no key entry
    // |error| in %, floored at 1e-4 % for the log colour scale; a blank line ends each scan line
    for (std::size_t j = 0; j < a.ps.size(); ++j) {
        for (std::size_t i = 0; i < a.angles.size(); ++i) {
            const double e = m.error[q][a.index(i, j)];
            s.rows.push_back({a.ps[j], a.angles[i], std::isnan(e) ? 1e3 : std::max(100 * std::fabs(e), 1e-4)});
        }
        s.rows.push_back({});
    }
    s.style = "pm3d";
    plot::Series c = s;
    c.style = "lines lw 1.5 lc rgb '#202020' nosurface";
    c.title = "|error| = 0.1, 1, 5, 10 %";
    plot::Series labels = c;  // each contour's level written on it
    labels.style = "labels font ',10' textcolor rgb 'black' nosurface";
    labels.title = "";
    p.series = {s, c, labels};
    p.extra =
        "set view map\nset logscale x\nset format x '10^{%L}'\nset logscale cb\nset cbrange [1e-3:30]\nset format cb '%g'\n"
        "set cblabel '|error|, %'\nset palette defined (0 '#f7fbff', 1 '#9ecae1', 2 '#4292c6', 3 '#fdae6b', 4 '#e6550d', 5 '#7f2704')\n"
        "set contour base\nset cntrparam levels discrete 0.1, 1, 5, 10\nset cntrlabel format '%g %%' onecolor start 25 interval 150\n"
        "set pm3d map interpolate 1,1\nset key top left opaque box\nunset grid\n";
    p.extra += fmt::format("set xrange [{:g}:{:g}]\nset yrange [{:g}:{:g}]\n", a.ps.front(), a.ps.back(), a.angles.front(), a.angles.back());
    // the paper's balls at the paper's speeds (section 4): p = 1.89, 9.8, 140.8
    int lbl = 1;
    for (auto [name, p_ball] : {std::pair{"baseball", 0.000625 * 55 * 55}, {"tennis", 0.002 * 70 * 70}, {"shuttlecock", 0.022 * 80 * 80}})
        for (double th : {20.0, 45.0, 70.0}) {
            p.extra += fmt::format("set label {} '' at {:g},{:g},1e3 point pt 7 ps 1 lc rgb 'black' front\n", lbl++, p_ball, th);
            if (th == 70.0) p.extra += fmt::format("set label {} '{}' at {:g},{:g},1e3 offset 0.6,0.8 front\n", lbl++, name, p_ball, th);
        }
    // the range of use the 2014 paper states: theta0 <= 70 deg, p <= 1.5 (and V0 <= 50 m/s)
    if (m.model == Model::chudinov2014)
        p.extra += fmt::format("set object 1 rect from {:g},{:g},1e3 to 1.5,70,1e3 front fs empty border lc rgb 'black' lw 2 dt 2\n"
                               "set label {} 'stated range of use' at 1.5,72,1e3 right front\n", a.ps.front(), a.angles.front(), lbl++);
    fig.panels = {p};
    return fig;
}

plot::Figure optimum_figure(const Atlas& a) {
    plot::Figure fig;
    fig.name = "atlas-optimal";
    fig.title = "The optimal angle and the maximum range against the exact solution";
    plot::Panel pa, pl;
    pa.title = "optimal angle: approximation - exact, deg";
    pa.xlabel = pl.xlabel = "p = k V_0^2";
    pa.ylabel = "Δθ_{opt}, deg";
    pl.title = "maximum range: error, %";
    pl.ylabel = "L_{max} error, %";
    pa.extra = pl.extra = "set logscale x\nset format x '10^{%L}'\nset key bottom left box opaque\n";
    for (const auto& m : a.models) {
        plot::Series sa, sl;
        sa.title = sl.title = std::string(to_string(m.model));
        sa.style = sl.style = m.model == Model::analytic ? "lines lw 2 lc rgb '#d01010'" : "lines lw 2 dt 2 lc rgb '#1a9a3a'";
        for (std::size_t j = 0; j < a.ps.size(); ++j) {
            sa.rows.push_back({a.ps[j], m.optimal_angle_error[j]});
            sl.rows.push_back({a.ps[j], 100 * m.max_range_error[j]});
        }
        pa.series.push_back(sa);
        pl.series.push_back(sl);
    }
    fig.panels = {pa, pl};
    return fig;
}

std::string run_atlas(const AtlasOptions& o, Context& ctx) {
    choice("--format", o.format, {"text", "csv", "json"});
    AtlasSpec spec;
    if (o.model == "all") spec.models = {Model::analytic, Model::chudinov2014};
    else {
        const Model m = model_of("--model", o.model);
        if (!is_approximation(m))
            throw UsageError{fmt::format("--model = '{}': must be an approximation (analytic, chudinov2014) or all", o.model)};
        spec.models = {m};
    }
    const std::size_t q = quantity_index(o.quantity);
    const auto na = parse_count(o.angles, 1, 3601, "angles"), np = parse_count(o.ps, 1, 1601, "ps");
    const double a0 = parse_quantity(o.angle_min, Dimension::angle, UnitSystem::si, "angle_min", "a number in (0, 90] (degrees)", Spelling::cli);
    const double a1 = parse_quantity(o.angle_max, Dimension::angle, UnitSystem::si, "angle_max", "a number in (0, 90] (degrees)", Spelling::cli);
    const double p0 = parse_number(o.p_min, "p_min", "a number in [1e-12, 1e8]"), p1 = parse_number(o.p_max, "p_max", "a number in [1e-12, 1e8]");
    if (!(a0 > 0 && a0 <= 90)) throw invalid_input("angle_min", o.angle_min, "a number in (0, 90] (degrees)");
    if (!(a1 >= a0 && a1 <= 90)) throw invalid_input("angle_max", o.angle_max, fmt::format("a number in [{}, 90] (degrees): at least --angle-min", o.angle_min));
    if (!(p0 >= 1e-12 && p0 <= 1e8)) throw invalid_input("p_min", o.p_min, "a number in [1e-12, 1e8]");
    if (!(p1 >= p0 && p1 <= 1e8)) throw invalid_input("p_max", o.p_max, fmt::format("a number in [{}, 1e8]: at least --p-min", o.p_min));
    spec.threads = unsigned(parse_count(o.threads, 0, 256, "threads"));
    for (long long i = 0; i < na; ++i) spec.angles.push_back(na == 1 ? a0 : a0 + (a1 - a0) * double(i) / double(na - 1));
    for (long long j = 0; j < np; ++j) spec.ps.push_back(np == 1 ? p0 : p0 * std::pow(p1 / p0, double(j) / double(np - 1)));
    if (o.figures) {
        if (o.figures->empty()) throw UsageError{"--figures = '': empty; must be a folder"};
        if (plot::find_gnuplot().empty()) throw Failure{plot::missing_gnuplot_message(), ""};
    }

    Atlas a;
    {
        std::optional<Progress> bar;
        a = accuracy_atlas(spec, [&](std::size_t done, std::size_t total) {
            if (!bar) bar.emplace(ctx, "atlas", total);
            bar->step(done);
        });
    }
    if (o.figures) {
        const std::string& dir = *o.figures;
        std::error_code ec;
        if (!std::filesystem::is_directory(dir, ec) && !std::filesystem::create_directory(dir, ec))
            throw UsageError{fmt::format("--figures = '{}': cannot create the folder: {}", dir, ec.message())};
        for (const auto& m : a.models) {
            if (m.error[q].empty()) continue;  // x_as of chudinov2014
            const auto fig = heat_map(a, m, q);
            if (std::string err = plot::render(fig, dir, {fig.name + ".png", fig.name + ".svg"}); !err.empty())
                throw Failure{fmt::format("--figures = '{}': {}", dir, err), ""};
        }
        const auto fig = optimum_figure(a);
        if (std::string err = plot::render(fig, dir, {fig.name + ".png", fig.name + ".svg"}); !err.empty())
            throw Failure{fmt::format("--figures = '{}': {}", dir, err), ""};
    }

    if (o.format == "csv") {
        std::string out = "model,angle,p";
        for (const auto& c : characteristic_table) out += fmt::format(",{}_error_percent", c.key);
        out += ",worst_error_percent,worst6_error_percent\n";
        for (const auto& m : a.models)
            for (std::size_t i = 0; i < a.angles.size(); ++i)
                for (std::size_t j = 0; j < a.ps.size(); ++j) {
                    out += fmt::format("{},{},{}", to_string(m.model), a.angles[i], a.ps[j]);
                    for (std::size_t c = 0; c <= atlas_worst_six; ++c) {
                        out += ',';
                        if (!m.error[c].empty()) out += pct(m.error[c][a.index(i, j)]);
                    }
                    out += "\n";
                }
        return out;
    }
    if (o.format == "json") {
        json models = json::array();
        for (const auto& m : a.models) {
            json jm{{"model", std::string(to_string(m.model))}};
            if (m.error[q].empty()) jm["error_percent"] = nullptr;
            else {
                json rows = json::array();
                for (std::size_t i = 0; i < a.angles.size(); ++i) {
                    json row = json::array();
                    for (std::size_t j = 0; j < a.ps.size(); ++j) {
                        const double e = m.error[q][a.index(i, j)];
                        row.push_back(std::isnan(e) ? json(nullptr) : json(100 * e));
                    }
                    rows.push_back(row);
                }
                jm["error_percent"] = rows;
                json within = json::object(), limit70 = json::object(), limit90 = json::object();
                for (double tol : atlas_tolerances) {
                    const std::string key = fmt::format("{:g}", 100 * tol);
                    within[key] = atlas_fraction_within(a, m, q, tol);
                    limit70[key] = optional_number(atlas_p_limit(a, m, q, tol, 0, 70));
                    limit90[key] = optional_number(atlas_p_limit(a, m, q, tol, 0, 90));
                }
                jm["fraction_within"] = within;
                jm["p_limit_angles_to_70"] = limit70;
                jm["p_limit_all_angles"] = limit90;
            }
            json opt = json::array();
            for (std::size_t j = 0; j < a.ps.size(); ++j)
                opt.push_back({{"p", a.ps[j]}, {"angle", m.optimum[j].angle}, {"max_range_g_over_v0sq", m.optimum[j].range * atlas_g / (atlas_v0 * atlas_v0)},
                               {"angle_error", m.optimal_angle_error[j]}, {"max_range_error_percent", 100 * m.max_range_error[j]}});
            jm["optimal"] = opt;
            models.push_back(jm);
        }
        json ex = json::array();
        for (std::size_t j = 0; j < a.ps.size(); ++j)
            ex.push_back({{"p", a.ps[j]}, {"angle", a.exact_optimum[j].angle}, {"max_range_g_over_v0sq", a.exact_optimum[j].range * atlas_g / (atlas_v0 * atlas_v0)}});
        json j{{"quantity", o.quantity}, {"angles", a.angles}, {"ps", a.ps}, {"models", models}, {"exact_optimal", ex}};
        return j.dump() + "\n";
    }
    std::string out = fmt::format(
        "midair atlas: relative error of the approximations against the exact solution\n"
        "{} x {} cells: theta0 {:g}..{:g} deg, p = k V0^2 {:g}..{:g} (logarithmic); quantity: {}\n\n",
        a.angles.size(), a.ps.size(), a.angles.front(), a.angles.back(), a.ps.front(), a.ps.back(), quantity_name(q));
    out += fmt::format("{:<14}{:>11}{:>11}{:>11}{:>11}{:>14}\n", "share of cells", "<= 0.1 %", "<= 1 %", "<= 5 %", "<= 10 %", "worst, %");
    for (const auto& m : a.models) {
        if (m.error[q].empty()) {
            out += fmt::format("{:<14}  (has no {})\n", to_string(m.model), characteristic_table[q].symbol);
            continue;
        }
        double worst = 0;
        for (double e : m.error[q]) worst = std::max(worst, std::fabs(e));
        out += fmt::format("{:<14}", to_string(m.model));
        for (double tol : atlas_tolerances) out += fmt::format("{:>10.1f}%", 100 * atlas_fraction_within(a, m, q, tol));
        out += fmt::format("{:>14.3g}\n", 100 * worst);
    }
    for (auto [lo, hi, what] : {std::tuple{0.0, 70.0, "theta0 <= 70 deg"}, {0.0, 90.0, "every theta0"}}) {
        out += fmt::format("\nthe largest p up to which {} stays within\n{:<14}{:>11}{:>11}{:>11}{:>11}\n", what, "", "0.1 %", "1 %", "5 %", "10 %");
        for (const auto& m : a.models) {
            if (m.error[q].empty()) continue;
            out += fmt::format("{:<14}", to_string(m.model));
            for (double tol : atlas_tolerances) {
                const auto l = atlas_p_limit(a, m, q, tol, lo, hi);
                out += fmt::format("{:>11}", l ? fmt::format("{:.3g}", *l) : "none");
            }
            out += "\n";
        }
    }
    out += fmt::format("\noptimal angle along p (approximation - exact), worst over the grid's p\n");
    for (const auto& m : a.models) {
        double wa = 0, wl = 0, wa1 = 0;
        for (std::size_t j = 0; j < a.ps.size(); ++j) {
            wa = std::max(wa, std::fabs(m.optimal_angle_error[j]));
            wl = std::max(wl, std::fabs(m.max_range_error[j]));
            if (a.ps[j] <= 1.5) wa1 = std::max(wa1, std::fabs(m.optimal_angle_error[j]));
        }
        out += fmt::format("{:<14}theta_opt {:.3g} deg (p <= 1.5: {:.3g} deg), L_max {:.3g} %\n", to_string(m.model), wa, wa1, 100 * wl);
    }
    return out;
}

}  // namespace

void add_accuracy_commands(CLI::App& app, Registry& r) {
    auto o = std::make_shared<AtlasOptions>();
    auto* sub = app.add_subcommand("atlas", "where the approximations are good: their error against the exact solution over (theta0, p = k V0^2)");
    sub->add_option("--model", o->model, "analytic | chudinov2014 | all (default)")->type_name("MODEL");
    sub->add_option("--quantity", o->quantity, "range | apex_x | max_height | flight_time | ascent_time | impact_angle | asymptote_x | worst (default: the largest |error| of the seven) | worst6 (of all but x_as)")
        ->type_name("Q");
    sub->add_option("--angles", o->angles, "number of angles, 1..3601 (default 361)")->type_name("N");
    sub->add_option("--ps", o->ps, "number of values of p, 1..1601 (default 161, logarithmic)")->type_name("N");
    sub->add_option("--angle-min", o->angle_min, "smallest angle, degrees (default 0.1)")->type_name("DEG");
    sub->add_option("--angle-max", o->angle_max, "largest angle, degrees (default 89.9)")->type_name("DEG");
    sub->add_option("--p-min", o->p_min, "smallest p = k V0^2 (default 1e-4)")->type_name("P");
    sub->add_option("--p-max", o->p_max, "largest p (default 1e4)")->type_name("P");
    sub->add_option("--threads", o->threads, "threads for the exact model, 0 = all (default)")->type_name("N");
    add_format_option(sub, o->format, {"text", "csv", "json"});
    add_text(sub, "--figures", o->figures, "DIR",
             "also write a heat map per model (atlas-MODEL-QUANTITY.png/.svg, contours at 0.1, 1, 5, 10 %) and atlas-optimal.png/.svg");
    sub->footer("Relative errors depend on theta0 and p only (lengths scale with V0^2/g), so the atlas covers every launch.\n"
                "Examples:\n  midair atlas\n  midair atlas --model analytic --quantity range --format json > atlas.json\n"
                "  midair atlas --figures docs/figures > /dev/null\n"
                "  midair atlas --model chudinov2014 --angle-max 70 --p-max 1.5 --angles 71 --ps 41\n");
    r.push_back({sub, [o](Context& ctx) {
                     ctx.out << run_atlas(*o, ctx);
                     return 0;
                 }});
}

}  // namespace midair::cli
