// midair/model.hpp -- the four models behind one interface.
//
//   analytic   the paper's formulas (4)-(8), (5), (9)              midair/analytic.hpp
//   exact      the exact solution of system (1), quadratures (3)   midair/exact.hpp
//   rk4        fixed-step classical Runge-Kutta (the paper's own)  midair/rk4.hpp
//   parabolic  no drag, formulas (10)                              midair/parabolic.hpp
#pragma once

#include <optional>
#include <string_view>

namespace midair {

struct Launch;
struct Characteristics;

enum class Model { analytic, exact, rk4, parabolic };

std::string_view to_string(Model m);
std::optional<Model> parse_model(std::string_view name);

struct SolveOptions {
    double rk4_step = 1e-3;  ///< time step of the rk4 model, s (0 < step <= 1)
};

/// The seven characteristics of a launch with the given model.
/// Throws midair::invalid_input for an input outside the domain (midair/launch.hpp).
Characteristics solve(const Launch& launch, Model model, const SolveOptions& options = {});

}  // namespace midair
