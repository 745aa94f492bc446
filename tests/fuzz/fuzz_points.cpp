// libFuzzer: the points reader (CSV and Tracker files) on any bytes, and the fit on what
// it accepts when that is small. Every call returns points of equal count or throws
// invalid_input; the fit returns finite values or throws fit_failure / invalid_input.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "midair/midair.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    midair::MeasuredPoints m;
    try {
        midair::ReadOptions o;
        if (size > 0 && data[0] == 'B') o.track = "mass B";
        m = midair::read_points(text, "fuzz", o);
    } catch (const midair::invalid_input&) {
        return 0;
    }
    if (m.x.size() != m.y.size() || (!m.t.empty() && m.t.size() != m.x.size())) std::abort();
    if (m.x.size() > 12) return 0;  // the fit integrates per evaluation: keep inputs quick
    try {
        const auto f = midair::fit_trajectory(m.t, m.x, m.y);
        if (!(std::isfinite(f.v0.value) && std::isfinite(f.angle.value) && f.k.value >= 0)) std::abort();
    } catch (const midair::invalid_input&) {
    } catch (const midair::fit_failure&) {
    }
    return 0;
}
