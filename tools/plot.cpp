#include "plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace midair::plot {

std::string find_gnuplot() {
    const char* path = std::getenv("PATH");
    if (!path) return "";
    std::stringstream ss(path);
    std::string dir;
    while (std::getline(ss, dir, ':')) {
        if (dir.empty()) continue;
        std::filesystem::path p = std::filesystem::path(dir) / "gnuplot";
        std::error_code ec;
        if (std::filesystem::is_regular_file(p, ec)) return p.string();
    }
    return "";
}

std::string missing_gnuplot_message() {
    return "gnuplot not found on PATH: plotting needs it; install the Debian package gnuplot-nox (apt-get install gnuplot-nox)";
}

std::string model_style(const std::string& model) {
    if (model == "exact") return "lines lw 2.5 lc rgb 'black'";
    if (model == "analytic") return "lines lw 2.5 dt (1,3) lc rgb '#d01010'";
    if (model == "parabolic") return "lines lw 1.5 dt 2 lc rgb '#1f5fbf'";
    return "lines lw 1.5 dt 4 lc rgb '#1a9a3a'";  // rk4
}

namespace {

std::string quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) out += (c == '"' ? std::string("\\\"") : std::string(1, c));
    return out + "\"";
}

std::string terminal_for(const std::string& file) {
    auto ext = std::filesystem::path(file).extension().string();
    if (ext == ".svg") return "svg size 900,600 dynamic enhanced font 'Helvetica,14' background rgb 'white'";
    if (ext == ".png") return "pngcairo size 1200,800 enhanced font 'Helvetica,14'";
    return "pdfcairo size 9in,6in enhanced font 'Helvetica,12'";
}

}  // namespace

std::string render(const Figure& fig, const std::string& dir, const std::vector<std::string>& outputs) {
    std::string gp = find_gnuplot();
    if (gp.empty()) return missing_gnuplot_message();
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    const std::string dat = fig.name + ".dat";
    // data: one block per series, separated by two blank lines (gnuplot's "index")
    {
        std::ofstream d(std::filesystem::path(dir) / dat);
        if (!d) return "cannot write " + (std::filesystem::path(dir) / dat).string();
        int index = 0;
        for (const auto& panel : fig.panels)
            for (const auto& s : panel.series) {
                d << "# index " << index++ << ": " << s.title << "\n";
                // 10 significant digits; values below 1e-9 of their column's largest are
                // rounding noise (y at the impact, ~1e-15 of H) and are written as 0, so
                // that regenerated data files compare equal across builds
                std::vector<double> scale;
                for (const auto& r : s.rows)
                    for (std::size_t i = 0; i < r.size(); ++i) {
                        if (scale.size() <= i) scale.resize(i + 1, 0.0);
                        scale[i] = std::max(scale[i], std::fabs(r[i]));
                    }
                for (const auto& r : s.rows) {  // an empty row is a blank line (splot scan lines)
                    for (std::size_t i = 0; i < r.size(); ++i)
                        d << (i ? " " : "") << fmt::format("{:.10g}", std::fabs(r[i]) < 1e-9 * scale[i] ? 0.0 : r[i]);
                    d << "\n";
                }
                d << "\n\n";
            }
    }
    // script: the same plot commands once per output
    std::string body;
    const bool multi = fig.panels.size() > 1;
    if (multi) body += fmt::format("set multiplot layout 1,{} title {}\n", fig.panels.size(), quote(fig.title));
    int index = 0;
    for (const auto& panel : fig.panels) {
        body += "reset session\nset encoding utf8\nset grid lc rgb '#dddddd'\nset key top right box opaque\n";
        body += fmt::format("set title {}\nset xlabel {}\nset ylabel {}\n", quote(multi ? panel.title : fig.title + (panel.title.empty() ? "" : " — " + panel.title)),
                            quote(panel.xlabel), quote(panel.ylabel));
        if (!panel.zlabel.empty()) body += fmt::format("set zlabel {} rotate parallel\n", quote(panel.zlabel));
        int arrow = 1;
        for (const auto& [x, label] : panel.vlines) {
            body += fmt::format("set arrow {} from {:.10g}, graph 0 to {:.10g}, graph 1 nohead lw 2 lc rgb '#d01010'\n", arrow, x, x);
            body += fmt::format("set label {} {} at {:.10g}, graph 0.5 right offset -0.5,0 tc rgb '#d01010'\n", arrow, quote(label), x);
            ++arrow;
        }
        body += panel.extra;
        std::string cmd = panel.surface ? "splot " : "plot ";
        bool first = true;
        for (const auto& s : panel.series) {
            cmd += fmt::format("{}{} index {} with {} title {}", first ? "" : ", \\\n     ", quote(dat), index++, s.style, quote(s.title));
            first = false;
        }
        if (panel.hline) cmd += fmt::format(", \\\n     {:.10g} with lines lw 1.5 lc rgb '#555555' title {}", *panel.hline, quote(fmt::format("L = {:g} m", *panel.hline)));
        body += cmd + "\n";
    }
    if (multi) body += "unset multiplot\n";
    std::string script = fmt::format("# {} -- written by midair; edit and run `gnuplot {}.gp` to restyle.\n# Data: {} (one block per curve, see its # index lines).\n",
                                     fig.title, fig.name, dat);
    for (const auto& out : outputs) {
        script += fmt::format("\nset terminal {}\nset output {}\n", terminal_for(out), quote(out));
        script += body;
        script += "unset output\n";
    }
    {
        std::ofstream s(std::filesystem::path(dir) / (fig.name + ".gp"));
        if (!s) return "cannot write the gnuplot script in " + dir;
        s << script;
    }
    std::string cmd = fmt::format("cd {} && {} {}.gp 2>&1", quote(dir), quote(gp), quote(fig.name));
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return "cannot run gnuplot";
    std::string msg;
    char buf[512];
    while (fgets(buf, sizeof buf, pipe)) msg += buf;
    int rc = pclose(pipe);
    if (rc != 0) {
        for (auto& c : msg)
            if (c == '\n') c = ' ';
        return "gnuplot failed on " + fig.name + ".gp: " + msg;
    }
    return "";
}

}  // namespace midair::plot
