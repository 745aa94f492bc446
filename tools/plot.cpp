#include "plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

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

namespace {

/// A file name that gnuplot's script can hold inside double quotes as data: no quote,
/// backquote (gnuplot runs `...` as a shell command even inside strings), backslash,
/// dollar sign or control character. Returns "" or the reason.
std::string unsafe_name(const std::string& name) {
    for (unsigned char c : name)
        if (c == '"' || c == '\'' || c == '`' || c == '\\' || c == '$' || c < 0x20 || c == 0x7f)
            return fmt::format("'{}' holds a character that gnuplot would read as syntax (quotes, `, \\, $ or a control character); "
                               "must be a plain file name", name);
    return "";
}

/// Runs gnuplot on `script` inside `dir` by posix_spawn with an argument vector (no
/// shell); returns its exit status and what it printed.
int run_gnuplot(const std::string& gp, const std::string& dir, const std::string& script, std::string& output) {
    int fds[2];
    if (pipe(fds) != 0) return -1;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addchdir_np(&fa, dir.c_str());
    posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
    posix_spawn_file_actions_adddup2(&fa, fds[1], 2);
    posix_spawn_file_actions_addclose(&fa, fds[0]);
    posix_spawn_file_actions_addclose(&fa, fds[1]);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    const std::string arg = "./" + script;  // "./": a name that starts with '-' is no option
    std::vector<char*> argv{const_cast<char*>(gp.c_str()), const_cast<char*>(arg.c_str()), nullptr};
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, gp.c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    close(fds[1]);
    if (rc != 0) {
        close(fds[0]);
        output = std::strerror(rc);
        return -1;
    }
    char buf[512];
    for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) output.append(buf, std::size_t(n));
    close(fds[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::string render(const Figure& fig, const std::string& dir, const std::vector<std::string>& outputs) {
    std::string gp = find_gnuplot();
    if (gp.empty()) return missing_gnuplot_message();
    for (const auto& name : outputs)
        if (auto why = unsafe_name(name); !why.empty()) return why;
    if (auto why = unsafe_name(fig.name); !why.empty()) return why;
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) return fmt::format("'{}' is not a folder (it is not created: make it first)", dir);
    const std::string dat = fig.name + ".dat";
    auto cannot_write = [](const std::filesystem::path& p) { return fmt::format("cannot write {}: {}", p.string(), std::strerror(errno)); };
    // data: one block per series, separated by two blank lines (gnuplot's "index")
    {
        const auto path = std::filesystem::path(dir) / dat;
        std::ofstream d(path);
        if (!d) return cannot_write(path);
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
        const auto path = std::filesystem::path(dir) / (fig.name + ".gp");
        std::ofstream s(path);
        if (!s) return cannot_write(path);
        s << script;
        if (!s.flush()) return cannot_write(path);
    }
    std::string msg;
    const int rc = run_gnuplot(gp, dir, fig.name + ".gp", msg);
    if (rc != 0) {
        for (auto& c : msg)
            if (c == '\n') c = ' ';
        return "gnuplot failed on " + fig.name + ".gp: " + msg;
    }
    return "";
}

}  // namespace midair::plot
