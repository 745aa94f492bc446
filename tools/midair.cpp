// midair -- command-line tool: projectile flight under gravity and quadratic air drag.
//
// Subcommands: solve, compare, trajectory, paper (midair --help, midair SUB --help).
// Conventions: text for people, JSON/CSV for programs; all output is built first and
// printed only when the whole command succeeded, so an error never leaves partial output.
// Bad input: exit status 2 and one line on stderr naming the option, the value and the
// valid range (docs/errors.md).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "midair/midair.hpp"
#include "figures.hpp"
#include "paper_table1.hpp"
#include "plot.hpp"

namespace {

using json = nlohmann::ordered_json;

/// The options that gave the launch height of this run (for errors found by a model).
std::string height_option_given = "--height";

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


/// Units accepted as a suffix of a value (--v0 90mph, --diameter 2.9in, --temperature 86F);
/// a value without a suffix is in SI (degrees Celsius for temperature). Each entry: the
/// suffix, the factor to SI and, for temperatures, the offset (SI = factor * value + offset).
struct Unit {
    const char* name;
    double factor, offset;
};
const std::vector<Unit>& units_of(const std::string& dimension) {
    static const std::vector<Unit> speed{{"m/s", 1, 0}, {"km/h", 1 / 3.6, 0}, {"mph", 0.44704, 0}, {"ft/s", 0.3048, 0}, {"kn", 1852.0 / 3600, 0}};
    static const std::vector<Unit> length{{"m", 1, 0}, {"km", 1000, 0}, {"cm", 0.01, 0}, {"mm", 0.001, 0}, {"ft", 0.3048, 0}, {"in", 0.0254, 0}, {"yd", 0.9144, 0}};
    static const std::vector<Unit> mass{{"kg", 1, 0}, {"g", 0.001, 0}, {"oz", 0.028349523125, 0}, {"lb", 0.45359237, 0}};
    static const std::vector<Unit> temperature{{"C", 1, 0}, {"F", 5.0 / 9, -32 * 5.0 / 9}, {"K", 1, -273.15}};
    static const std::vector<Unit> pressure{{"Pa", 1, 0}, {"hPa", 100, 0}, {"kPa", 1000, 0}, {"inHg", 3386.389, 0}, {"mmHg", 133.322387415, 0}};
    static const std::vector<Unit> none;
    if (dimension == "speed") return speed;
    if (dimension == "length") return length;
    if (dimension == "mass") return mass;
    if (dimension == "temperature") return temperature;
    if (dimension == "pressure") return pressure;
    return none;
}

/// The unit system of a run (--units): si (default) or imperial. With imperial, a value
/// given without a suffix is read in the imperial unit of its dimension (mph, ft, oz, F,
/// inHg), and lengths and speeds are printed in ft and mph (velocity components of a
/// trajectory in ft/s). Times stay in s, angles in degrees, and the model constants k
/// (s^2/m^2) and g (m/s^2) in SI: they are the paper's parameters.
struct UnitSystem {
    bool imperial = false;
    double len(double m) const { return imperial ? m / 0.3048 : m; }
    double spd(double v) const { return imperial ? v / 0.44704 : v; }
    double vel(double v) const { return imperial ? v / 0.3048 : v; }
    const char* L() const { return imperial ? "ft" : "m"; }
    const char* S() const { return imperial ? "mph" : "m/s"; }
    const char* V() const { return imperial ? "ft/s" : "m/s"; }
    /// the unit a value without a suffix is in
    const char* default_unit(const std::string& dimension) const {
        if (!imperial) return nullptr;
        if (dimension == "speed") return "mph";
        if (dimension == "length") return "ft";
        if (dimension == "mass") return "oz";
        if (dimension == "temperature") return "F";
        if (dimension == "pressure") return "inHg";
        return nullptr;
    }
};
UnitSystem units;

/// A number with an optional unit suffix of the given dimension, converted to SI.
double parse_quantity(const std::string& option, const std::string& text, const std::string& range, const std::string& dimension) {
    double v = 0;
    const char* b = text.data();
    const char* e = b + text.size();
    auto [ptr, ec] = std::from_chars(b, e, v);
    if (text.empty() || ec != std::errc() || ptr == b)
        throw UsageError{fmt::format("{} = '{}': not a number; must be {}", option, text, range)};
    std::string suffix(ptr, e);
    while (!suffix.empty() && suffix.front() == ' ') suffix.erase(suffix.begin());
    if (suffix.empty()) {
        if (const char* d = units.default_unit(dimension)) suffix = d;
        else return v;
    }
    std::string list;
    for (const auto& u : units_of(dimension)) {
        if (suffix == u.name) return u.factor * v + u.offset;
        list += (list.empty() ? "" : ", ") + std::string(u.name);
    }
    if (list.empty()) throw UsageError{fmt::format("{} = '{}': not a number; must be {}", option, text, range)};
    throw UsageError{fmt::format("{} = '{}': unknown unit '{}'; use one of {} (or none: SI); must be {}", option, text, suffix, list, range)};
}

/// --range: a finite number > 0 (m).
double parse_range(const std::string& text) {
    double r = parse_quantity("--range", text, "a finite number > 0 (m)", "length");
    if (!(r > 0 && std::isfinite(r))) throw UsageError{fmt::format("--range = {}: must be a finite number > 0 (m)", text)};
    return r;
}

// ------------------------------------------------------------------ launch options
struct LaunchArgs {
    std::string v0, angle, k, vterm, ball, mass, diameter, cd, rho, g = "9.81";
    std::string altitude, temperature, pressure, humidity;  // air, instead of --rho
    std::string height;                                     // launch height above the ground (0 by default)
    std::string landing_height;                             // landing level above the same ground
    std::string wind;                                       // horizontal wind, + tailwind
    std::string model = "analytic", step = "0.001";
};

enum class Need { both, v0_only, optional };

void add_air_options(CLI::App* app, LaunchArgs& a) {
    app->add_option("--altitude", a.altitude, "air of the standard atmosphere at this altitude, m (0..11000), instead of --rho");
    app->add_option("--temperature", a.temperature, "air temperature, deg C (-50..60), with --pressure");
    app->add_option("--pressure", a.pressure, "air pressure, Pa (10000..120000)");
    app->add_option("--humidity", a.humidity, "relative humidity, % (0..100, default 0)");
}

/// The air of --altitude or --temperature/--pressure/--humidity, or nullopt if none given.
std::optional<midair::Air> parse_air(const LaunchArgs& a) {
    bool weather = !a.temperature.empty() || !a.pressure.empty() || !a.humidity.empty();
    if (!a.altitude.empty() && weather)
        throw UsageError{"--altitude and --temperature/--pressure/--humidity: give the air one way, not two"};
    try {
        if (!a.altitude.empty()) return midair::standard_atmosphere(parse_quantity("--altitude", a.altitude, "a number in [0, 11000] (m)", "length"));
        if (!weather) return std::nullopt;
        if (a.temperature.empty() || a.pressure.empty())
            throw UsageError{fmt::format("{} is missing: --temperature and --pressure go together", a.temperature.empty() ? "--temperature" : "--pressure")};
        double rh = a.humidity.empty() ? 0 : parse_number("--humidity", a.humidity, "a number in [0, 100] (%)");
        if (!(rh >= 0 && rh <= 100)) throw UsageError{fmt::format("--humidity = {}: must be a number in [0, 100] (%)", a.humidity)};
        return midair::humid_air(parse_quantity("--temperature", a.temperature, "a number in [-50, 60] (deg C)", "temperature"),
                                 parse_quantity("--pressure", a.pressure, "a number in [10000, 120000] (Pa)", "pressure"), rh / 100);
    } catch (const midair::invalid_input& e) {
        throw UsageError{fmt::format("--{} = {}: must be {}", e.parameter(), e.value(), e.valid_range())};
    }
}

void add_launch_options(CLI::App* app, LaunchArgs& a, bool with_model, Need need = Need::both) {
    auto* v0 = app->add_option("--v0", a.v0, "launch speed V0, m/s (0 < V0 <= 1e6)");
    if (need != Need::optional) v0->required();
    if (need != Need::v0_only) {
        auto* an = app->add_option("--angle", a.angle, "launch angle theta0, degrees (0 < theta0 <= 90; down to -90 with --height > 0)");
        if (need == Need::both) an->required();
    }
    app->add_option("--k", a.k, "drag constant k = 1/V_term^2, s^2/m^2 (k >= 0)");
    app->add_option("--vterm", a.vterm, "terminal speed V_term, m/s (> 0): k = 1/V_term^2");
    app->add_option("--ball", a.ball, "ball preset: the paper's baseball (k = 0.000625), tennis (0.002), shuttlecock (0.022), or a physical preset of 'midair balls' (k at --rho)");
    app->add_option("--mass", a.mass, "mass m, kg (> 0), with --diameter and --cd");
    app->add_option("--diameter", a.diameter, "diameter d, m (> 0)");
    app->add_option("--cd", a.cd, "drag coefficient c_d (> 0)");
    app->add_option("--rho", a.rho, "air density rho, kg/m^3 (> 0, default 1.225): k = rho c_d (pi d^2/4) / (2 m g)");
    add_air_options(app, a);
    app->add_option("--wind", a.wind, "horizontal wind, m/s (positive: tailwind; exact and rk4)");
    app->add_option("--height", a.height, "launch height above the ground, m (exact, rk4, parabolic; default 0)");
    app->add_option("--landing-height", a.landing_height,
                    "height of the landing level above the same ground, m (default 0; may be above or below the launch point)");
    app->add_option("--g", a.g, "gravity g, m/s^2 (0 < g <= 1e4, default 9.81)");
    if (with_model) {
        app->add_option("--model", a.model, "analytic (default) | exact | rk4 | parabolic");
        app->add_option("--step", a.step, "time step of the rk4 model, s (0 < step <= 1, default 0.001)");
    }
}

struct ParsedLaunch {
    midair::Launch launch;
    std::optional<double> diameter;  // of a physical ball: for the Reynolds number
    double nu = 0;                   // kinematic viscosity of its air, m^2/s
    std::string height_option = "--height";  // which options gave the launch height
    std::string drag_option;  // which option gave k ("--k", "--vterm", "--ball", "--mass")
    std::string drag_note;    // for text output
    midair::Model model = midair::Model::analytic;
    midair::SolveOptions options;
};

std::string option_of(const std::string& parameter, const ParsedLaunch& p) {
    if (parameter == "k") return p.drag_option;
    if (parameter == "height") return p.height_option;
    return "--" + parameter;
}

/// Parses the launch options; v0 or angle left empty (where allowed) take the placeholder
/// values 1 m/s and 45 deg, which the caller replaces by what it solves for.
ParsedLaunch parse_launch(const LaunchArgs& a, bool with_model, bool drag_required = true) {
    ParsedLaunch p;
    p.launch.v0 = a.v0.empty() ? 1.0 : parse_quantity("--v0", a.v0, "a finite number in (0, 1e6] (m/s)", "speed");
    p.launch.angle_deg = a.angle.empty() ? 45.0 : parse_number("--angle", a.angle, "a number in (0, 90] (degrees), or in [-90, 0] with a launch height > 0");
    p.launch.g = parse_number("--g", a.g, "a finite number in (0, 1e4] (m/s^2)");
    if (!a.height.empty()) p.launch.height = parse_quantity("--height", a.height, "a finite number in [-1e6, 1e6] (m)", "length");
    if (!a.landing_height.empty()) {
        // the library takes the launch height above the landing level: heights in the
        // output are measured from the landing level (max_height is the apex above it)
        const double land = parse_quantity("--landing-height", a.landing_height, "a finite number in [-1e6, 1e6] (m)", "length");
        if (!(std::fabs(land) <= 1e6))
            throw UsageError{fmt::format("--landing-height = {}: must be a finite number in [-1e6, 1e6] (m)", a.landing_height)};
        p.launch.height -= land;
        p.height_option = a.height.empty() ? "--landing-height (as the launch height above it)" : "--height minus --landing-height";
        height_option_given = p.height_option;
    }
    if (!a.wind.empty()) p.launch.wind = parse_quantity("--wind", a.wind, "a finite number in [-1000, 1000] (m/s)", "speed");
    std::vector<std::string> given;
    if (!a.k.empty()) given.push_back("--k");
    if (!a.vterm.empty()) given.push_back("--vterm");
    if (!a.ball.empty()) given.push_back("--ball");
    bool physical = !a.mass.empty() || !a.diameter.empty() || !a.cd.empty();
    if (physical) given.push_back("--mass/--diameter/--cd");
    if (given.size() > 1)
        throw UsageError{fmt::format("{} and {}: give one drag specification, not two", given[0], given[1])};
    if (given.empty() && drag_required)
        throw UsageError{"missing drag: give one of --k K, --vterm VT, --ball NAME, or --mass M --diameter D --cd CD"};
    if (!a.rho.empty() && !physical && a.ball.empty())
        throw UsageError{fmt::format("--rho = {}: only used with --mass, --diameter and --cd, or a physical --ball preset", a.rho)};
    const auto air = parse_air(a);
    if (air && !a.rho.empty()) throw UsageError{fmt::format("--rho = {} and the air options: give the air density one way, not two", a.rho)};
    if (air && !physical && (a.ball.empty() || midair::find_ball(a.ball)))
        throw UsageError{"--altitude/--temperature/--pressure: only used with --mass, --diameter and --cd, or a physical --ball preset"};
    auto rho_of = [&]() {
        if (air) return air->density;
        return a.rho.empty() ? midair::standard_air_density : parse_number("--rho", a.rho, "a finite number > 0 (kg/m^3)");
    };
    try {
        if (given.empty()) {
            p.drag_option = "--k";
        } else if (!a.k.empty()) {
            p.launch.k = parse_number("--k", a.k, "a finite number >= 0 (s^2/m^2)");
            p.drag_option = "--k";
        } else if (!a.vterm.empty()) {
            p.launch.k = midair::k_from_terminal_speed(parse_quantity("--vterm", a.vterm, "a finite number > 0 (m/s)", "speed"));
            p.drag_option = "--vterm";
            p.drag_note = fmt::format("from V_term = {} m/s", a.vterm);
        } else if (!a.ball.empty()) {
            p.drag_option = "--ball";
            if (auto b = midair::find_ball(a.ball)) {
                if (!a.rho.empty())
                    throw UsageError{fmt::format("--rho = {}: the paper's presets have a fixed k; use a physical preset (midair balls)", a.rho)};
                p.launch.k = b->k;
                p.drag_note = fmt::format("{} preset", b->name);
            } else if (auto sb = midair::find_sports_ball(a.ball)) {
                double rho = rho_of();
                if (!(p.launch.g > 0 && std::isfinite(p.launch.g))) midair::validate(p.launch);  // names --g
                p.launch.k = sb->k(rho, p.launch.g);
                p.diameter = sb->diameter;
                p.nu = air ? air->kinematic_viscosity : midair::standard_atmosphere(0).kinematic_viscosity * midair::standard_air_density / rho;
                p.drag_note = fmt::format("{}: m = {} kg, d = {} m, c_d = {}, rho = {:.5g} kg/m^3", sb->name, sb->mass, sb->diameter, sb->cd, rho);
            } else {
                throw UsageError{fmt::format("--ball = '{}': unknown ball; must be one of {} (midair balls lists them)", a.ball, midair::ball_names())};
            }
        } else {
            for (auto [name, val] : {std::pair{"--mass", &a.mass}, {"--diameter", &a.diameter}, {"--cd", &a.cd}})
                if (val->empty()) throw UsageError{fmt::format("{} is missing: --mass, --diameter and --cd go together", name)};
            double rho = rho_of();
            double m = parse_quantity("--mass", a.mass, "a finite number > 0 (kg)", "mass");
            double d = parse_quantity("--diameter", a.diameter, "a finite number > 0 (m)", "length");
            double cd = parse_number("--cd", a.cd, "a finite number > 0");
            if (!(p.launch.g > 0 && std::isfinite(p.launch.g))) midair::validate(p.launch);  // names --g
            p.launch.k = midair::k_from_physical(m, d, cd, rho, p.launch.g);
            p.diameter = d;
            p.nu = air ? air->kinematic_viscosity : midair::standard_atmosphere(0).kinematic_viscosity * midair::standard_air_density / rho;
            p.drag_option = "--mass";
            p.drag_note = fmt::format("from m = {} kg, d = {} m, c_d = {}, rho = {:.5g} kg/m^3", a.mass, a.diameter, a.cd, rho);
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

/// quantity i of c in the output units (lengths in ft with --units imperial)
std::optional<double> shown(const midair::Characteristics& c, int i) {
    auto v = value_of(c, i);
    if (v && (i <= 2 || i == 6)) v = units.len(*v);
    return v;
}
const char* unit_of(int i) { return (i <= 2 || i == 6) ? units.L() : quantities[i].unit; }

/// the "units" member of JSON output: what the numbers are in
json units_json() {
    return json{{"system", units.imperial ? "imperial" : "si"}, {"length", units.L()}, {"speed", units.S()}, {"time", "s"},
                {"angle", "deg"}, {"k", "s^2/m^2"}, {"g", "m/s^2"}};
}

json input_json(const midair::Launch& l) {
    return json{{"v0", units.spd(l.v0)}, {"angle", l.angle_deg}, {"k", l.k}, {"g", l.g}, {"height", units.len(l.height)}, {"wind", units.spd(l.wind)}};
}

json characteristics_json(const midair::Characteristics& c) {
    json j;
    j["model"] = std::string(midair::to_string(c.model));
    for (int i = 0; i < 7; ++i) {
        auto v = shown(c, i);
        j[quantities[i].key] = v ? json(*v) : json(nullptr);
    }
    return j;
}

std::string input_line(const ParsedLaunch& p) {
    const auto& l = p.launch;
    std::string note = p.drag_note.empty() ? "" : " (" + p.drag_note + ")";
    std::string where;
    if (l.height != 0) where += fmt::format(", launch {:.6g} {} above the landing level", units.len(l.height), units.L());
    if (l.wind != 0) where += fmt::format(", wind {:+.6g} {}", units.spd(l.wind), units.S());
    return fmt::format("v0 = {:.6g} {}, angle = {} deg, k = {:.6g} s^2/m^2{}, g = {} m/s^2{}", units.spd(l.v0), units.S(), l.angle_deg, l.k, note,
                       l.g, where);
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

// ------------------------------------------------------------------ validity warnings
/// The paper's quadratic law needs 1e3 < Re < 2e5 (section 1): checked at the launch speed
/// and at the terminal speed for a ball with a diameter; with check, also whether the
/// formulas differ from the exact solution by more than 1 % for this launch.
std::vector<std::string> validity_warnings(const ParsedLaunch& p, bool check) {
    std::vector<std::string> w;
    if (p.diameter && p.nu > 0) {
        auto re_check = [&](double v, const char* what) {
            double re = v * *p.diameter / p.nu;
            if (!(re > 1e3 && re < 2e5))
                w.push_back(fmt::format("Re = {:.3g} at the {} ({:.4g} m/s) is outside 1e3 < Re < 2e5, where the quadratic drag law holds (paper, section 1)",
                                        re, what, v));
        };
        re_check(p.launch.v0, "launch speed");
        if (p.launch.k > 0) re_check(1 / std::sqrt(p.launch.k), "terminal speed");
    }
    if (check && p.launch.k > 0) {
        auto a = midair::solve(p.launch, midair::Model::analytic), e = midair::solve(p.launch, midair::Model::exact);
        for (int i = 0; i < 7; ++i) {
            auto va = value_of(a, i), ve = value_of(e, i);
            if (va && ve && *ve != 0 && std::fabs(*va / *ve - 1) > 0.01)
                w.push_back(fmt::format("the analytic {} differs from the exact solution by {:+.2f} % (more than 1 %)", quantities[i].key,
                                        100 * (*va / *ve - 1)));
        }
    }
    return w;
}

// ------------------------------------------------------------------ subcommands
std::string run_solve(const ParsedLaunch& p, const std::string& format, bool check) {
    auto c = midair::solve(p.launch, p.model, p.options);
    auto warnings = validity_warnings(p, check);
    if (format == "json") {
        json j = characteristics_json(c);
        j["input"] = input_json(p.launch);
        j["units"] = units_json();
        j["warnings"] = warnings;
        return j.dump(2) + "\n";
    }
    for (const auto& s : warnings) std::fprintf(stderr, "midair solve: warning: %s\n", s.c_str());
    std::string model = model_description(p.model);
    if (p.model == midair::Model::exact && p.launch.k > 0 && (p.launch.wind != 0 || p.launch.angle_deg <= 0))
        model = "exact: system (1) in Cartesian form, Dormand-Prince 5(4) at 1e-14 (wind or a launch at or below the horizon)";
    std::string out = fmt::format("model: {}\ninput: {}\n\n", model, input_line(p));
    for (int i = 0; i < 7; ++i) {
        auto v = shown(c, i);
        out += fmt::format("  {:<16}{:<9}{:>14} {}\n", quantities[i].name, quantities[i].symbol,
                           v ? fmt_num(*v) : "none", v ? unit_of(i) : (p.launch.k == 0 ? "(no drag)" : "(with wind)"));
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
        json j{{"input", input_json(p.launch)}, {"units", units_json()}, {"analytic", characteristics_json(a)}, {"exact", characteristics_json(e)}};
        json ej;
        for (int i = 0; i < 7; ++i) ej[quantities[i].key] = err[i] ? json(*err[i]) : json(nullptr);
        j["error_percent"] = ej;
        return j.dump(2) + "\n";
    }
    std::string out = fmt::format("input: {}\nerror = (analytic - exact) / |exact|\n\n", input_line(p));
    out += fmt::format("  {:<16}{:<9}{:<5}{:>14}{:>14}{:>11}\n", "quantity", "", "unit", "analytic", "exact", "error %");
    for (int i = 0; i < 7; ++i) {
        auto va = shown(a, i), ve = shown(e, i);
        out += fmt::format("  {:<16}{:<9}{:<5}{:>14}{:>14}{:>11}\n", quantities[i].name, quantities[i].symbol, unit_of(i),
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
            double y = units.len(by_x ? al.height_at_x(s) : al.height_at_t(s));
            rows.push_back({by_x ? units.len(s) : s, y});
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
            const double rad = std::numbers::pi / 180;
            double vx = p.launch.v0 * std::cos(p.launch.angle_deg * rad), vy = p.launch.v0 * std::sin(p.launch.angle_deg * rad);
            for (int i = 0; i < points; ++i) {
                double t = c.flight_time * i / (points - 1);
                st.push_back({t, vx * t, p.launch.height + vy * t - p.launch.g * t * t / 2, vx, vy - p.launch.g * t});
            }
            formula = "parabolic: no drag";
        }
        for (const auto& s : st) rows.push_back({s.t, units.len(s.x), units.len(s.y), units.vel(s.vx), units.vel(s.vy)});
    }
    if (format == "json") {
        json j{{"model", std::string(midair::to_string(p.model))}, {"curve", formula}, {"input", input_json(p.launch)},
               {"units", units_json()}, {"columns", columns}, {"points", rows}};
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

    const bool md = format == "markdown";
    // Table 2: optimal angle and maximal range; the two angles for L = 60 m (Figure 4);
    // the nomogram's reading example (Figure 7)
    struct T2 {
        const char* ball;
        double v0, k, num_angle, num_range, an_angle, an_range;
    };
    const T2 t2[3] = {{"baseball", 55, 0.000625, 38.9, 139.8, 38.7, 139.4},
                      {"tennis", 70, 0.002, 32.6, 85.4, 32.4, 85.1},
                      {"shuttlecock", 80, 0.022, 24.1, 14.3, 24.1, 14.2}};
    json t2j = json::array();
    std::string t2txt;
    for (const auto& r : t2) {
        auto ex = midair::optimal_angle({r.v0, 45, r.k, 9.81}, midair::Model::exact);
        auto an = midair::optimal_angle({r.v0, 45, r.k, 9.81}, midair::Model::analytic);
        double ea = 100 * (an.angle - ex.angle) / ex.angle, er = 100 * (an.range - ex.range) / ex.range;
        t2j.push_back({{"ball", r.ball}, {"v0", r.v0}, {"k", r.k}, {"paper_numeric", {{"angle", r.num_angle}, {"range", r.num_range}}},
                       {"exact", {{"angle", ex.angle}, {"range", ex.range}}}, {"paper_analytic", {{"angle", r.an_angle}, {"range", r.an_range}}},
                       {"analytic", {{"angle", an.angle}, {"range", an.range}}}, {"error_percent", {{"angle", ea}, {"range", er}}}});
        const char* row = md ? "| {} | {} | {:.3f} | {} | {:.3f} | {:+.2f} | {} | {:.3f} | {} | {:.3f} | {:+.2f} |\n"
                             : "{:<13}{:>8}{:>10.3f}{:>8}{:>10.3f}{:>8.2f}{:>9}{:>10.3f}{:>8}{:>10.3f}{:>8.2f}\n";
        t2txt += fmt::format(fmt::runtime(row), r.ball, r.num_angle, ex.angle, r.an_angle, an.angle, ea, r.num_range, ex.range, r.an_range, an.range, er);
    }
    struct Two {
        const char* ball;
        double v0, k, read_low, read_high;
    };
    const Two two[2] = {{"tennis", 70, 0.002, 9, 63}, {"baseball", 55, 0.000625, 7, 77}};
    json twoj = json::array();
    std::string twotxt;
    for (const auto& r : two) {
        auto an = midair::angles_for_range(60, {r.v0, 45, r.k, 9.81}, midair::Model::analytic);
        auto ex = midair::angles_for_range(60, {r.v0, 45, r.k, 9.81}, midair::Model::exact);
        twoj.push_back({{"ball", r.ball}, {"paper_read_off_figure", {r.read_low, r.read_high}}, {"analytic", {an.low, an.high}},
                        {"exact", {ex.low, ex.high}}});
        twotxt += fmt::format("  {:<10} paper (read off Figure 4) {:>4.0f} / {:>4.0f} deg   analytic {:>7.3f} / {:>7.3f} deg   exact {:>7.3f} / {:>7.3f} deg\n",
                              r.ball, r.read_low, r.read_high, an.low, an.high, ex.low, ex.high);
    }
    auto nA_an = midair::optimal_angle({55, 45, 0.0015, 9.81}, midair::Model::analytic);
    auto nA_ex = midair::optimal_angle({55, 45, 0.0015, 9.81}, midair::Model::exact);

    if (format == "json") {
        json j{{"table1", cells},
               {"table2", t2j},
               {"angles_for_60m", twoj},
               {"nomogram_example", {{"v0", 55}, {"k", 0.0015}, {"analytic", {{"angle", nA_an.angle}, {"range", nA_an.range}}},
                                     {"exact", {{"angle", nA_ex.angle}, {"range", nA_ex.range}}},
                                     {"paper_numerical", {{"angle", 35.7}, {"range", 86.8}}},
                                     {"paper_read_off_figure", {{"angle", 35.9}, {"range", 87}}}}},
               {"paper_numeric_off_count", marked},
               {"check_shuttlecock", {{"analytic", characteristics_json(sa)}, {"parabolic", characteristics_json(sp)},
                                      {"paper", {{"max_height", 7.2}, {"range", 12.5}, {"parabolic_max_height", 163.1},
                                                 {"parabolic_range", 652.4}, {"parabolic_flight_time", 11.533}}}}},
               {"check_k_1e-13", {{"analytic", characteristics_json(ta)},
                                  {"relative_difference_from_parabola", {{"max_height", dH}, {"range", dL}, {"flight_time", dT}}},
                                  {"paper", {{"max_height", 163.1}, {"range", 652.4}, {"flight_time", 11.533}}}}}};
        return j.dump(2) + "\n";
    }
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
    out += fmt::format("  relative difference from the parabola: H {:.2e}, L {:.2e}, T {:.2e}\n\n", dH, dL, dT);

    out += fmt::format("{}Table 2. Optimal launch angle (deg) and maximal range (m)\n", md ? "## " : "");
    out += "Paper's numeric value, exact optimum, paper's analytic value, optimum of the formulas, error of the formulas (%).\n\n";
    if (md)
        out += "| ball | θopt num. | exact | θopt analytic | analytic | error % | Lmax num. | exact | Lmax analytic | analytic | error % |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|\n";
    else
        out += fmt::format("{:<13}{:>8}{:>10}{:>8}{:>10}{:>8}{:>9}{:>10}{:>8}{:>10}{:>8}\n", "ball", "num", "exact", "anal", "analytic",
                           "err %", "num", "exact", "anal", "analytic", "err %");
    out += t2txt;
    out += fmt::format("\n{}Two angles for the range L = 60 m (Figure 4)\n", md ? "## " : "");
    out += twotxt;
    out += fmt::format("\n{}Nomogram example (Figure 7): V0 = 55 m/s, k = 0.0015 s^2/m^2\n", md ? "## " : "");
    out += fmt::format("  formulas: L_max = {:.2f} m at {:.2f} deg; exact: L_max = {:.2f} m at {:.2f} deg\n"
                       "  (paper: read off the nomogram 87 m, 35.9 deg; numerically 86.8 m, 35.7 deg)\n",
                       nA_an.range, nA_an.angle, nA_ex.range, nA_ex.angle);
    return out;
}


// ------------------------------------------------------------------ issue 3: inverse problems
/// Exit status 1: a program midair needs (gnuplot) is missing or failed.
struct ToolMissing {
    std::string message;
};

/// Exit status 1 with a message: the request is well formed but has no solution.
struct Unreachable {
    std::string message;
    std::string json;  // printed on stdout for --format json ("" for text)
};

std::string run_optimal(const ParsedLaunch& p, const std::string& format) {
    auto o = midair::optimal_angle(p.launch, p.model, p.options);
    if (format == "json") {
        json j{{"model", std::string(midair::to_string(p.model))}, {"angle", o.angle}, {"range", units.len(o.range)},
               {"input", {{"v0", units.spd(p.launch.v0)}, {"k", p.launch.k}, {"g", p.launch.g}, {"height", units.len(p.launch.height)}}},
               {"units", units_json()}};
        return j.dump(2) + "\n";
    }
    return fmt::format("model: {}\ninput: v0 = {:.6g} {}, k = {:.6g} s^2/m^2, g = {} m/s^2{}\n\n"
                       "  optimal angle   theta_opt {:>14.9f} deg\n  maximum range   L_max     {:>14.9f} {}\n",
                       model_description(p.model), units.spd(p.launch.v0), units.S(), p.launch.k, p.launch.g,
                       p.launch.height != 0 ? fmt::format(", height {:.6g} {}", units.len(p.launch.height), units.L()) : "", o.angle,
                       units.len(o.range), units.L());
}

std::string run_angles(const ParsedLaunch& p, double range, const std::string& format) {
    auto a = midair::angles_for_range(range, p.launch, p.model, p.options);
    json j{{"model", std::string(midair::to_string(p.model))}, {"range", units.len(range)}, {"reachable", a.reachable}};
    if (a.reachable) j["angles"] = {a.low, a.high};
    j["max_range"] = units.len(a.max.range);
    j["optimal_angle"] = a.max.angle;
    j["input"] = {{"v0", units.spd(p.launch.v0)}, {"k", p.launch.k}, {"g", p.launch.g}, {"height", units.len(p.launch.height)}};
    j["units"] = units_json();
    if (!a.reachable)
        throw Unreachable{fmt::format("--range = {:.10g} {}: beyond the maximum range {:.10g} {} (at {:.6f} deg) for this speed and drag",
                                      units.len(range), units.L(), units.len(a.max.range), units.L(), a.max.angle),
                          format == "json" ? j.dump(2) + "\n" : ""};
    if (format == "json") return j.dump(2) + "\n";
    return fmt::format("model: {}\ninput: v0 = {:.6g} {}, k = {:.6g} s^2/m^2, g = {} m/s^2{}, range L = {:.10g} {}\n\n"
                       "  low angle       {:>14.9f} deg\n  high angle      {:>14.9f} deg{}\n"
                       "  maximum range   {:>14.9f} {} at {:.9f} deg\n",
                       model_description(p.model), units.spd(p.launch.v0), units.S(), p.launch.k, p.launch.g,
                       p.launch.height != 0 ? fmt::format(", launch {:.6g} {} above the landing level", units.len(p.launch.height), units.L()) : "",
                       units.len(range), units.L(), a.low, a.high, a.low == a.high && a.low != a.max.angle ? "   (the only angle that lands there)" : "",
                       units.len(a.max.range), units.L(), a.max.angle);
}

std::string run_inverse(ParsedLaunch p, const LaunchArgs& la, double range, const std::string& format) {
    bool has_v0 = !la.v0.empty(), has_angle = !la.angle.empty();
    bool has_drag = !la.k.empty() || !la.vterm.empty() || !la.ball.empty() || !la.mass.empty() || !la.diameter.empty() || !la.cd.empty();
    int given = has_v0 + has_angle + has_drag;
    if (given != 2)
        throw UsageError{fmt::format("--range: give exactly two of --v0, --angle and a drag option (got {}); the third is solved for", given)};
    std::string solved;
    json j{{"model", std::string(midair::to_string(p.model))}};
    std::optional<double> angle_high;
    bool ok = true;
    if (!has_v0) {
        solved = "v0";
        auto v = midair::speed_for_range(range, p.launch, p.model, p.options);
        ok = v.has_value();
        if (ok) p.launch.v0 = *v;
    } else if (!has_drag) {
        solved = "k";
        auto k = midair::drag_for_range(range, p.launch, p.model, p.options);
        ok = k.has_value();
        if (ok) p.launch.k = *k;
    } else {
        solved = "angle";
        auto a = midair::angles_for_range(range, p.launch, p.model, p.options);
        ok = a.reachable;
        if (ok) p.launch.angle_deg = a.low, angle_high = a.high;
    }
    j["solved"] = solved;
    j["reachable"] = ok;
    if (!ok) {
        std::string why = solved == "v0"  ? "no speed within the domain (v0 <= 1e6 m/s, k v0^2 <= 1e8) reaches it"
                          : solved == "k" ? "it exceeds the drag-free range at this speed and angle"
                                          : "it exceeds the maximum range at this speed and drag";
        j["range"] = units.len(range);
        throw Unreachable{fmt::format("--range = {:.10g} {}: unreachable: {}", units.len(range), units.L(), why), format == "json" ? j.dump(2) + "\n" : ""};
    }
    double L = midair::solve(p.launch, p.model, p.options).range;
    j["v0"] = units.spd(p.launch.v0);
    j["angle"] = p.launch.angle_deg;
    if (angle_high) j["angles"] = {p.launch.angle_deg, *angle_high};
    j["k"] = p.launch.k;
    j["vterm"] = p.launch.k > 0 ? json(units.spd(1 / std::sqrt(p.launch.k))) : json(nullptr);
    j["g"] = p.launch.g;
    j["range"] = units.len(L);
    j["units"] = units_json();
    if (format == "json") return j.dump(2) + "\n";
    std::string out = fmt::format("model: {}\nsolved for {} so that the range is {:.10g} {}\n\n", model_description(p.model), solved,
                                  units.len(range), units.L());
    out += fmt::format("  v0     {:>20.12g} {}{}\n", units.spd(p.launch.v0), units.S(), solved == "v0" ? "   (solved)" : "");
    out += fmt::format("  angle  {:>20.12g} deg{}\n", p.launch.angle_deg, solved == "angle" ? fmt::format("   (solved; high angle {:.12g})", *angle_high) : "");
    out += fmt::format("  k      {:>20.12g} s^2/m^2{}\n", p.launch.k,
                       solved == "k" ? fmt::format("   (solved; V_term = {:.10g} {})", units.spd(1 / std::sqrt(p.launch.k)), units.S()) : "");
    out += fmt::format("  range  {:>20.12g} {}   (check: solve with these values)\n", units.len(L), units.L());
    return out;
}

// ------------------------------------------------------------------ sweep, contour, nomogram
std::atomic<bool> g_interrupted{false};
extern "C" void on_sigint(int) { g_interrupted = true; }

/// "start:stop:count[:log]" or a single number.
midair::Axis parse_axis(const std::string& option, const std::string& text, const std::string& range) {
    std::vector<std::string> parts;
    std::stringstream ss(text);
    std::string part;
    while (std::getline(ss, part, ':')) parts.push_back(part);
    midair::Axis a;
    const std::string form = "a number or start:stop:count[:log]";
    if (parts.size() == 1) {
        a.start = a.stop = parse_number(option, text, range);
        return a;
    }
    if (parts.size() < 3 || parts.size() > 4 || (parts.size() == 4 && parts[3] != "log"))
        throw UsageError{fmt::format("{} = '{}': must be {}", option, text, form)};
    a.start = parse_number(option, parts[0], range);
    a.stop = parse_number(option, parts[1], range);
    double n = parse_number(option, parts[2], "a whole count in [1, 100000]");
    if (!(n >= 1 && n <= 100000 && n == std::floor(n)))
        throw UsageError{fmt::format("{} = '{}': count {} must be a whole number in [1, 100000]", option, text, parts[2])};
    a.count = int(n);
    a.log = parts.size() == 4;
    if (a.log && !(a.start > 0 && a.stop > 0))
        throw UsageError{fmt::format("{} = '{}': a :log axis needs start and stop > 0", option, text)};
    return a;
}

std::string csv_row(const midair::SweepPoint& pt) {
    const auto& c = pt.result;
    std::string as = c.asymptote_x ? fmt::format("{}", *c.asymptote_x) : "";
    return fmt::format("{},{},{},{},{},{},{},{},{},{}\n", pt.launch.v0, pt.launch.angle_deg, pt.launch.k, c.range, c.apex_x,
                       c.max_height, c.flight_time, c.ascent_time, c.impact_angle, as);
}

int run_sweep(const midair::SweepSpec& spec, const std::string& format, unsigned threads) {
    const bool tty = isatty(fileno(stderr));
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t done = 0, total = spec.size();
    bool progress_shown = false;
    std::signal(SIGINT, on_sigint);
    const bool js = format == "json";
    std::string head = js ? "{\"columns\":[\"v0\",\"angle\",\"k\",\"range\",\"apex_x\",\"max_height\",\"flight_time\",\"ascent_time\","
                            "\"impact_angle\",\"asymptote_x\"],\"model\":\"" + std::string(midair::to_string(spec.model)) + "\",\"rows\":[\n"
                          : "v0,angle,k,range,apex_x,max_height,flight_time,ascent_time,impact_angle,asymptote_x\n";
    // the header goes out with the first block: sweep() validates the grid before that, so
    // an invalid grid leaves stdout empty (the error is reported by main)
    midair::sweep(spec, threads, [&](std::span<const midair::SweepPoint> block) {
        std::string out = done == 0 ? head : "";
        out.reserve(block.size() * 160);
        for (const auto& pt : block) {
            if (js) {
                json row = json::array({pt.launch.v0, pt.launch.angle_deg, pt.launch.k, pt.result.range, pt.result.apex_x,
                                        pt.result.max_height, pt.result.flight_time, pt.result.ascent_time, pt.result.impact_angle,
                                        pt.result.asymptote_x ? json(*pt.result.asymptote_x) : json(nullptr)});
                out += (done || &pt != block.data() ? "," : "") + row.dump() + "\n";
            } else {
                out += csv_row(pt);
            }
        }
        std::fwrite(out.data(), 1, out.size(), stdout);
        done += block.size();
        double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (tty && el > 1.0) {
            int pct = int(100.0 * done / total);
            std::string bar(pct / 4, '#');
            std::fprintf(stderr, "\rsweep [%-25s] %3d%% %zu/%zu points, %.1f s", bar.c_str(), pct, done, total, el);
            progress_shown = true;
        }
        return !g_interrupted.load();
    });
    if (js) std::fputs("]}\n", stdout);
    std::fflush(stdout);
    if (progress_shown) std::fputc('\n', stderr);
    if (g_interrupted) {
        std::fprintf(stderr, "midair sweep: interrupted after %zu of %zu points (all of them written)\n", done, total);
        return 130;
    }
    return 0;
}

std::string run_contour(const ParsedLaunch& p, double range, const midair::Axis& angles, const std::string& format) {
    std::vector<std::vector<json>> rows;
    std::string csv = "angle,k,vterm\n";
    int unreachable = 0;
    for (int i = 0; i < angles.count; ++i) {
        midair::Launch l = p.launch;
        l.angle_deg = angles.at(i);
        auto k = midair::drag_for_range(range, l, p.model, p.options);
        if (!k) {
            ++unreachable;
            rows.push_back({l.angle_deg, nullptr, nullptr});
            continue;
        }
        json vt = *k > 0 ? json(1 / std::sqrt(*k)) : json(nullptr);
        rows.push_back({l.angle_deg, *k, vt});
        csv += fmt::format("{},{},{}\n", l.angle_deg, *k, *k > 0 ? fmt::format("{}", 1 / std::sqrt(*k)) : "");
    }
    if (format == "json") {
        json j{{"model", std::string(midair::to_string(p.model))}, {"range", range}, {"v0", p.launch.v0}, {"g", p.launch.g},
               {"columns", {"angle", "k", "vterm"}}, {"points", rows}, {"unreachable_angles", unreachable}};
        return j.dump() + "\n";
    }
    return csv;
}

struct NomogramPoint {
    double multiplier, k, v0, angle, range;
};
constexpr double nomogram_k0 = 0.000625;
constexpr double nomogram_multipliers[7] = {1, 1.5, 2, 3, 4, 6, 10};

std::vector<NomogramPoint> nomogram_points(midair::Model m) {
    std::vector<NomogramPoint> pts;
    for (double mult : nomogram_multipliers)
        for (int v = 10; v <= 80; v += 10) {
            auto o = midair::optimal_angle({double(v), 45, mult * nomogram_k0, 9.81}, m);
            pts.push_back({mult, mult * nomogram_k0, double(v), o.angle, o.range});
        }
    return pts;
}

std::string run_nomogram(midair::Model m, const std::string& format) {
    auto pts = nomogram_points(m);
    auto a_an = midair::optimal_angle({55, 45, 0.0015, 9.81}, midair::Model::analytic);
    auto a_ex = midair::optimal_angle({55, 45, 0.0015, 9.81}, midair::Model::exact);
    if (format == "json") {
        json lines = json::array();
        for (const auto& p : pts)
            lines.push_back({{"line", std::find(std::begin(nomogram_multipliers), std::end(nomogram_multipliers), p.multiplier) - std::begin(nomogram_multipliers)},
                             {"k", p.k}, {"v0", p.v0}, {"max_range", p.range}, {"optimal_angle", p.angle}});
        json j{{"model", std::string(midair::to_string(m))}, {"k0", nomogram_k0}, {"points", lines},
               {"example", {{"v0", 55}, {"k", 0.0015}, {"analytic", {{"max_range", a_an.range}, {"optimal_angle", a_an.angle}}},
                            {"exact", {{"max_range", a_ex.range}, {"optimal_angle", a_ex.angle}}},
                            {"paper_numerical", {{"max_range", 86.8}, {"optimal_angle", 35.7}}},
                            {"paper_read_off_figure", {{"max_range", 87}, {"optimal_angle", 35.9}}}}}};
        return j.dump(2) + "\n";
    }
    if (format == "csv") {
        std::string out = "line,k,v0,max_range,optimal_angle\n";
        for (const auto& p : pts) {
            int line = int(std::find(std::begin(nomogram_multipliers), std::end(nomogram_multipliers), p.multiplier) - std::begin(nomogram_multipliers));
            out += fmt::format("{},{},{},{},{}\n", line, p.k, p.v0, p.range, p.angle);
        }
        return out;
    }
    std::string out = fmt::format("Figure 7 nomogram ({}): (L_max m, theta_opt deg) for k = k0 x multiplier, k0 = {} s^2/m^2\n\n", model_description(m), nomogram_k0);
    out += fmt::format("{:>6}{:>10}", "line", "k");
    for (int v = 10; v <= 80; v += 10) out += fmt::format("{:>15}", fmt::format("V0 = {}", v));
    out += "\n";
    for (int li = 0; li < 7; ++li) {
        out += fmt::format("{:>6}{:>10.6g}", li, nomogram_multipliers[li] * nomogram_k0);
        for (int vi = 0; vi < 8; ++vi) {
            const auto& p = pts[li * 8 + vi];
            out += fmt::format("{:>15}", fmt::format("{:.1f}/{:.1f}", p.range, p.angle));
        }
        out += "\n";
    }
    out += fmt::format("\nPoint A (V0 = 55 m/s, k = 0.0015): analytic L_max = {:.2f} m at {:.2f} deg; exact L_max = {:.2f} m at {:.2f} deg\n"
                       "  (paper: read off the figure 87 m, 35.9 deg; numerically 86.8 m, 35.7 deg)\n",
                       a_an.range, a_an.angle, a_ex.range, a_ex.angle);
    return out;
}

// ------------------------------------------------------------------ fit
/// Reads a CSV with a header row naming the columns t, x, y (or x, y), in any order; lines
/// that are empty or start with '#' are skipped.
struct Measured {
    std::vector<double> t, x, y;
};
Measured read_points(const std::string& path) {
    const std::string expect = "a readable CSV file with a header row t,x,y or x,y (SI units, from the launch point)";
    std::ifstream in(path);
    if (!in) throw UsageError{fmt::format("--data = '{}': cannot be read; must be {}", path, expect)};
    std::string line;
    std::vector<std::string> header;
    int lineno = 0;
    Measured m;
    auto trim = [](std::string v) {
        while (!v.empty() && (v.back() == ' ' || v.back() == '\r' || v.back() == '\t')) v.pop_back();
        while (!v.empty() && (v.front() == ' ' || v.front() == '\t')) v.erase(v.begin());
        return v;
    };
    int it = -1, ix = -1, iy = -1;
    while (std::getline(in, line)) {
        ++lineno;
        line = trim(line);
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> cells;
        std::stringstream ss(line);
        for (std::string c; std::getline(ss, c, ',');) cells.push_back(trim(c));
        if (header.empty()) {
            header = cells;
            for (int i = 0; i < int(cells.size()); ++i) {
                int* slot = cells[i] == "t" ? &it : cells[i] == "x" ? &ix : cells[i] == "y" ? &iy : nullptr;
                if (!slot || *slot >= 0)
                    throw UsageError{fmt::format("--data = '{}': header '{}' (line {}): columns must be t,x,y or x,y, each once", path, line, lineno)};
                *slot = i;
            }
            if (ix < 0 || iy < 0)
                throw UsageError{fmt::format("--data = '{}': header '{}' (line {}): columns must be t,x,y or x,y", path, line, lineno)};
            continue;
        }
        if (cells.size() != header.size())
            throw UsageError{fmt::format("--data = '{}': line {} has {} values, the header {}; must be {}", path, lineno, cells.size(), header.size(), expect)};
        auto num = [&](int i) {
            return parse_number("--data", cells[i], fmt::format("a number (line {}, column {}) of {}", lineno, header[i], path));
        };
        if (it >= 0) m.t.push_back(num(it));
        m.x.push_back(num(ix));
        m.y.push_back(num(iy));
    }
    if (header.empty()) throw UsageError{fmt::format("--data = '{}': empty; must be {}", path, expect)};
    return m;
}

std::string run_fit(const std::string& path, bool fit_height, const std::string& g_text, const std::string& format) {
    const double g = parse_number("--g", g_text, "a finite number in (0, 1e4] (m/s^2)");
    if (!(g > 0 && g <= 1e4)) throw UsageError{fmt::format("--g = {}: must be a finite number in (0, 1e4] (m/s^2)", g_text)};
    Measured m = read_points(path);
    midair::FitOptions o;
    o.g = g;
    o.fit_height = fit_height;
    const std::string columns = m.t.empty() ? "x,y" : "t,x,y";
    midair::FitResult f;
    try {
        f = midair::fit_trajectory(m.t, m.x, m.y, o);
    } catch (const midair::invalid_input& e) {
        throw UsageError{fmt::format("--data = '{}': {} = {}: must be {}", path, e.parameter(), e.value(), e.valid_range())};
    } catch (const midair::fit_failure& e) {
        json j{{"model", "exact"}, {"columns", columns}, {"points", m.x.size()}, {"converged", false}, {"reason", e.what()}};
        throw Unreachable{fmt::format("--data = '{}': cannot fit: {}", path, e.what()), format == "json" ? j.dump(2) + "\n" : ""};
    }
    auto ej = [](const midair::Estimate& e) { return json{{"value", e.value}, {"sigma", e.sigma}}; };
    if (format == "json") {
        json j{{"model", "exact"}, {"columns", columns}, {"points", f.points}, {"converged", true}, {"v0", ej(f.v0)}, {"angle", ej(f.angle)},
               {"k", ej(f.k)}};
        if (f.height) j["height"] = ej(*f.height);
        j["vterm"] = f.k.value > 0 ? json(1 / std::sqrt(f.k.value)) : json(nullptr);
        j["g"] = g;
        j["residual_rms"] = f.residual_rms;
        j["iterations"] = f.iterations;
        j["residuals"] = f.residuals;
        return j.dump(2) + "\n";
    }
    std::string out = fmt::format("fit of the exact model to {} points ({}) of {}: Levenberg-Marquardt, {} iterations\n\n", f.points,
                                  columns, path, f.iterations);
    auto row = [&](const char* name, const midair::Estimate& e, const char* unit) {
        out += fmt::format("  {:<14}{:>16.8g} +- {:<12.3g} {}\n", name, e.value, e.sigma, unit);
    };
    row("v0", f.v0, "m/s");
    row("angle", f.angle, "deg");
    row("k", f.k, "s^2/m^2");
    if (f.height) row("height", *f.height, "m");
    if (f.k.value > 0) out += fmt::format("  {:<14}{:>16.8g}                 m/s\n", "V_term", 1 / std::sqrt(f.k.value));
    out += fmt::format("  {:<14}{:>16.3g}                 m\n\n", "residual RMS", f.residual_rms);
    out += "+- is one standard deviation from the Jacobian: s^2 (J^T J)^-1, s^2 = RSS / (residuals - parameters)\n";
    if (f.k.value < 0) out += "note: k < 0 is no physical drag; the data are consistent with no drag if |k| is within a few sigma of 0\n";
    return out;
}

const char* solve_examples =
    "Examples:\n"
    "  midair solve --v0 55 --angle 45 --ball baseball\n"
    "  midair solve --v0 80 --angle 45 --k 0.022 --model exact --format json\n"
    "  midair solve --v0 30 --angle 30 --mass 0.057 --diameter 0.067 --cd 0.55\n"
    "  midair solve --v0 70 --angle 20 --vterm 22 --model rk4 --step 0.0005\n"
    "  midair solve --v0 90mph --angle 30 --ball baseball-mlb --height 3ft --wind -5mph --model exact --units imperial\n"
    "  midair solve --v0 20 --angle -10 --height 30 --k 0.002 --model exact     # thrown downward from a cliff\n";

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
    std::string units_text = "si";
    auto add_units = [&units_text](CLI::App* sub) {
        sub->add_option("--units", units_text,
                        "si (default) | imperial: with imperial, values without a suffix are read in mph, ft, oz, F, inHg, and "
                        "lengths and speeds are printed in ft and mph (k and g stay in SI)");
    };

    auto* solve = app.add_subcommand("solve", "the seven characteristics of one launch with one model");
    add_launch_options(solve, la, true);
    add_units(solve);
    solve->add_option("--format", format_solve, "text (default) | json");
    bool solve_check = false;
    solve->add_flag("--check", solve_check, "also compute the exact solution and warn where the formulas are off by more than 1 %");
    solve->footer(solve_examples);

    auto* compare = app.add_subcommand("compare", "analytic formulas against the exact solution, error of each characteristic in %");
    add_launch_options(compare, la, false);
    add_units(compare);
    compare->add_option("--format", format_compare, "text (default) | json");
    compare->footer("Examples:\n  midair compare --v0 80 --angle 45 --ball shuttlecock\n"
                    "  midair compare --v0 55 --angle 20 --k 0.000625 --format json\n");

    auto* traj = app.add_subcommand("trajectory", "points of the trajectory: x,y (5) or t,y (9) for analytic; t,x,y,vx,vy otherwise");
    add_launch_options(traj, la, true);
    add_units(traj);
    traj->add_option("--points", points, "number of points, 2..1000000 (default 101)");
    traj->add_option("--curve", curve, "analytic model only: x (default, y(x) by (5)) | t (y(t) by (9))");
    traj->add_option("--format", format_traj, "csv (default) | json");
    traj->footer("Examples:\n  midair trajectory --v0 55 --angle 45 --ball baseball            # x,y by formula (5)\n"
                 "  midair trajectory --v0 55 --angle 45 --ball baseball --curve t  # t,y by formula (9)\n"
                 "  midair trajectory --v0 80 --angle 45 --k 0.022 --model exact --points 200 --format json\n");

    std::string format_opt = "text", format_ang = "text", format_inv = "text", format_sweep = "csv", format_cont = "csv",
                format_nomo = "text", range_text, threads_text = "0", contour_angles, model_nomo = "analytic";
    auto* optimal = app.add_subcommand("optimal", "the launch angle of maximum range, and that range (Table 2)");
    add_launch_options(optimal, la, true, Need::v0_only);
    add_units(optimal);
    optimal->add_option("--format", format_opt, "text (default) | json");
    optimal->footer("Examples:\n  midair optimal --v0 55 --ball baseball\n  midair optimal --v0 70 --ball tennis --model exact --format json\n");

    auto* angles = app.add_subcommand("angles", "both launch angles that give a range (the line L = const of Figure 4)");
    angles->add_option("--range", range_text, "target range L, m (> 0)")->required();
    add_launch_options(angles, la, true, Need::v0_only);
    add_units(angles);
    angles->add_option("--format", format_ang, "text (default) | json");
    angles->footer("Exit status 1 when the range is beyond the maximum range.\nExamples:\n"
                   "  midair angles --range 60 --v0 70 --ball tennis\n  midair angles --range 60 --v0 55 --ball baseball --model exact --format json\n");

    auto* inverse = app.add_subcommand("inverse", "the speed, drag or angle that gives a range, from the other two");
    inverse->add_option("--range", range_text, "target range L, m (> 0)")->required();
    add_launch_options(inverse, la, true, Need::optional);
    add_units(inverse);
    inverse->add_option("--format", format_inv, "text (default) | json");
    inverse->footer("Give exactly two of --v0, --angle and a drag option; exit status 1 when unreachable.\nExamples:\n"
                    "  midair inverse --range 100 --angle 30 --k 0.002 --model exact      # the speed\n"
                    "  midair inverse --range 100 --v0 60 --angle 30 --model exact        # the drag k (and V_term)\n"
                    "  midair inverse --range 60 --v0 70 --ball tennis                    # the angle (low and high)\n");

    std::string sw_v0, sw_angle, sw_k, sw_g = "9.81";
    auto* sweepc = app.add_subcommand("sweep", "the seven characteristics over a grid of v0, angle, k (CSV or JSON)");
    sweepc->add_option("--v0", sw_v0, "V0, m/s: a number or start:stop:count[:log]")->required();
    sweepc->add_option("--angle", sw_angle, "theta0, degrees: a number or start:stop:count[:log]")->required();
    sweepc->add_option("--k", sw_k, "k, s^2/m^2: a number or start:stop:count[:log]")->required();
    sweepc->add_option("--g", sw_g, "gravity, m/s^2 (default 9.81)");
    sweepc->add_option("--model", la.model, "analytic (default) | exact | rk4 | parabolic");
    sweepc->add_option("--step", la.step, "rk4 time step, s (default 0.001)");
    sweepc->add_option("--threads", threads_text, "worker threads (default 0: all cores)");
    sweepc->add_option("--format", format_sweep, "csv (default) | json");
    sweepc->footer("Rows in the order v0 (outermost), angle, k (innermost); a progress bar on stderr when it is a\n"
                   "terminal and the sweep takes over a second; Ctrl-C stops after the current block, all rows written.\n"
                   "Examples:\n  midair sweep --v0 50 --angle 1:89:500 --k 1e-4:1e-2:500:log > surface.csv\n"
                   "  midair sweep --v0 10:80:8 --angle 45 --k 0.000625 --model exact\n");

    auto* contour = app.add_subcommand("contour", "the (theta0, k) pairs that give a range at fixed V0 (Figure 5's intersection)");
    contour->add_option("--range", range_text, "target range L, m (> 0)")->required();
    contour->add_option("--v0", la.v0, "launch speed V0, m/s")->required();
    contour->add_option("--angle", contour_angles, "angles A0:A1[:count] in degrees (default count 50)")->required();
    contour->add_option("--g", la.g, "gravity, m/s^2 (default 9.81)");
    contour->add_option("--model", la.model, "analytic (default) | exact | rk4 | parabolic");
    contour->add_option("--format", format_cont, "csv (default) | json");
    contour->footer("Angles where even k = 0 falls short are left out of the CSV (null in JSON).\nExamples:\n"
                    "  midair contour --range 130 --v0 50 --angle 10:80:15\n");

    auto* nomogram = app.add_subcommand("nomogram", "the data of Figure 7: (L_max, theta_opt) for seven k lines and eight speeds");
    nomogram->add_option("--model", model_nomo, "analytic (default, as the paper) | exact | rk4");
    nomogram->add_option("--format", format_nomo, "text (default) | csv | json");
    nomogram->footer("Examples:\n  midair nomogram\n  midair nomogram --model exact --format csv\n");

    std::string plot_kind, plot_models = "exact,analytic", plot_out, plot_range, plot_v0s, plot_angles;
    bool plot_asymptote = false;
    auto* plotc = app.add_subcommand("plot", "draw trajectory | height-time | range-angle for one or more launches (gnuplot)");
    plotc->add_option("kind", plot_kind, "trajectory (y(x)) | height-time (y(t)) | range-angle (L(theta0))")->required();
    add_launch_options(plotc, la, true, Need::optional);
    plotc->remove_option(plotc->get_option("--v0"));
    plotc->remove_option(plotc->get_option("--angle"));
    plotc->remove_option(plotc->get_option("--model"));
    plotc->add_option("--v0", plot_v0s, "launch speed(s), m/s, comma-separated")->required();
    plotc->add_option("--angle", plot_angles, "launch angle(s), degrees, comma-separated (not for range-angle)");
    plotc->add_option("--models", plot_models, "comma-separated models: exact, analytic, parabolic, rk4 (default exact,analytic)");
    plotc->add_option("-o,--output", plot_out, "output file: .svg, .png or .pdf (script .gp and data .dat beside it)")->required();
    plotc->add_flag("--asymptote", plot_asymptote, "trajectory: draw the vertical asymptote x_as of formula (7)");
    plotc->add_option("--range", plot_range, "range-angle: a horizontal line at this range and its two angles marked");
    plotc->footer("Exact solution as a solid black line, the formulas as a red dotted line (the paper's convention).\n"
                  "Examples:\n  midair plot trajectory --v0 55 --angle 20,45,70 --ball baseball -o baseball.svg\n"
                  "  midair plot trajectory --v0 80 --angle 45 --ball shuttlecock --models exact,analytic,parabolic --asymptote -o s.png\n"
                  "  midair plot height-time --v0 70 --angle 45 --ball tennis -o yt.pdf\n"
                  "  midair plot range-angle --v0 70 --ball tennis --range 60 -o L.svg\n");

    LaunchArgs air_args;
    std::string format_air = "text";
    std::string fit_data, fit_g = "9.81", format_fit = "text";
    bool fit_height = false;
    auto* fitc = app.add_subcommand("fit", "fit v0, angle and k (and the launch height) to measured points of a flight, exact model");
    fitc->add_option("--data", fit_data, "CSV file: header row t,x,y or x,y, then one point per line (m, s; x and t from the launch)")->required();
    fitc->add_flag("--fit-height", fit_height, "also fit the launch height (else the launch is at y = 0)");
    fitc->add_option("--g", fit_g, "gravity g, m/s^2 (default 9.81)");
    fitc->add_option("--format", format_fit, "text (default) | json");
    fitc->footer("Exit status 1 (and a reason) when the data cannot determine the parameters.\nExamples:\n"
                 "  midair fit --data throw.csv\n  midair fit --data video_points.csv --fit-height --format json\n");

    auto* airc = app.add_subcommand("air", "air density and kinematic viscosity: standard atmosphere or from the weather");
    add_air_options(airc, air_args);
    airc->add_option("--format", format_air, "text (default) | json (SI: density kg/m^3, kinematic_viscosity m^2/s)");
    add_units(airc);
    airc->footer("Examples:\n  midair air --altitude 1200\n  midair air --temperature 30 --pressure 87520 --humidity 40 --format json\n"
                 "  midair solve --v0 40 --angle 30 --ball baseball-mlb --altitude 1600   # Denver\n");

    std::string balls_rho, balls_g = "9.81", format_balls = "text";
    auto* ballsc = app.add_subcommand("balls", "list the ball presets with k and V_term (data/balls.csv, sources cited)");
    ballsc->add_option("--rho", balls_rho, "air density for k, kg/m^3 (default 1.225)");
    ballsc->add_option("--g", balls_g, "gravity, m/s^2 (default 9.81)");
    ballsc->add_option("--format", format_balls, "text (default) | json | csv (SI)");
    add_units(ballsc);
    ballsc->footer("Examples:\n  midair balls\n  midair balls --rho 1.0 --format csv\n  midair solve --v0 30 --angle 40 --ball soccer\n");

    auto* paper = app.add_subcommand("paper", "reproduce the paper's Table 1 and its single-number checks");
    paper->add_option("--format", format_paper, "text (default) | markdown | json");
    std::string figures_dir;
    paper->add_option("--figures", figures_dir, "also write Figures 2-8 (SVG, PNG, data, gnuplot script) into this directory");
    paper->footer("Examples:\n  midair paper\n  midair paper --format markdown > table1.md\n  midair paper --format json\n");

    std::string sub_name = "midair";
    auto is_subcommand = [&](const std::string& name) {
        for (auto* sc : app.get_subcommands({})) if (sc->check_name(name)) return true;
        return false;
    };
    if (argc > 1 && argv[1][0] != '-' && !is_subcommand(argv[1])) {
        std::fprintf(stderr, "midair: unknown subcommand '%s': must be one of solve, compare, trajectory, optimal, angles, inverse, sweep, contour, nomogram, plot, balls, air, paper (see 'midair --help')\n", argv[1]);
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
        auto model_of = [](const std::string& name) {
            auto m = midair::parse_model(name);
            if (!m) throw UsageError{fmt::format("--model = '{}': unknown model; must be one of analytic, exact, rk4, parabolic", name)};
            return *m;
        };
        for (auto* sub : {solve, compare, traj, optimal, angles, inverse, airc, ballsc})
            if (sub->parsed()) {
                sub_name = "midair " + sub->get_name();
                units.imperial = format_choice("--units", units_text, {"si", "imperial"}) == "imperial";
            }
        if (fitc->parsed()) {
            sub_name = "midair fit";
            format_choice("--format", format_fit, {"text", "json"});
            out = run_fit(fit_data, fit_height, fit_g, format_fit);
        } else if (airc->parsed()) {
            sub_name = "midair air";
            format_choice("--format", format_air, {"text", "json"});
            auto air = parse_air(air_args);
            if (!air) throw UsageError{"give --altitude, or --temperature and --pressure (and --humidity)"};
            if (format_air == "json")
                out = json{{"density", air->density}, {"kinematic_viscosity", air->kinematic_viscosity}, {"temperature", air->temperature},
                           {"pressure", air->pressure}}.dump(2) + "\n";
            else if (units.imperial)
                out = fmt::format("  density              {:.6g} lb/ft^3 ({:.6g} kg/m^3)\n  kinematic viscosity  {:.6g} ft^2/s\n"
                                  "  temperature          {:.2f} F\n  pressure             {:.4f} inHg\n",
                                  air->density / 16.01846337396014, air->density, air->kinematic_viscosity / (0.3048 * 0.3048),
                                  (air->temperature - 273.15) * 9 / 5 + 32, air->pressure / 3386.389);
            else
                out = fmt::format("  density              {:.6g} kg/m^3\n  kinematic viscosity  {:.6g} m^2/s\n"
                                  "  temperature          {:.2f} K\n  pressure             {:.1f} Pa\n",
                                  air->density, air->kinematic_viscosity, air->temperature, air->pressure);
        } else if (ballsc->parsed()) {
            sub_name = "midair balls";
            format_choice("--format", format_balls, {"text", "json", "csv"});
            double rho = balls_rho.empty() ? midair::standard_air_density : parse_number("--rho", balls_rho, "a finite number > 0 (kg/m^3)");
            double g = parse_number("--g", balls_g, "a finite number in (0, 1e4] (m/s^2)");
            if (!(rho > 0 && std::isfinite(rho))) throw UsageError{fmt::format("--rho = {}: must be a finite number > 0 (kg/m^3)", balls_rho)};
            if (!(g > 0 && g <= 1e4)) throw UsageError{fmt::format("--g = {}: must be a finite number in (0, 1e4] (m/s^2)", balls_g)};
            json arr = json::array();
            std::string txt = units.imperial
                                  ? fmt::format("{:<18}{:>9}{:>10}{:>7}{:>12}{:>9}  {}\n", "name", "mass oz", "diam in", "c_d", "k s^2/m^2", "Vt mph", "source")
                                  : fmt::format("{:<18}{:>9}{:>10}{:>7}{:>12}{:>9}  {}\n", "name", "mass kg", "diam m", "c_d", "k s^2/m^2", "V_term", "source");
            std::string csv = "name,mass,diameter,cd,k,vterm,source,note\n";
            for (const auto& b : midair::ball_presets()) {
                arr.push_back({{"name", b.name}, {"k", b.k}, {"vterm", 1 / std::sqrt(b.k)}, {"source", b.note}, {"paper_preset", true}});
                txt += fmt::format("{:<18}{:>9}{:>10}{:>7}{:>12.6g}{:>9.2f}  {}\n", b.name, "-", "-", "-", b.k, units.spd(1 / std::sqrt(b.k)), b.note);
                csv += fmt::format("{},,,,{},{},{},paper preset\n", b.name, b.k, 1 / std::sqrt(b.k), b.note);
            }
            for (const auto& b : midair::balls()) {
                double k = b.k(rho, g);
                arr.push_back({{"name", b.name}, {"mass", b.mass}, {"diameter", b.diameter}, {"cd", b.cd}, {"k", k},
                               {"vterm", 1 / std::sqrt(k)}, {"source", b.source}, {"note", b.note}, {"paper_preset", false}});
                if (units.imperial)
                    txt += fmt::format("{:<18}{:>9.4g}{:>10.4g}{:>7.2f}{:>12.6g}{:>9.2f}  {}\n", b.name, b.mass / 0.028349523125, b.diameter / 0.0254, b.cd, k,
                                       units.spd(1 / std::sqrt(k)), b.source);
                else
                    txt += fmt::format("{:<18}{:>9.4g}{:>10.4g}{:>7.2f}{:>12.6g}{:>9.2f}  {}\n", b.name, b.mass, b.diameter, b.cd, k, 1 / std::sqrt(k), b.source);
                csv += fmt::format("{},{},{},{},{},{},{},{}\n", b.name, b.mass, b.diameter, b.cd, k, 1 / std::sqrt(k), b.source, b.note);
            }
            if (format_balls == "json") out = json{{"rho", rho}, {"g", g}, {"balls", arr}}.dump(2) + "\n";
            else if (format_balls == "csv") out = csv;
            else out = txt + fmt::format("\nk at rho = {} kg/m^3, g = {} m/s^2; c_d constant (quadratic drag). References in data/balls.csv.\n", rho, g);
        } else if (plotc->parsed()) {
            sub_name = "midair plot";
            format_choice("kind", plot_kind, {"trajectory", "height-time", "range-angle"});
            auto ext = std::filesystem::path(plot_out).extension().string();
            if (ext != ".svg" && ext != ".png" && ext != ".pdf")
                throw UsageError{fmt::format("--output = '{}': must end in .svg, .png or .pdf", plot_out)};
            std::vector<midair::Model> models;
            {
                std::stringstream ms(plot_models);
                std::string name;
                while (std::getline(ms, name, ',')) {
                    auto m = midair::parse_model(name);
                    if (!m) throw UsageError{fmt::format("--models = '{}': unknown model '{}'; must be among exact, analytic, parabolic, rk4", plot_models, name)};
                    models.push_back(*m);
                }
            }
            auto split = [](const std::string& t) {
                std::vector<std::string> v;
                std::stringstream ss(t);
                std::string x;
                while (std::getline(ss, x, ',')) v.push_back(x);
                return v;
            };
            bool ra = plot_kind == "range-angle";
            if (!ra && plot_angles.empty()) throw UsageError{"--angle is required for " + plot_kind};
            if (ra && !plot_angles.empty()) throw UsageError{fmt::format("--angle = {}: range-angle sweeps the angle itself; give none", plot_angles)};
            std::optional<double> hline;
            if (!plot_range.empty()) {
                double r = parse_range(plot_range);
                if (!ra) throw UsageError{"--range: only for range-angle"};
                hline = r;
            }
            midair::plot::Panel panel;
            std::vector<std::pair<double, std::string>> vlines;
            midair::plot::Series marks{"angles for the range", "points pt 7 ps 1.5 lc rgb '#1f5fbf'", {}};
            for (const auto& v0s : split(plot_v0s))
                for (const auto& as : ra ? std::vector<std::string>{"45"} : split(plot_angles)) {
                    LaunchArgs one = la;
                    one.v0 = v0s;
                    one.angle = as;
                    auto p = parse_launch(one, true);
                    for (auto m : models) {
                        std::string label = fmt::format("{} V0 = {:g}{}", midair::to_string(m), p.launch.v0, ra ? "" : fmt::format(", {:g}°", p.launch.angle_deg));
                        if (ra) {
                            panel.series.push_back(midair::figures::range_angle(p.launch, m, p.options, 1, label));
                            if (hline) {
                                auto a = midair::angles_for_range(*hline, p.launch, m, p.options);
                                if (a.reachable) marks.rows.push_back({a.low, *hline}), marks.rows.push_back({a.high, *hline});
                            }
                        } else {
                            panel.series.push_back(midair::figures::trajectory(p.launch, m, p.options, plot_kind == "height-time", label));
                        }
                    }
                    if (plot_asymptote && plot_kind == "trajectory" && p.launch.k > 0)
                        panel.vlines.push_back({*midair::solve_analytic(p.launch).asymptote_x, "x_{as}"});
                }
            if (!marks.rows.empty()) panel.series.push_back(marks);
            panel.hline = hline;
            panel.xlabel = ra ? "launch angle θ0, degrees" : plot_kind == "height-time" ? "time t, s" : "distance x, m";
            panel.ylabel = ra ? "range L, m" : "height y, m";
            panel.extra = ra ? "set xrange [0:90]\nset yrange [0:*]\n" : "set yrange [0:*]\n";
            if (midair::plot::find_gnuplot().empty()) throw ToolMissing{midair::plot::missing_gnuplot_message()};
            std::filesystem::path outp(plot_out);
            std::string dir = outp.has_parent_path() ? outp.parent_path().string() : ".";
            midair::plot::Figure fig{outp.stem().string(),
                                     ra ? "Range L(θ0)" : plot_kind == "height-time" ? "Height y(t)" : "Trajectory y(x)", {panel}};
            std::string err = midair::plot::render(fig, dir, {outp.filename().string()});
            if (!err.empty()) throw ToolMissing{err};
            out = fmt::format("wrote {} (script {}.gp, data {}.dat)\n", plot_out, (std::filesystem::path(dir) / fig.name).string(),
                              (std::filesystem::path(dir) / fig.name).string());
        } else if (optimal->parsed()) {
            sub_name = "midair optimal";
            format_choice("--format", format_opt, {"text", "json"});
            out = run_optimal(parse_launch(la, true), format_opt);
        } else if (angles->parsed()) {
            sub_name = "midair angles";
            format_choice("--format", format_ang, {"text", "json"});
            double range = parse_range(range_text);
            out = run_angles(parse_launch(la, true), range, format_ang);
        } else if (inverse->parsed()) {
            sub_name = "midair inverse";
            format_choice("--format", format_inv, {"text", "json"});
            double range = parse_range(range_text);
            out = run_inverse(parse_launch(la, true, false), la, range, format_inv);
        } else if (sweepc->parsed()) {
            sub_name = "midair sweep";
            format_choice("--format", format_sweep, {"csv", "json"});
            midair::SweepSpec spec;
            spec.v0 = parse_axis("--v0", sw_v0, "a finite number in (0, 1e6] (m/s)");
            spec.angle = parse_axis("--angle", sw_angle, "a number in (0, 90] (degrees)");
            spec.k = parse_axis("--k", sw_k, "a finite number >= 0 (s^2/m^2)");
            spec.g = parse_number("--g", sw_g, "a finite number in (0, 1e4] (m/s^2)");
            spec.model = model_of(la.model);
            spec.options.rk4_step = parse_number("--step", la.step, "a number in (0, 1] (s)");
            if (!(spec.options.rk4_step > 0 && spec.options.rk4_step <= 1))
                throw UsageError{fmt::format("--step = {}: must be a number in (0, 1] (s)", la.step)};
            double th = parse_number("--threads", threads_text, "a whole number in [0, 256]");
            if (!(th >= 0 && th <= 256 && th == std::floor(th)))
                throw UsageError{fmt::format("--threads = {}: must be a whole number in [0, 256]", threads_text)};
            return run_sweep(spec, format_sweep, unsigned(th));
        } else if (contour->parsed()) {
            sub_name = "midair contour";
            format_choice("--format", format_cont, {"csv", "json"});
            double range = parse_range(range_text);
            std::string spec = contour_angles;
            if (std::count(spec.begin(), spec.end(), ':') == 1) spec += ":50";
            auto ax = parse_axis("--angle", spec, "a number in (0, 90] (degrees)");
            for (double a : {ax.start, ax.stop})
                if (!(a > 0 && a <= 90)) throw UsageError{fmt::format("--angle = {}: angles must be in (0, 90] (degrees)", contour_angles)};
            LaunchArgs cl = la;
            cl.angle = "45";
            cl.k = "0";
            auto p = parse_launch(cl, true);
            out = run_contour(p, range, ax, format_cont);
        } else if (nomogram->parsed()) {
            sub_name = "midair nomogram";
            format_choice("--format", format_nomo, {"text", "csv", "json"});
            out = run_nomogram(model_of(model_nomo), format_nomo);
        } else if (solve->parsed()) {
            sub_name = "midair solve";
            format_choice("--format", format_solve, {"text", "json"});
            out = run_solve(parse_launch(la, true), format_solve, solve_check);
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
            if (!figures_dir.empty()) {
                if (midair::plot::find_gnuplot().empty()) throw ToolMissing{midair::plot::missing_gnuplot_message()};
                for (const auto& fig : midair::figures::paper_figures()) {
                    std::string err = midair::plot::render(fig, figures_dir, {fig.name + ".svg", fig.name + ".png"});
                    if (!err.empty()) throw ToolMissing{err};
                }
            }
            out = run_paper(format_paper);
        }
    } catch (const UsageError& e) {
        std::fprintf(stderr, "%s: %s\n", sub_name.c_str(), e.message.c_str());
        return 2;
    } catch (const ToolMissing& e) {
        std::fprintf(stderr, "%s: %s\n", sub_name.c_str(), e.message.c_str());
        return 1;
    } catch (const Unreachable& e) {
        std::fwrite(e.json.data(), 1, e.json.size(), stdout);
        std::fprintf(stderr, "%s: %s\n", sub_name.c_str(), e.message.c_str());
        return 1;
    } catch (const midair::invalid_input& e) {
        // an option's check that only the model can make (the rk4 step's stability limit)
        const std::string option = e.parameter() == "height" ? height_option_given : "--" + e.parameter();
        std::fprintf(stderr, "%s: %s = %s: must be %s\n", sub_name.c_str(), option.c_str(), e.value().c_str(), e.valid_range().c_str());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: internal error: %s\n", sub_name.c_str(), e.what());
        return 1;
    }
    std::fwrite(out.data(), 1, out.size(), stdout);
    return 0;
}
