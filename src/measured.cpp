#include "midair/measured.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "midair/error.hpp"

namespace midair {
namespace {

constexpr const char* expect_csv = "a readable CSV file with a header row t,x,y or x,y (SI units, from the launch point)";

std::string trim(std::string_view v) {
    while (!v.empty() && (v.back() == ' ' || v.back() == '\r' || v.back() == '\t' || v.back() == '\n')) v.remove_suffix(1);
    while (!v.empty() && (v.front() == ' ' || v.front() == '\t')) v.remove_prefix(1);
    return std::string(v);
}

std::vector<std::string> split(const std::string& line, char sep, bool trim_cells) {
    std::vector<std::string> cells;
    std::string cell;
    std::stringstream ss(line);
    while (std::getline(ss, cell, sep)) cells.push_back(trim_cells ? trim(cell) : cell);
    if (!line.empty() && line.back() == sep) cells.push_back("");
    return cells;
}

struct Context {
    std::string_view source;
    const ReadOptions& o;
    [[noreturn]] void fail(const std::string& what) const {
        const std::string name = spell(o.parameter, o.spelling);
        throw invalid_input(std::string(o.parameter), std::string(source), what, fmt::format("{} = '{}': {}", name, source, what));
    }
    double number(const std::string& cell, int lineno, const std::string& column) const {
        try {
            return parse_number(cell, o.parameter, fmt::format("a number (line {}, column {}) of {}", lineno, column, source), o.spelling);
        } catch (const invalid_input&) {
            fail(fmt::format("line {}, column {}: '{}' is not a number", lineno, column, cell));
        }
    }
};

struct Line {
    int number;
    std::string text;
};

MeasuredPoints read_csv(const std::vector<Line>& lines, const Context& c) {
    MeasuredPoints m;
    m.format = "csv";
    std::vector<std::string> header;
    int it = -1, ix = -1, iy = -1;
    const char sep = lines.front().text.find('\t') != std::string::npos && lines.front().text.find(',') == std::string::npos ? '\t' : ',';
    for (const auto& [lineno, line] : lines) {
        if (line[0] == '#') continue;
        auto cells = split(line, sep, true);
        if (header.empty()) {
            header = cells;
            for (int i = 0; i < int(cells.size()); ++i) {
                int* slot = cells[i] == "t" ? &it : cells[i] == "x" ? &ix : cells[i] == "y" ? &iy : nullptr;
                if (!slot || *slot >= 0) c.fail(fmt::format("header '{}' (line {}): columns must be t,x,y or x,y, each once", line, lineno));
                *slot = i;
            }
            if (ix < 0 || iy < 0) c.fail(fmt::format("header '{}' (line {}): columns must be t,x,y or x,y", line, lineno));
            continue;
        }
        if (cells.size() != header.size())
            c.fail(fmt::format("line {} has {} values, the header {}; must be {}", lineno, cells.size(), header.size(), expect_csv));
        if (it >= 0) m.t.push_back(c.number(cells[it], lineno, header[it]));
        m.x.push_back(c.number(cells[ix], lineno, header[ix]));
        m.y.push_back(c.number(cells[iy], lineno, header[iy]));
    }
    if (header.empty()) c.fail(fmt::format("empty; must be {}", expect_csv));
    return m;
}

MeasuredPoints read_tracker(const std::vector<Line>& lines, const Context& c) {
    MeasuredPoints m;
    m.format = "tracker";
    const bool multi = trim(lines[0].text).rfind("#multi:", 0) == 0;
    std::size_t at = multi ? 1 : 0;
    if (lines.size() < at + 2) c.fail("a Tracker file needs a track-name line and a header line t, x, y");
    // track names and where each one's columns start
    std::vector<std::pair<std::string, std::size_t>> groups;
    {
        auto names = split(lines[at].text, '\t', false);
        for (std::size_t i = 0; i < names.size(); ++i)
            if (!trim(names[i]).empty()) groups.push_back({trim(names[i]), i});
        if (groups.empty()) c.fail(fmt::format("line {}: no track name", lines[at].number));
    }
    for (const auto& g : groups) m.tracks.push_back(g.first);
    std::size_t chosen = 0;
    if (!c.o.track.empty()) {
        while (chosen < groups.size() && groups[chosen].first != c.o.track) ++chosen;
        if (chosen == groups.size()) {
            std::string list;
            for (const auto& g : groups) list += (list.empty() ? "'" : ", '") + g.first + "'";
            c.fail(fmt::format("no track '{}'; the file has {}", c.o.track, list));
        }
    } else if (groups.size() > 1) {
        std::string list;
        for (const auto& g : groups) list += (list.empty() ? "'" : ", '") + g.first + "'";
        c.fail(fmt::format("{} tracks ({}): choose one with the track option", groups.size(), list));
    }
    m.track = groups[chosen].first;
    const std::size_t begin = groups[chosen].second, end = chosen + 1 < groups.size() ? groups[chosen + 1].second : std::size_t(-1);
    const Line& head = lines[at + 1];
    auto header = split(head.text, '\t', true);
    int it = -1, ix = -1, iy = -1;
    for (std::size_t i = begin; i < header.size() && i < end; ++i) {
        int* slot = header[i] == "t" ? &it : header[i] == "x" ? &ix : header[i] == "y" ? &iy : nullptr;
        if (slot && *slot < 0) *slot = int(i);
    }
    if (ix < 0 || iy < 0)
        c.fail(fmt::format("header line {} ('{}'): track '{}' has no columns x and y", head.number, trim(head.text), m.track));
    for (std::size_t li = at + 2; li < lines.size(); ++li) {
        const auto& [lineno, line] = lines[li];
        auto cells = split(line, '\t', true);
        auto cell = [&](int i) { return i >= 0 && std::size_t(i) < cells.size() ? cells[i] : std::string(); };
        if ((it >= 0 && cell(it).empty()) || cell(ix).empty() || cell(iy).empty()) {
            ++m.skipped;  // a frame not marked in this track
            continue;
        }
        if (it >= 0) m.t.push_back(c.number(cell(it), lineno, "t"));
        m.x.push_back(c.number(cell(ix), lineno, "x"));
        m.y.push_back(c.number(cell(iy), lineno, "y"));
    }
    return m;
}

}  // namespace

MeasuredPoints read_points(std::string_view text, std::string_view source, const ReadOptions& o) {
    const Context c{source, o};
    if (text.find('\0') != std::string_view::npos) c.fail("a binary file (it holds a NUL byte); must be a text file of points");
    std::vector<Line> lines;
    {
        int n = 0;
        std::size_t pos = 0;
        while (pos <= text.size()) {
            std::size_t nl = text.find('\n', pos);
            if (nl == std::string_view::npos) nl = text.size();
            ++n;
            std::string line(text.substr(pos, nl - pos));
            if (!line.empty() && line.back() == '\r') line.pop_back();
            if (!trim(line).empty()) lines.push_back({n, line});
            pos = nl + 1;
        }
    }
    if (lines.empty()) c.fail(fmt::format("empty; must be {}", expect_csv));
    // Tracker: "#multi:", or a first line that is not a header followed by a tab-separated header
    const std::string first = trim(lines[0].text);
    auto is_header = [](const std::string& l) {
        for (const auto& cell : split(l, l.find('\t') != std::string::npos && l.find(',') == std::string::npos ? '\t' : ',', true))
            if (cell == "x") return true;
        return false;
    };
    const bool tracker = first.rfind("#multi:", 0) == 0 ||
                         (!is_header(first) && first[0] != '#' && lines.size() > 1 && lines[1].text.find('\t') != std::string::npos);
    return tracker ? read_tracker(lines, c) : read_csv(lines, c);
}

MeasuredPoints read_points_file(const std::string& path, const ReadOptions& o) {
    const Context c{path, o};
    std::ifstream in(path, std::ios::binary);
    if (!in) c.fail(fmt::format("cannot be read; must be {}", expect_csv));
    std::string text(max_points_file_bytes + 1, '\0');
    in.read(text.data(), std::streamsize(text.size()));
    text.resize(std::size_t(in.gcount()));
    if (in.bad()) c.fail("cannot be read (an I/O error)");
    if (text.find('\0') != std::string::npos) c.fail("a binary file (it holds a NUL byte); must be a text file of points");
    if (text.size() > max_points_file_bytes)
        c.fail(fmt::format("larger than {} MiB; must be a file of points (at most {} bytes)", max_points_file_bytes >> 20, max_points_file_bytes));
    return read_points(text, path, o);
}

}  // namespace midair
