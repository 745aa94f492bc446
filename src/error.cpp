#include "midair/error.hpp"

#include <fmt/format.h>

#include <cmath>

namespace midair {

invalid_input::invalid_input(std::string parameter, std::string value, std::string valid_range)
    : std::invalid_argument(fmt::format("{} = {}: must be {}", parameter, value, valid_range)),
      parameter_(std::move(parameter)),
      value_(std::move(value)),
      valid_range_(std::move(valid_range)) {}

std::string format_value(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    return fmt::format("{}", v);
}

}  // namespace midair
