// sweep, contour, nomogram: tables over parameters.
#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <sstream>

#include "command.hpp"

namespace midair::cli {
namespace {

std::atomic<bool> interrupted{false};
extern "C" void on_sigint(int) { interrupted = true; }

/// Largest grid `sweep` accepts: 1e8 points (it streams, so memory stays bounded; this
/// bounds the time: about a minute of analytic evaluation and ten of CSV formatting here).
constexpr double max_sweep_points = 1e8;
/// One grammar for every grid axis (sweep, contour): a value, or start:stop:count[:log]
/// (count in [1, 100000]; log: geometric spacing, start and stop > 0). Values may carry units.
Axis parse_axis(const std::string& option, const std::string& text, Dimension d, const std::string& range) {
    std::vector<std::string> parts;
    std::stringstream ss(text);
    for (std::string part; std::getline(ss, part, ':');) parts.push_back(part);
    if (!text.empty() && text.back() == ':') parts.push_back("");
    const std::string canonical = option.substr(2);
    Axis a;
    if (parts.size() <= 1) {
        a.start = a.stop = parse_quantity(text, d, UnitSystem::si, canonical, range);
        return a;
    }
    const bool log = parts.back() == "log";
    if (log) parts.pop_back();
    if (parts.size() != 3) throw UsageError{fmt::format("{} = '{}': must be a number or start:stop:count[:log]", option, text)};
    const double start = parse_quantity(parts[0], d, UnitSystem::si, canonical, range);
    const double stop = parse_quantity(parts[1], d, UnitSystem::si, canonical, range);
    const double count = parse_number(parts[2], canonical, fmt::format("a whole number in [1, {}]", max_axis_count));
    return make_axis(canonical, start, stop, count, log, text, Spelling::cli);
}

std::string csv_row(const SweepPoint& pt) {
    const auto& c = pt.result;
    const std::string as = c.asymptote_x ? fmt::format("{}", *c.asymptote_x) : "";
    return fmt::format("{},{},{},{},{},{},{},{},{},{}\n", pt.launch.v0, pt.launch.angle_deg, pt.launch.k, c.range, c.apex_x, c.max_height,
                       c.flight_time, c.ascent_time, c.impact_angle, as);
}

int run_sweep(const SweepSpec& spec, const std::string& format, unsigned threads, Context& ctx) {
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t done = 0;
    const std::size_t total = spec.size();
    bool progress_shown = false;
    interrupted = false;
    auto previous = std::signal(SIGINT, on_sigint);
    const bool js = format == "json";
    const std::string head = js ? "{\"columns\":[\"v0\",\"angle\",\"k\",\"range\",\"apex_x\",\"max_height\",\"flight_time\",\"ascent_time\","
                                  "\"impact_angle\",\"asymptote_x\"],\"model\":\"" +
                                      std::string(to_string(spec.model)) + "\",\"rows\":[\n"
                                : "v0,angle,k,range,apex_x,max_height,flight_time,ascent_time,impact_angle,asymptote_x\n";
    // the header goes out with the first block: sweep() validates the grid before that, so
    // an invalid grid leaves stdout empty (the error is reported by the caller)
    try {
        sweep(spec, threads, [&](std::span<const SweepPoint> block) {
            std::string out = done == 0 ? head : "";
            out.reserve(block.size() * 160);
            for (const auto& pt : block) {
                if (js) {
                    json row = json::array({pt.launch.v0, pt.launch.angle_deg, pt.launch.k, pt.result.range, pt.result.apex_x, pt.result.max_height,
                                            pt.result.flight_time, pt.result.ascent_time, pt.result.impact_angle,
                                            pt.result.asymptote_x ? json(*pt.result.asymptote_x) : json(nullptr)});
                    out += (done || &pt != block.data() ? "," : "") + row.dump() + "\n";
                } else {
                    out += csv_row(pt);
                }
            }
            ctx.out << out;
            done += block.size();
            const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (ctx.err_is_terminal && el > 1.0) {
                const int pct = int(100.0 * double(done) / double(total));
                ctx.err << fmt::format("\rsweep [{:<25}] {:3}% {}/{} points, {:.1f} s", std::string(pct / 4, '#'), pct, done, total, el);
                progress_shown = true;
            }
            return !interrupted.load();
        });
    } catch (...) {
        std::signal(SIGINT, previous);
        throw;
    }
    std::signal(SIGINT, previous);
    if (js) ctx.out << "]}\n";
    ctx.out.flush();
    if (progress_shown) ctx.err << "\n";
    if (interrupted) {
        ctx.err << fmt::format("midair sweep: interrupted after {} of {} points (all of them written)\n", done, total);
        return 130;
    }
    return 0;
}

std::string run_contour(const Throw& t, double range, const Axis& angles, const std::string& format, Context& ctx) {
    Progress progress(ctx, "contour", std::size_t(angles.count));
    std::vector<std::vector<json>> rows;
    std::string csv = "angle,k,vterm\n";
    int unreachable = 0;
    for (int i = 0; i < angles.count; ++i) {
        Launch l = t.launch;
        l.angle_deg = angles.at(i);
        const auto k = drag_for_range(range, l, t.model, t.options);
        progress.step(std::size_t(i + 1));
        if (!k) {
            ++unreachable;
            rows.push_back({l.angle_deg, nullptr, nullptr});
            continue;
        }
        const json vt = *k > 0 ? json(1 / std::sqrt(*k)) : json(nullptr);
        rows.push_back({l.angle_deg, *k, vt});
        csv += fmt::format("{},{},{}\n", l.angle_deg, *k, *k > 0 ? fmt::format("{}", 1 / std::sqrt(*k)) : "");
    }
    if (format == "json") {
        json j{{"model", std::string(to_string(t.model))}, {"range", range}, {"v0", t.launch.v0}, {"g", t.launch.g},
               {"columns", {"angle", "k", "vterm"}}, {"points", rows}, {"unreachable_angles", unreachable}};
        return j.dump() + "\n";
    }
    return csv;
}

std::string run_nomogram(Model m, const std::string& format, Context& ctx) {
    using namespace paper;
    std::vector<NomogramPoint> pts;
    {
        Progress progress(ctx, "nomogram", nomogram_multipliers.size() * nomogram_speeds.size());
        pts = nomogram_points(m, [&](std::size_t done, std::size_t) { progress.step(done); });
    }
    const auto& A = nomogram_point_a;
    const auto a_an = optimal_angle({A.v0, 45, A.k, 9.81}, Model::analytic), a_ex = optimal_angle({A.v0, 45, A.k, 9.81}, Model::exact);
    if (format == "json") {
        json lines = json::array();
        for (const auto& p : pts)
            lines.push_back({{"line", p.line}, {"k", p.k}, {"v0", p.v0}, {"max_range", p.optimum.range}, {"optimal_angle", p.optimum.angle}});
        json j{{"model", std::string(to_string(m))}, {"k0", nomogram_k0}, {"points", lines},
               {"example", {{"v0", A.v0}, {"k", A.k}, {"analytic", {{"max_range", a_an.range}, {"optimal_angle", a_an.angle}}},
                            {"exact", {{"max_range", a_ex.range}, {"optimal_angle", a_ex.angle}}},
                            {"paper_numerical", {{"max_range", A.numeric_range}, {"optimal_angle", A.numeric_angle}}},
                            {"paper_read_off_figure", {{"max_range", A.read_range}, {"optimal_angle", A.read_angle}}}}}};
        return j.dump(2) + "\n";
    }
    if (format == "csv") {
        std::string out = "line,k,v0,max_range,optimal_angle\n";
        for (const auto& p : pts) out += fmt::format("{},{},{},{},{}\n", p.line, p.k, p.v0, p.optimum.range, p.optimum.angle);
        return out;
    }
    std::string out = fmt::format("Figure 7 nomogram ({}): (L_max m, theta_opt deg) for k = k0 x multiplier, k0 = {} s^2/m^2\n\n", describe(m), nomogram_k0);
    out += fmt::format("{:>6}{:>10}", "line", "k");
    for (double v : nomogram_speeds) out += fmt::format("{:>15}", fmt::format("V0 = {}", v));
    out += "\n";
    for (std::size_t li = 0; li < nomogram_multipliers.size(); ++li) {
        out += fmt::format("{:>6}{:>10.6g}", li, nomogram_multipliers[li] * nomogram_k0);
        for (std::size_t vi = 0; vi < nomogram_speeds.size(); ++vi) {
            const auto& p = pts[li * nomogram_speeds.size() + vi];
            out += fmt::format("{:>15}", fmt::format("{:.1f}/{:.1f}", p.optimum.range, p.optimum.angle));
        }
        out += "\n";
    }
    out += fmt::format("\nPoint A (V0 = 55 m/s, k = 0.0015): analytic L_max = {:.2f} m at {:.2f} deg; exact L_max = {:.2f} m at {:.2f} deg\n"
                       "  (paper: read off the figure {} m, {} deg; numerically {} m, {} deg)\n",
                       a_an.range, a_an.angle, a_ex.range, a_ex.angle, A.read_range, A.read_angle, A.numeric_range, A.numeric_angle);
    return out;
}

}  // namespace

void add_grid_commands(CLI::App& app, Registry& r) {
    {
        struct S {
            std::string v0, angle, k, g = "9.81", model = "analytic", step = "0.001", threads = "0", format = "csv";
        };
        auto o = std::make_shared<S>();
        auto* sub = app.add_subcommand("sweep", "the seven characteristics over a grid of v0, angle, k (CSV or JSON)");
        sub->add_option("--v0", o->v0, "V0, m/s: a number or start:stop:count[:log]")->type_name("AXIS")->required();
        sub->add_option("--angle", o->angle, "theta0, degrees: a number or start:stop:count[:log]")->type_name("AXIS")->required();
        sub->add_option("--k", o->k, "k, s^2/m^2: a number or start:stop:count[:log]")->type_name("AXIS")->required();
        sub->add_option("--g", o->g, "gravity, m/s^2 (default 9.81)")->type_name("G");
        sub->add_option("--model", o->model, "analytic (default) | exact | rk4 | parabolic | chudinov2014")->type_name("MODEL");
        sub->add_option("--step", o->step, "rk4 time step, s (default 0.001)")->type_name("S");
        sub->add_option("--threads", o->threads, "worker threads (default 0: all cores)")->type_name("N");
        add_format_option(sub, o->format, {"csv", "json"});
        sub->footer("Rows in the order v0 (outermost), angle, k (innermost); at most 1e8 points. A progress bar on stderr when it\n"
                    "is a terminal and the sweep takes over a second; Ctrl-C stops after the current block, all rows written.\n"
                    "An axis is a value or start:stop:count[:log]; values may carry units (30mph:90mph:7).\n"
                    "Examples:\n  midair sweep --v0 50 --angle 1:89:500 --k 1e-4:1e-2:500:log > surface.csv\n"
                    "  midair sweep --v0 10:80:8 --angle 45 --k 0.000625 --model exact\n");
        r.push_back({sub, [o](Context& ctx) {
                         choice("--format", o->format, {"csv", "json"});
                         SweepSpec spec;
                         spec.v0 = parse_axis("--v0", o->v0, Dimension::speed, domain::v0);
                         spec.angle = parse_axis("--angle", o->angle, Dimension::angle, domain::grid_angle);
                         spec.k = parse_axis("--k", o->k, Dimension::drag, domain::k);
                         spec.g = parse_quantity(o->g, Dimension::acceleration, UnitSystem::si, "g", domain::g);
                         spec.model = model_of("--model", o->model);
                         spec.options.rk4_step = read_input("step", o->step);
                         const auto threads = parse_count(o->threads, 0, 256, "threads");
                         if (double(spec.size()) > max_sweep_points)
                             throw UsageError{fmt::format("--v0, --angle, --k: the grid has {} points; must be at most {:g} (split it into several sweeps)",
                                                          spec.size(), max_sweep_points)};
                         try {
                             return run_sweep(spec, o->format, unsigned(threads), ctx);
                         } catch (const invalid_input& e) {
                             // a corner of the grid outside the domain: the axis as typed
                             const std::string& p = e.parameter();
                             const std::string* typed = p == "v0" ? &o->v0 : p == "angle" ? &o->angle : p == "k" ? &o->k : p == "g" ? &o->g
                                                        : p == "step"                           ? &o->step
                                                                                                : nullptr;
                             if (!typed) throw;
                             throw UsageError{fmt::format("--{} = {}: must be {} (the grid's corner {} = {} is not)", p, *typed, e.valid_range(), p, e.value())};
                         }
                     }});
    }
    {
        struct C {
            LaunchOptions launch;
            std::optional<std::string> range;
            std::string angles, format = "csv";
        };
        auto o = std::make_shared<C>();
        auto* sub = app.add_subcommand("contour", "the (theta0, k) pairs that give a range at fixed V0 (Figure 5's intersection)");
        add_text(sub, "--range", o->range, "L", "target range L, m (> 0)")->required();
        add_text(sub, "--v0", o->launch.input.v0, "V0", "launch speed V0, m/s")->required();
        sub->add_option("--angle", o->angles, "angles start:stop:count[:log] in degrees")->type_name("AXIS")->required();
        add_text(sub, "--g", o->launch.input.g, "G", "gravity, m/s^2 (default 9.81)");
        add_text(sub, "--model", o->launch.input.model, "MODEL", "analytic (default) | exact | rk4 | parabolic | chudinov2014");
        add_format_option(sub, o->format, {"csv", "json"});
        sub->footer("Angles where even k = 0 falls short are left out of the CSV (null in JSON).\nExamples:\n"
                    "  midair contour --range 130 --v0 50 --angle 10:80:15\n");
        r.push_back({sub, [o](Context& ctx) {
                         choice("--format", o->format, {"csv", "json"});
                         const double range = read_input("range", *o->range);
                         const auto ax = parse_axis("--angle", o->angles, Dimension::angle, domain::grid_angle);
                         for (double a : {ax.start, ax.stop})
                             if (!(a >= min_angle_deg && a <= 90)) throw UsageError{input_message("--angle", o->angles, domain::grid_angle)};
                         o->launch.input.angle = "45";
                         o->launch.input.k = "0";
                         const Throw t = resolve_launch(o->launch);
                         ctx.out << explained(t, [&] { return run_contour(t, range, ax, o->format, ctx); });
                         return 0;
                     }});
    }
    {
        auto model = std::make_shared<std::string>("analytic");
        auto format = std::make_shared<std::string>("text");
        auto* sub = app.add_subcommand("nomogram", "the data of Figure 7: (L_max, theta_opt) for seven k lines and eight speeds");
        sub->add_option("--model", *model, "analytic (default, as the paper) | exact | rk4")->type_name("MODEL");
        add_format_option(sub, *format, {"text", "csv", "json"});
        sub->footer("Examples:\n  midair nomogram\n  midair nomogram --model exact --format csv\n");
        r.push_back({sub, [model, format](Context& ctx) {
                         choice("--format", *format, {"text", "csv", "json"});
                         ctx.out << run_nomogram(model_of("--model", *model), *format, ctx);
                         return 0;
                     }});
    }
}

}  // namespace midair::cli
