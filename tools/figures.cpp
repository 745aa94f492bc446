#include "figures.hpp"

#include <map>

namespace midair::figures {

plot::Series styled(const paper::Curve& c) {
    static const std::map<std::string, std::string> style{
        {"baseball", "lines lw 2.5 lc rgb 'black'"},
        {"tennis", "lines lw 2.5 lc rgb '#1a9a3a'"},
        {"shuttlecock", "lines lw 2.5 lc rgb '#d01010'"},
        {"marks", "points pt 7 ps 1.5 lc rgb '#1f5fbf'"},
        {"surface", "pm3d"},
        {"plane", "lines lc rgb '#1f5fbf'"},
        {"intersection", "lines lw 4 lc rgb 'black'"},
        {"line", "linespoints pt 7 ps 0.8 lw 1.5"},
        {"point", "points pt 5 ps 2 lc rgb 'black'"},
    };
    auto it = style.find(c.role);
    return {c.title, it != style.end() ? it->second : plot::model_style(c.role), c.rows};
}

std::vector<plot::Figure> paper_figures() {
    // gnuplot settings of each figure (headroom for the key, ranges, the 3-D view)
    const std::string trajectories = "set yrange [0:*]\nset offsets 0, 0, graph 0.45, 0\nset key top right font ',11' samplen 2 spacing 0.9\n";
    const std::map<std::string, std::string> extra{
        {"fig2", trajectories},
        {"fig3", trajectories},
        {"fig4", "set xrange [0:90]\nset yrange [0:*]\n"},
        {"fig5", "set view 60, 30\nset pm3d depthorder\nset palette rgb 33,13,10\nunset colorbox\nset ticslevel 0\n"},
        {"fig6", "set yrange [0:*]\nset xrange [0:*]\nset key top left\n"},
        {"fig7", "set key outside right top font ',11'\n"},
        {"fig8", trajectories},
    };
    std::vector<plot::Figure> out;
    for (const auto& f : paper::figures()) {
        plot::Figure fig{f.name, f.title, {}};
        for (const auto& p : f.panels) {
            plot::Panel panel;
            panel.title = p.title, panel.xlabel = p.xlabel, panel.ylabel = p.ylabel, panel.zlabel = p.zlabel;
            panel.vlines = p.vlines, panel.hline = p.hline, panel.surface = p.surface;
            for (const auto& c : p.curves) panel.series.push_back(styled(c));
            panel.extra = extra.at(f.name);
            fig.panels.push_back(panel);
        }
        out.push_back(fig);
    }
    return out;
}

}  // namespace midair::figures
