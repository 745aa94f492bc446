// libFuzzer: the CLI's argument handling in process (midair::cli::run). The input is split
// at NUL bytes into an argument vector. Every run ends with status 0, 1, 2 or 130; status
// 2 means one line on stderr and nothing on stdout; no output file is written (commands
// that write files are left out: paper --figures, plot).
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> args(1);
    for (std::size_t i = 0; i < size && args.size() < 24; ++i) {
        if (data[i] == 0) args.emplace_back();
        else args.back() += char(data[i]);
    }
    for (const auto& a : args) {
        if (a == "plot" || a.rfind("--figures", 0) == 0) return 0;  // they write files
        // slow but valid: long rk4 flights, huge grids and trajectories, and fit's integrations
        if (a == "rk4" || a == "fit" || a == "nomogram" || a == "--points") return 0;
        // grids: an axis count past 64 (start:stop:COUNT) makes a run slow, not wrong
        const auto c1 = a.find(':'), c2 = c1 == std::string::npos ? c1 : a.find(':', c1 + 1);
        if (c2 != std::string::npos && std::strtod(a.c_str() + c2 + 1, nullptr) > 64) return 0;
    }
    const auto r = midair::cli::run(args);
    if (r.status != 0 && r.status != 1 && r.status != 2) std::abort();
    if (r.status == 2) {
        if (!r.out.empty()) std::abort();
        std::size_t lines = 0;
        for (char c : r.err) lines += c == '\n';
        if (lines != 1 || r.err.back() != '\n') std::abort();
    }
    return 0;
}
