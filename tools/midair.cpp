// midair -- command-line tool: projectile flight under gravity and quadratic air drag.
//
// Subcommands: solve, compare, trajectory, paper (midair --help, midair SUB --help).
// Conventions: text for people, JSON/CSV for programs; all output is built first and
// printed only when the whole command succeeded, so an error never leaves partial output.
// Bad input: exit status 2 and one line on stderr naming the option, the value and the
// valid range (docs/errors.md).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "midair/midair.hpp"
#include "paper_table1.hpp"

namespace {

using json = nlohmann::ordered_json;

/// A usage error: reported as one line, exit status 2.
struct UsageError {
    std::string message;
};

double parse_number(const std::string& option, const std::string& text, const std::string& range) {
    double v = 0;
    const char* b = text.data();
    const char* e = b + text.size();
    auto [ptr, ec] = std::from_chars(b, e, v);
    if (text.empty() || ec != std::errc() || ptr != e)
        throw UsageError{fmt::format("{} = '{}': not a number; must be {}", option, text, range)};
    return v;
}

// ------------------------------------------------------------------ launch options
struct LaunchArgs {
    std::string v0, angle, k, vterm, ball, mass, diameter, cd, rho, g = "9.81";
    std::string model = "analytic", step = "0.001";
};

void add_launch_options(CLI::App* app, LaunchArgs& a, bool with_model) {
    app->add_option("--v0", a.v0, "launch speed V0, m/s (0 < V0 <= 1e6)")->required();
    app->add_option("--angle", a.angle, "launch angle theta0, degrees (0 < theta0 <= 90)")->required();
    app->add_option("--k", a.k, "drag constant k = 1/V_term^2, s^2/m^2 (k >= 0)");
    app->add_option("--vterm", a.vterm, "terminal speed V_term, m/s (> 0): k = 1/V_term^2");
    app->add_option("--ball", a.ball, "ball preset: baseball (k = 0.000625), tennis (0.002), shuttlecock (0.022)");
    app->add_option("--mass", a.mass, "mass m, kg (> 0), with --diameter and --cd");
    app->add_option("--diameter", a.diameter, "diameter d, m (> 0)");
    app->add_option("--cd", a.cd, "drag coefficient c_d (> 0)");
    app->add_option("--rho", a.rho, "air density rho, kg/m^3 (> 0, default 1.225): k = rho c_d (pi d^2/4) / (2 m g)");
    app->add_option("--g", a.g, "gravity g, m/s^2 (0 < g <= 1e4, default 9.81)");
    if (with_model) {
        app->add_option("--model", a.model, "analytic (default) | exact | rk4 | parabolic");
        app->add_option("--step", a.step, "time step of the rk4 model, s (0 < step <= 1, default 0.001)");
    }
}

struct ParsedLaunch {
    midair::Launch launch;
    std::string drag_option;  // which option gave k ("--k", "--vterm", "--ball", "--mass")
    std::string drag_note;    // for text output
    midair::Model model = midair::Model::analytic;
    midair::SolveOptions options;
};

std::string option_of(const std::string& parameter, const ParsedLaunch& p) {
    if (parameter == "k") return p.drag_option;
    return "--" + parameter;
}

ParsedLaunch parse_launch(const LaunchArgs& a, bool with_model) {
    ParsedLaunch p;
    const std::string any = "a finite number";
    p.launch.v0 = parse_number("--v0", a.v0, "a finite number in (0, 1e6] (m/s)");
    p.launch.angle_deg = parse_number("--angle", a.angle, "a number in (0, 90] (degrees)");
    p.launch.g = parse_number("--g", a.g, "a finite number in (0, 1e4] (m/s^2)");
    std::vector<std::string> given;
    if (!a.k.empty()) given.push_back("--k");
    if (!a.vterm.empty()) given.push_back("--vterm");
    if (!a.ball.empty()) given.push_back("--ball");
    bool physical = !a.mass.empty() || !a.diameter.empty() || !a.cd.empty();
    if (physical) given.push_back("--mass/--diameter/--cd");
    if (given.size() > 1)
        throw UsageError{fmt::format("{} and {}: give one drag specification, not two", given[0], given[1])};
    if (given.empty())
        throw UsageError{"missing drag: give one of --k K, --vterm VT, --ball NAME, or --mass M --diameter D --cd CD"};
    if (!a.rho.empty() && !physical)
        throw UsageError{fmt::format("--rho = {}: only used with --mass, --diameter and --cd", a.rho)};
    try {
        if (!a.k.empty()) {
            p.launch.k = parse_number("--k", a.k, "a finite number >= 0 (s^2/m^2)");
            p.drag_option = "--k";
        } else if (!a.vterm.empty()) {
            p.launch.k = midair::k_from_terminal_speed(parse_number("--vterm", a.vterm, "a finite number > 0 (m/s)"));
            p.drag_option = "--vterm";
            p.drag_note = fmt::format("from V_term = {} m/s", a.vterm);
        } else if (!a.ball.empty()) {
            auto b = midair::find_ball(a.ball);
            if (!b) throw UsageError{fmt::format("--ball = '{}': unknown ball; must be one of baseball, tennis, shuttlecock", a.ball)};
            p.launch.k = b->k;
            p.drag_option = "--ball";
            p.drag_note = fmt::format("{} preset", b->name);
        } else {
            for (auto [name, val] : {std::pair{"--mass", &a.mass}, {"--diameter", &a.diameter}, {"--cd", &a.cd}})
                if (val->empty()) throw UsageError{fmt::format("{} is missing: --mass, --diameter and --cd go together", name)};
            double rho = a.rho.empty() ? midair::standard_air_density : parse_number("--rho", a.rho, "a finite number > 0 (kg/m^3)");
            double m = parse_number("--mass", a.mass, "a finite number > 0 (kg)");
            double d = parse_number("--diameter", a.diameter, "a finite number > 0 (m)");
            double cd = parse_number("--cd", a.cd, "a finite number > 0");
            if (!(p.launch.g > 0 && std::isfinite(p.launch.g))) midair::validate(p.launch);  // names --g
            p.launch.k = midair::k_from_physical(m, d, cd, rho, p.launch.g);
            p.drag_option = "--mass";
            p.drag_note = fmt::format("from m = {} kg, d = {} m, c_d = {}, rho = {} kg/m^3", a.mass, a.diameter, a.cd, rho);
        }
        if (with_model) {
            auto m = midair::parse_model(a.model);
            if (!m) throw UsageError{fmt::format("--model = '{}': unknown model; must be one of analytic, exact, rk4, parabolic", a.model)};
            p.model = *m;
            p.options.rk4_step = parse_number("--step", a.step, "a number in (0, 1] (s)");
            if (!(p.options.rk4_step > 0 && p.options.rk4_step <= 1))
                throw UsageError{fmt::format("--step = {}: must be a number in (0, 1] (s)", a.step)};
        }
        midair::validate(p.launch);
    } catch (const midair::invalid_input& e) {
        throw UsageError{fmt::format("{} = {}: must be {}", option_of(e.parameter(), p), e.value(), e.valid_range())};
    }
    return p;
}

std::string format_choice(const std::string& option, const std::string& value, std::initializer_list<const char*> allowed) {
    for (const char* a : allowed)
        if (value == a) return value;
    std::string list;
    for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    throw UsageError{fmt::format("{} = '{}': must be one of {}", option, value, list)};
}

// ------------------------------------------------------------------ output helpers
struct Quantity {
    const char* key;
    const char* name;
    const char* symbol;
    const char* unit;
};
constexpr Quantity quantities[7] = {
    {"range", "range", "L", "m"},
    {"apex_x", "apex abscissa", "x_a", "m"},
    {"max_height", "maximum height", "H", "m"},
    {"flight_time", "flight time", "T", "s"},
    {"ascent_time", "ascent time", "t_a", "s"},
    {"impact_angle", "impact angle", "theta_d", "deg"},
    {"asymptote_x", "asymptote", "x_as", "m"},
};

std::optional<double> value_of(const midair::Characteristics& c, int i) {
    switch (i) {
        case 0: return c.range;
        case 1: return c.apex_x;
        case 2: return c.max_height;
        case 3: return c.flight_time;
        case 4: return c.ascent_time;
        case 5: return c.impact_angle;
        default: return c.asymptote_x;
    }
}

json input_json(const midair::Launch& l) {
    return json{{"v0", l.v0}, {"angle", l.angle_deg}, {"k", l.k}, {"g", l.g}};
}

json characteristics_json(const midair::Characteristics& c) {
    json j;
    j["model"] = std::string(midair::to_string(c.model));
    for (int i = 0; i < 7; ++i) {
        auto v = value_of(c, i);
        j[quantities[i].key] = v ? json(*v) : json(nullptr);
    }
    return j;
}

std::string input_line(const ParsedLaunch& p) {
    const auto& l = p.launch;
    std::string note = p.drag_note.empty() ? "" : " (" + p.drag_note + ")";
    return fmt::format("v0 = {} m/s, angle = {} deg, k = {:.6g} s^2/m^2{}, g = {} m/s^2", l.v0, l.angle_deg, l.k, note, l.g);
}

std::string model_description(midair::Model m) {
    switch (m) {
        case midair::Model::analytic: return "analytic: Chudinov's formulas (4)-(8)";
        case midair::Model::exact: return "exact: quadratures (3) of system (1)";
        case midair::Model::rk4: return "rk4: fixed-step Runge-Kutta on system (1)";
        case midair::Model::parabolic: return "parabolic: no drag, formulas (10)";
    }
    return "";
}

std::string fmt_num(double v) { return fmt::format("{:.7g}", v); }

// ------------------------------------------------------------------ subcommands
std::string run_solve(const ParsedLaunch& p, const std::string& format) {
    auto c = midair::solve(p.launch, p.model, p.options);
    if (format == "json") {
        json j = characteristics_json(c);
        j["input"] = input_json(p.launch);
        return j.dump(2) + "\n";
    }
    std::string out = fmt::format("model: {}\ninput: {}\n\n", model_description(p.model), input_line(p));
    for (int i = 0; i < 7; ++i) {
        auto v = value_of(c, i);
        out += fmt::format("  {:<16}{:<9}{:>14} {}\n", quantities[i].name, quantities[i].symbol,
                           v ? fmt_num(*v) : "none", v ? quantities[i].unit : "(no drag)");
    }
    return out;
}

std::string run_compare(const ParsedLaunch& p, const std::string& format) {
    auto a = midair::solve(p.launch, midair::Model::analytic);
    auto e = midair::solve(p.launch, midair::Model::exact);
    std::vector<std::optional<double>> err(7);
    for (int i = 0; i < 7; ++i) {
        auto va = value_of(a, i), ve = value_of(e, i);
        if (va && ve && *ve != 0) err[i] = 100 * (*va - *ve) / std::fabs(*ve);
        else if (va && ve && *va == *ve) err[i] = 0.0;
    }
    if (format == "json") {
        json j{{"input", input_json(p.launch)}, {"analytic", characteristics_json(a)}, {"exact", characteristics_json(e)}};
        json ej;
        for (int i = 0; i < 7; ++i) ej[quantities[i].key] = err[i] ? json(*err[i]) : json(nullptr);
        j["error_percent"] = ej;
        return j.dump(2) + "\n";
    }
    std::string out = fmt::format("input: {}\nerror = (analytic - exact) / |exact|\n\n", input_line(p));
    out += fmt::format("  {:<16}{:<9}{:<5}{:>14}{:>14}{:>11}\n", "quantity", "", "unit", "analytic", "exact", "error %");
    for (int i = 0; i < 7; ++i) {
        auto va = value_of(a, i), ve = value_of(e, i);
        out += fmt::format("  {:<16}{:<9}{:<5}{:>14}{:>14}{:>11}\n", quantities[i].name, quantities[i].symbol, quantities[i].unit,
                           va ? fmt_num(*va) : "none", ve ? fmt_num(*ve) : "none",
                           err[i] ? fmt::format("{:+.3f}", *err[i]) : "-");
    }
    return out;
}

std::string run_trajectory(const ParsedLaunch& p, const std::string& format, int points, const std::string& curve) {
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
    std::string formula;
    if (p.model == midair::Model::analytic) {
        midair::AnalyticLaunch al(p.launch);
        const auto& c = al.characteristics();
        bool by_x = curve == "x";
        columns = by_x ? std::vector<std::string>{"x", "y"} : std::vector<std::string>{"t", "y"};
        formula = by_x ? "y(x), formula (5)" : "y(t), formula (9)";
        double end = by_x ? c.range : c.flight_time;
        for (int i = 0; i < points; ++i) {
            double s = end * i / (points - 1);
            rows.push_back({s, by_x ? al.height_at_x(s) : al.height_at_t(s)});
        }
    } else {
        columns = {"t", "x", "y", "vx", "vy"};
        std::vector<midair::State> st;
        if (p.model == midair::Model::exact) {
            st = midair::ExactLaunch(p.launch).sample(points);
            formula = "exact: system (1) integrated by Dormand-Prince 5(4), tolerance 1e-12";
        } else if (p.model == midair::Model::rk4) {
            st = midair::sample_rk4(p.launch, points, p.options.rk4_step);
            formula = fmt::format("rk4: classical Runge-Kutta, step {} s", p.options.rk4_step);
        } else {
            auto c = midair::solve_parabolic(p.launch);
            double vx = c.apex_x / c.ascent_time, vy = c.ascent_time * p.launch.g;  // V0 cos, V0 sin
            for (int i = 0; i < points; ++i) {
                double t = c.flight_time * i / (points - 1);
                st.push_back({t, vx * t, vy * t - p.launch.g * t * t / 2, vx, vy - p.launch.g * t});
            }
            formula = "parabolic: no drag";
        }
        for (const auto& s : st) rows.push_back({s.t, s.x, s.y, s.vx, s.vy});
    }
    if (format == "json") {
        json j{{"model", std::string(midair::to_string(p.model))}, {"curve", formula}, {"input", input_json(p.launch)},
               {"columns", columns}, {"points", rows}};
        return j.dump() + "\n";
    }
    std::string out;
    for (std::size_t i = 0; i < columns.size(); ++i) out += (i ? "," : "") + columns[i];
    out += "\n";
    for (const auto& r : rows) {
        for (std::size_t i = 0; i < r.size(); ++i) out += fmt::format("{}{}", i ? "," : "", r[i]);
        out += "\n";
    }
    return out;
}

std::string run_paper(const std::string& format) {
    using namespace midair::paper;
    json cells = json::array();
    struct Line {
        std::string q, ball, pn, ex, pa, an, err;
        bool mark;
        double angle;
    };
    std::vector<std::vector<Line>> groups;
    int marked = 0;
    double worst_vs_printed = 0;
    for (std::size_t qi = 0; qi < table1.size(); ++qi) {
        const Row& row = table1[qi];
        int idx = 0;
        while (std::string_view(quantities[idx].key) != row.key) ++idx;
        std::vector<Line> group;
        for (std::size_t bi = 0; bi < 3; ++bi) {
            for (std::size_t ai = 0; ai < 3; ++ai) {
                const Ball& b = table1_balls[bi];
                midair::Launch l{b.v0, table1_angles[ai], b.k, 9.81};
                double an = *value_of(midair::solve_analytic(l), idx);
                double ex = *value_of(midair::solve_exact(l), idx);
                const Cell& cell = row.cells[ai][bi];
                double pn = std::stod(std::string(cell.numeric)), pa = std::stod(std::string(cell.analytic));
                double unit = last_digit_unit(cell.numeric);
                // beyond rounding: more than half a unit of the last printed digit away
                bool mark = std::fabs(pn - ex) > 0.5 * unit * (1 + 1e-9);
                marked += mark;
                worst_vs_printed = std::max(worst_vs_printed, std::fabs(an - pa) / last_digit_unit(cell.analytic));
                double err = 100 * (an - ex) / std::fabs(ex);
                int dec = 0;
                for (double u = unit; u < 0.99; u *= 10) ++dec;
                group.push_back(Line{std::string(row.symbol), std::string(b.name), std::string(cell.numeric), fmt::format("{:.{}f}", ex, dec + 2),
                                 std::string(cell.analytic), fmt::format("{:.{}f}", an, dec + 2), fmt::format("{:+.2f}", err), mark,
                                 table1_angles[ai]});
                cells.push_back(json{{"quantity", row.key}, {"unit", row.unit}, {"ball", b.name}, {"v0", b.v0}, {"k", b.k},
                                     {"angle", table1_angles[ai]}, {"paper_numeric", pn}, {"exact", ex},
                                     {"paper_analytic", pa}, {"analytic", an}, {"error_percent", err},
                                     {"paper_numeric_off", mark}});
            }
        }
        groups.push_back(group);
    }
    // the paper's two single-number checks (section 4)
    midair::Launch sh{80, 45, 0.022, 9.81};
    auto sa = midair::solve_analytic(sh);
    auto sp = midair::solve_parabolic(sh);
    midair::Launch tiny{80, 45, 1e-13, 9.81};
    auto ta = midair::solve_analytic(tiny);
    double dH = ta.max_height / sp.max_height - 1, dL = ta.range / sp.range - 1, dT = ta.flight_time / sp.flight_time - 1;

    if (format == "json") {
        json j{{"table1", cells},
               {"paper_numeric_off_count", marked},
               {"check_shuttlecock", {{"analytic", characteristics_json(sa)}, {"parabolic", characteristics_json(sp)},
                                      {"paper", {{"max_height", 7.2}, {"range", 12.5}, {"parabolic_max_height", 163.1},
                                                 {"parabolic_range", 652.4}, {"parabolic_flight_time", 11.533}}}}},
               {"check_k_1e-13", {{"analytic", characteristics_json(ta)},
                                  {"relative_difference_from_parabola", {{"max_height", dH}, {"range", dL}, {"flight_time", dT}}},
                                  {"paper", {{"max_height", 163.1}, {"range", 652.4}, {"flight_time", 11.533}}}}}};
        return j.dump(2) + "\n";
    }
    bool md = format == "markdown";
    std::string out;
    out += md ? "# " : "";
    out += "midair paper: Table 1 of P. Chudinov, \"Study of the projectile motion in midair using simple analytical formulas\"\n";
    out += md ? "\n" : "";
    out += "Balls (g = 9.81 m/s^2): baseball V0 = 55 m/s, k = 0.000625 s^2/m^2; shuttlecock V0 = 80 m/s, k = 0.022;\n"
           "tennis V0 = 70 m/s, k = 0.002. Columns: the paper's numeric value, midair's exact solution, the paper's\n"
           "analytic value, midair's evaluation of formulas (4)-(8), and the formulas' error against the exact solution.\n"
           "* marks a printed numeric value that differs from the exact solution beyond rounding.\n\n";
    if (md) {
        out += "| quantity | ball | θ0 | paper num. | exact | paper analytic | analytic | error % | |\n|---|---|---|---|---|---|---|---|---|\n";
    } else {
        out += fmt::format("{:<9}{:<13}{:>6}{:>12}{:>13}{:>12}{:>13}{:>10}\n", "quantity", "ball", "theta0", "paper num",
                           "exact", "paper anal", "analytic", "error %");
    }
    for (std::size_t gi = 0; gi < groups.size(); ++gi) {
        for (const auto& l : groups[gi]) {
            std::string q = fmt::format("{}, {}", l.q, table1[gi].unit);
            if (md)
                out += fmt::format("| {} | {} | {}° | {} | {} | {} | {} | {} | {} |\n", q, l.ball, l.angle, l.pn, l.ex, l.pa, l.an,
                                   l.err, l.mark ? "*" : "");
            else
                out += fmt::format("{:<9}{:<13}{:>6}{:>12}{:>13}{:>12}{:>13}{:>10} {}\n", q, l.ball, l.angle, l.pn, l.ex, l.pa,
                                   l.an, l.err, l.mark ? "*" : "");
        }
        if (!md) out += "\n";
    }
    out += fmt::format("{}{} of 63 printed numeric values differ from the exact solution beyond rounding (*).\n", md ? "\n" : "", marked);
    out += fmt::format("midair's analytic values match the paper's printed analytic values within {:.2f} unit of the last printed digit.\n\n",
                       worst_vs_printed);
    out += fmt::format("{}Check 1 (section 4): shuttlecock, V0 = 80 m/s, theta0 = 45 deg, k = 0.022 s^2/m^2\n", md ? "## " : "");
    out += fmt::format("  formulas (4), (6): H = {:.2f} m, L = {:.2f} m             (paper: H = 7.2 m, L = 12.5 m, truncated)\n", sa.max_height, sa.range);
    out += fmt::format("  without drag (10): H = {:.1f} m, L = {:.1f} m, T = {:.3f} s (paper: 163.1 m, 652.4 m, 11.533 s)\n\n",
                       sp.max_height, sp.range, sp.flight_time);
    out += fmt::format("{}Check 2 (section 4): the same launch with k = 1e-13 s^2/m^2\n", md ? "## " : "");
    out += fmt::format("  formulas (4), (6), (8): H = {:.1f} m, L = {:.1f} m, T = {:.3f} s (paper: 163.1 m, 652.4 m, 11.533 s)\n",
                       ta.max_height, ta.range, ta.flight_time);
    out += fmt::format("  relative difference from the parabola: H {:.2e}, L {:.2e}, T {:.2e}\n", dH, dL, dT);
    return out;
}

const char* solve_examples =
    "Examples:\n"
    "  midair solve --v0 55 --angle 45 --ball baseball\n"
    "  midair solve --v0 80 --angle 45 --k 0.022 --model exact --format json\n"
    "  midair solve --v0 30 --angle 30 --mass 0.057 --diameter 0.067 --cd 0.55\n"
    "  midair solve --v0 70 --angle 20 --vterm 22 --model rk4 --step 0.0005\n";

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"midair: projectile flight under gravity and quadratic air drag (R = m g k V^2),\n"
                 "after P. Chudinov's analytical formulas, with an exact solver to check them."};
    app.set_version_flag("--version", std::string("midair ") + midair::version);
    app.require_subcommand(1);
    app.footer("Examples:\n  midair paper\n  midair solve --v0 55 --angle 45 --ball baseball\n"
               "  midair compare --v0 80 --angle 45 --ball shuttlecock\n"
               "  midair trajectory --v0 70 --angle 45 --ball tennis --model exact --points 50\n"
               "Run 'midair SUBCOMMAND --help' for the options of each.");

    LaunchArgs la;
    std::string format_solve = "text", format_compare = "text", format_traj = "csv", format_paper = "text";
    std::string points = "101", curve = "x";

    auto* solve = app.add_subcommand("solve", "the seven characteristics of one launch with one model");
    add_launch_options(solve, la, true);
    solve->add_option("--format", format_solve, "text (default) | json");
    solve->footer(solve_examples);

    auto* compare = app.add_subcommand("compare", "analytic formulas against the exact solution, error of each characteristic in %");
    add_launch_options(compare, la, false);
    compare->add_option("--format", format_compare, "text (default) | json");
    compare->footer("Examples:\n  midair compare --v0 80 --angle 45 --ball shuttlecock\n"
                    "  midair compare --v0 55 --angle 20 --k 0.000625 --format json\n");

    auto* traj = app.add_subcommand("trajectory", "points of the trajectory: x,y (5) or t,y (9) for analytic; t,x,y,vx,vy otherwise");
    add_launch_options(traj, la, true);
    traj->add_option("--points", points, "number of points, 2..1000000 (default 101)");
    traj->add_option("--curve", curve, "analytic model only: x (default, y(x) by (5)) | t (y(t) by (9))");
    traj->add_option("--format", format_traj, "csv (default) | json");
    traj->footer("Examples:\n  midair trajectory --v0 55 --angle 45 --ball baseball            # x,y by formula (5)\n"
                 "  midair trajectory --v0 55 --angle 45 --ball baseball --curve t  # t,y by formula (9)\n"
                 "  midair trajectory --v0 80 --angle 45 --k 0.022 --model exact --points 200 --format json\n");

    auto* paper = app.add_subcommand("paper", "reproduce the paper's Table 1 and its single-number checks");
    paper->add_option("--format", format_paper, "text (default) | markdown | json");
    paper->footer("Examples:\n  midair paper\n  midair paper --format markdown > table1.md\n  midair paper --format json\n");

    std::string sub_name = "midair";
    auto is_subcommand = [&](const std::string& name) {
        for (auto* sc : app.get_subcommands({})) if (sc->check_name(name)) return true;
        return false;
    };
    if (argc > 1 && argv[1][0] != '-' && !is_subcommand(argv[1])) {
        std::fprintf(stderr, "midair: unknown subcommand '%s': must be one of solve, compare, trajectory, paper (see 'midair --help')\n", argv[1]);
        return 2;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::string where = "midair";
        for (auto* s : app.get_subcommands()) where += " " + s->get_name();
        std::string msg = e.what();
        for (auto& ch : msg)
            if (ch == '\n') ch = ' ';
        std::fprintf(stderr, "%s: %s (see '%s --help')\n", where.c_str(), msg.c_str(), where.c_str());
        return 2;
    }

    std::string out;
    try {
        if (solve->parsed()) {
            sub_name = "midair solve";
            format_choice("--format", format_solve, {"text", "json"});
            out = run_solve(parse_launch(la, true), format_solve);
        } else if (compare->parsed()) {
            sub_name = "midair compare";
            format_choice("--format", format_compare, {"text", "json"});
            out = run_compare(parse_launch(la, false), format_compare);
        } else if (traj->parsed()) {
            sub_name = "midair trajectory";
            format_choice("--format", format_traj, {"csv", "json"});
            format_choice("--curve", curve, {"x", "t"});
            auto p = parse_launch(la, true);
            double n = parse_number("--points", points, "an integer in [2, 1000000]");
            if (!(n >= 2 && n <= 1e6 && n == std::floor(n)))
                throw UsageError{fmt::format("--points = {}: must be an integer in [2, 1000000]", points)};
            if (curve != "x" && p.model != midair::Model::analytic)
                throw UsageError{fmt::format("--curve = {}: only for --model analytic; other models print t,x,y,vx,vy", curve)};
            out = run_trajectory(p, format_traj, static_cast<int>(n), curve);
        } else if (paper->parsed()) {
            sub_name = "midair paper";
            format_choice("--format", format_paper, {"text", "markdown", "json"});
            out = run_paper(format_paper);
        }
    } catch (const UsageError& e) {
        std::fprintf(stderr, "%s: %s\n", sub_name.c_str(), e.message.c_str());
        return 2;
    } catch (const midair::invalid_input& e) {
        std::fprintf(stderr, "%s: %s\n", sub_name.c_str(), e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: internal error: %s\n", sub_name.c_str(), e.what());
        return 1;
    }
    std::fwrite(out.data(), 1, out.size(), stdout);
    return 0;
}
