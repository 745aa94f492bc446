// midair/balls.hpp -- real balls and other projectiles as drag presets.
//
// Each object is a sphere of given mass, diameter and constant drag coefficient c_d, with
// the rule or paper it comes from (data/balls.csv, compiled in). Its drag constant is
// k = rho c_d (pi d^2/4) / (2 m g) for an air density rho (1.225 kg/m^3 by default). The
// paper's three presets (baseball, tennis, shuttlecock, with its printed k) are in
// midair/drag.hpp and keep their names; these have names of their own (baseball-mlb, ...).
#pragma once

#include <optional>
#include <span>
#include <string>

namespace midair {

struct Ball {
    std::string name;
    double mass = 0;      ///< kg
    double diameter = 0;  ///< m
    double cd = 0;        ///< drag coefficient
    std::string source;   ///< where mass, diameter and c_d come from
    std::string note;     ///< caveats (taken as a sphere, ...)

    /// k = rho c_d S / (2 m g), s^2/m^2.
    double k(double rho, double g) const;
};

/// All presets of data/balls.csv, in file order.
std::span<const Ball> balls();

/// The preset of that name, or nullopt.
std::optional<Ball> find_sports_ball(const std::string& name);

/// The names of all presets, paper's first, comma-separated (for messages).
std::string ball_names();

}  // namespace midair
