#include "midair/throw.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "midair/balls.hpp"
#include "midair/drag.hpp"

namespace midair {
namespace {

// The valid ranges, as every message states them (midair/launch.hpp).
constexpr const char* v0_range = domain::v0;
constexpr const char* angle_range = domain::angle;
constexpr const char* g_range = domain::g;
constexpr const char* height_range = domain::height;
constexpr const char* wind_range = domain::wind;
constexpr const char* k_range = domain::k;

/// An error about a relation between inputs (two drag specifications, a missing partner)
/// or a choice: a complete line, the names already spelled by the front end's Spelling.
[[noreturn]] void relation(std::string parameter, std::string value, const std::string& message) {
    throw invalid_input(std::move(parameter), std::move(value), "", message);
}

struct Reader {
    const ThrowInput& in;
    std::string name(std::string_view canonical) const { return spell(canonical, in.spelling); }
    double quantity(const std::string& text, Dimension d, std::string_view canonical, std::string_view range) const {
        return parse_quantity(text, d, in.units, canonical, range, in.spelling);
    }
    /// a value outside its range: the input as typed
    [[noreturn]] void out_of_range(std::string_view canonical, const std::string& text, std::string_view range) const {
        throw invalid_input(std::string(canonical), text, std::string(range), input_message(name(canonical), text, range));
    }
};

}  // namespace

double read_input(std::string_view canonical, const std::string& text, UnitSystem units, Spelling spelling) {
    ThrowInput in;
    in.units = units;
    in.spelling = spelling;
    const Reader r{in};
    struct Rule {
        std::string_view name;
        Dimension dimension;
        const char* range;
        bool (*ok)(double);
    };
    static constexpr Rule rules[] = {
        {"range", Dimension::length, domain::range, [](double v) { return v > 0 && std::isfinite(v); }},
        {"g", Dimension::acceleration, domain::g, [](double v) { return v >= min_gravity && v <= 1e4; }},
        {"rho", Dimension::density, "a finite number > 0 (kg/m^3)", [](double v) { return v > 0 && std::isfinite(v); }},
        {"step", Dimension::time, domain::step, [](double v) { return v > 0 && v <= 1; }},
    };
    for (const auto& rule : rules)
        if (rule.name == canonical) {
            const double v = r.quantity(text, rule.dimension, canonical, rule.range);
            if (!rule.ok(v)) r.out_of_range(canonical, text, rule.range);
            return v;
        }
    throw invalid_input(std::string(canonical), text, "range, g, rho or step (read_input)");
}

std::string describe(Model m) {
    switch (m) {
        case Model::analytic: return "analytic: Chudinov's formulas (4)-(8)";
        case Model::exact: return "exact: quadratures (3) of system (1)";
        case Model::rk4: return "rk4: fixed-step Runge-Kutta on system (1)";
        case Model::parabolic: return "parabolic: no drag, formulas (10)";
    }
    return "";
}

std::string describe(Model m, const Launch& l) {
    if (m == Model::exact && l.k > 0 && (l.wind != 0 || l.angle_deg <= 0))
        return "exact: system (1) in Cartesian form, Dormand-Prince 5(4) at 1e-14 (wind or a launch at or below the horizon)";
    return describe(m);
}

std::optional<Air> resolve_air(const ThrowInput& in) {
    const Reader r{in};
    const bool weather = in.temperature || in.pressure || in.humidity;
    if (in.altitude && weather)
        relation("altitude", *in.altitude,
                 fmt::format("{} and {}/{}/{}: give the air one way, not two", r.name("altitude"), r.name("temperature"), r.name("pressure"),
                             r.name("humidity")));
    auto checked = [&](const char* canonical, const std::string& text, Dimension d, const char* range, double lo, double hi) {
        double v = r.quantity(text, d, canonical, range);
        if (!(v >= lo && v <= hi)) r.out_of_range(canonical, text, range);
        return v;
    };
    if (in.altitude) return standard_atmosphere(checked("altitude", *in.altitude, Dimension::length, "a number in [0, 11000] (m)", 0, 11000));
    if (!weather) return std::nullopt;
    if (!in.temperature || !in.pressure) {
        const char* missing = !in.temperature ? "temperature" : "pressure";
        relation(missing, "", fmt::format("{} is missing: {} and {} go together", r.name(missing), r.name("temperature"), r.name("pressure")));
    }
    const double rh = in.humidity ? checked("humidity", *in.humidity, Dimension::percent, "a number in [0, 100] (%)", 0, 100) : 0;
    const double tc = checked("temperature", *in.temperature, Dimension::temperature, "a number in [-50, 60] (deg C)", -50, 60);
    const double p = checked("pressure", *in.pressure, Dimension::pressure, "a number in [10000, 120000] (Pa)", 1e4, 1.2e5);
    return humid_air(tc, p, rh / 100);
}

Throw resolve(const ThrowInput& in, const ThrowRules& rules) {
    const Reader r{in};
    Throw t;
    t.input = in;
    Launch& l = t.launch;
    auto required = [&](const ThrowInput::Text& v, const char* canonical) {
        if (!v) relation(canonical, "", fmt::format("{} is required", r.name(canonical)));
    };
    if (rules.need_v0) required(in.v0, "v0");
    if (rules.need_angle) required(in.angle, "angle");
    t.v0_given = in.v0.has_value();
    t.angle_given = in.angle.has_value();

    l.v0 = in.v0 ? r.quantity(*in.v0, Dimension::speed, "v0", v0_range) : 1.0;
    l.angle_deg = in.angle ? r.quantity(*in.angle, Dimension::angle, "angle", angle_range) : 45.0;
    l.g = in.g ? r.quantity(*in.g, Dimension::acceleration, "g", g_range) : 9.81;
    if (in.height) l.height = r.quantity(*in.height, Dimension::length, "height", height_range);
    if (in.landing_height) {
        // the library takes the launch height above the landing level: heights in the
        // output are measured from the landing level (max_height is the apex above it)
        const double land = r.quantity(*in.landing_height, Dimension::length, "landing_height", height_range);
        auto in_range = [](double h) { return std::fabs(h) <= 1e6 && (h == 0 || std::fabs(h) >= min_height); };
        if (!in_range(land)) r.out_of_range("landing_height", *in.landing_height, height_range);
        if (in.height && !in_range(l.height)) r.out_of_range("height", *in.height, height_range);
        l.height -= land;
        t.height_parameter = in.height ? "height minus landing_height" : "landing_height";
    }
    if (in.wind) l.wind = r.quantity(*in.wind, Dimension::speed, "wind", wind_range);

    // drag: exactly one specification
    std::vector<std::string> given;
    if (in.k) given.push_back(r.name("k"));
    if (in.vterm) given.push_back(r.name("vterm"));
    if (in.ball) given.push_back(r.name("ball"));
    const bool physical = in.mass || in.diameter || in.cd;
    if (physical) given.push_back(fmt::format("{}/{}/{}", r.name("mass"), r.name("diameter"), r.name("cd")));
    if (given.size() > 1) relation("k", "", fmt::format("{} and {}: give one drag specification, not two", given[0], given[1]));
    if (given.empty() && rules.need_drag)
        relation("k", "",
                 fmt::format("missing drag: give one of {} K, {} VT, {} NAME, or {} M {} D {} CD", r.name("k"), r.name("vterm"), r.name("ball"),
                             r.name("mass"), r.name("diameter"), r.name("cd")));
    t.drag_given = !given.empty();
    if (in.rho && !physical && !in.ball)
        relation("rho", *in.rho,
                 fmt::format("{} = {}: only used with {}, {} and {}, or a physical {} preset", r.name("rho"), *in.rho, r.name("mass"),
                             r.name("diameter"), r.name("cd"), r.name("ball")));
    const auto air = resolve_air(in);
    if (air && in.rho)
        relation("rho", *in.rho, fmt::format("{} = {} and the air options: give the air density one way, not two", r.name("rho"), *in.rho));
    if (air && !physical && (!in.ball || find_ball(*in.ball)))
        relation("altitude", "",
                 fmt::format("{}/{}/{}: only used with {}, {} and {}, or a physical {} preset", r.name("altitude"), r.name("temperature"),
                             r.name("pressure"), r.name("mass"), r.name("diameter"), r.name("cd"), r.name("ball")));
    auto g_checked = [&] {  // physical drag divides by g: name g before k
        if (!(l.g >= min_gravity && l.g <= 1e4)) r.out_of_range("g", in.g ? *in.g : format_value(l.g), g_range);
    };
    auto rho_of = [&] {
        if (air) return air->density;
        return in.rho ? read_input("rho", *in.rho, in.units, in.spelling) : standard_air_density;
    };
    auto viscosity = [&](double rho) {
        // dry sea-level air scaled to the density when only rho is given
        return air ? air->kinematic_viscosity : standard_atmosphere(0).kinematic_viscosity * standard_air_density / rho;
    };
    DragProvenance& d = t.drag;
    if (given.empty()) {
        d.parameter = "k";
    } else if (in.k) {
        l.k = r.quantity(*in.k, Dimension::drag, "k", k_range);
        d.source = DragProvenance::Source::k;
        d.parameter = "k";
    } else if (in.vterm) {
        const char* range = "a finite number > 0 (m/s)";
        double vt = r.quantity(*in.vterm, Dimension::speed, "vterm", range);
        if (!(vt > 0 && std::isfinite(vt))) r.out_of_range("vterm", *in.vterm, range);
        l.k = k_from_terminal_speed(vt);
        d.source = DragProvenance::Source::vterm;
        d.parameter = "vterm";
        d.note = fmt::format("from V_term = {} m/s", *in.vterm);
    } else if (in.ball) {
        d.parameter = "ball";
        if (auto b = find_ball(*in.ball)) {
            if (in.rho)
                relation("rho", *in.rho,
                         fmt::format("{} = {}: the paper's presets have a fixed k; use a physical preset (midair balls)", r.name("rho"), *in.rho));
            l.k = b->k;
            d.source = DragProvenance::Source::paper_ball;
            d.note = fmt::format("{} preset", b->name);
        } else if (auto sb = find_sports_ball(*in.ball)) {
            const double rho = rho_of();
            g_checked();
            l.k = sb->k(rho, l.g);
            d.source = DragProvenance::Source::sports_ball;
            d.diameter = sb->diameter;
            d.rho = rho;
            d.kinematic_viscosity = viscosity(rho);
            d.note = fmt::format("{}: m = {} kg, d = {} m, c_d = {}, rho = {:.5g} kg/m^3", sb->name, sb->mass, sb->diameter, sb->cd, rho);
        } else {
            relation("ball", *in.ball,
                     fmt::format("{} = '{}': unknown ball; must be one of {} (midair balls lists them)", r.name("ball"), *in.ball, ball_names()));
        }
    } else {
        for (auto [name, val] : {std::pair{"mass", &in.mass}, {"diameter", &in.diameter}, {"cd", &in.cd}})
            if (!*val)
                relation(name, "",
                         fmt::format("{} is missing: {}, {} and {} go together", r.name(name), r.name("mass"), r.name("diameter"), r.name("cd")));
        const double rho = rho_of();
        auto positive = [&](const char* canonical, const std::string& text, Dimension dim, const char* range) {
            double v = r.quantity(text, dim, canonical, range);
            if (!(v > 0 && std::isfinite(v))) r.out_of_range(canonical, text, range);
            return v;
        };
        const double m = positive("mass", *in.mass, Dimension::mass, "a finite number > 0 (kg)");
        const double dia = positive("diameter", *in.diameter, Dimension::length, "a finite number > 0 (m)");
        const double cd = positive("cd", *in.cd, Dimension::none, "a finite number > 0");
        g_checked();
        l.k = k_from_physical(m, dia, cd, rho, l.g);
        d.source = DragProvenance::Source::physical;
        d.parameter = "mass";
        d.diameter = dia;
        d.rho = rho;
        d.kinematic_viscosity = viscosity(rho);
        d.note = fmt::format("from m = {} kg, d = {} m, c_d = {}, rho = {:.5g} kg/m^3", *in.mass, *in.diameter, *in.cd, rho);
    }
    d.air = air;
    if (in.model) {
        auto m = parse_model(*in.model);
        if (!m)
            relation("model", *in.model,
                     fmt::format("{} = '{}': unknown model; must be one of analytic, exact, rk4, parabolic", r.name("model"), *in.model));
        t.model = *m;
    }
    if (in.step) t.options.rk4_step = read_input("step", *in.step, in.units, in.spelling);
    try {
        validate(l);
    } catch (const invalid_input& e) {
        throw t.explain(e);
    }
    return t;
}

invalid_input Throw::explain(const invalid_input& e) const {
    // an error that already names the input the user's way passes unchanged
    if (e.complete_message()) return e;
    const Reader r{input};
    const std::string& p = e.parameter();
    auto typed = [&](const ThrowInput::Text& text) { return text ? *text : e.value(); };
    std::string name, value = e.value(), range = e.valid_range();
    if (p == "k") {
        name = r.name(drag.parameter);
        if (drag.source == DragProvenance::Source::k) {
            value = typed(input.k);
        } else if (drag.source != DragProvenance::Source::none) {
            const ThrowInput::Text& src = drag.source == DragProvenance::Source::vterm ? input.vterm
                                          : drag.source == DragProvenance::Source::physical ? input.mass
                                                                                              : input.ball;
            value = typed(src);
            range = fmt::format("such that k = {} s^2/m^2 is {}", e.value(), e.valid_range());
            if (drag.source == DragProvenance::Source::physical) {
                name = r.name("mass") + "/" + r.name("diameter") + "/" + r.name("cd");
                value = fmt::format("{}/{}/{}", *input.mass, *input.diameter, *input.cd);
                range = fmt::format("values that give k = rho c_d (pi d^2/4) / (2 m g) {} (here k = {})", e.valid_range(), e.value());
            } else if (drag.source == DragProvenance::Source::vterm) {
                range = fmt::format("a speed that gives k = 1/V_term^2 {} (here k = {})", e.valid_range(), e.value());
            }
        }
    } else if (p == "height") {
        if (height_parameter == "height") {
            name = r.name("height"), value = typed(input.height);
        } else if (height_parameter == "landing_height") {
            name = r.name("landing_height") + " (as the launch height above it)", value = typed(input.landing_height);
        } else {
            name = r.name("height") + " minus " + r.name("landing_height");
            value = fmt::format("{} - {}", *input.height, *input.landing_height);
        }
    } else {
        name = r.name(p);
        if (p == "v0" && v0_given) value = *input.v0;
        else if (p == "angle" && angle_given) value = *input.angle;
        else if (p == "g" && input.g) value = *input.g;
        else if (p == "wind" && input.wind) value = *input.wind;
        else if (p == "step" && input.step) value = *input.step;
    }
    std::string message = fmt::format("{} = {}: must be {}", name, value, range);
    if (name.find(' ') == std::string::npos) message = input_message(name, value, range);
    return invalid_input(p, value, range, message);
}

}  // namespace midair
