// midair/midair.hpp -- everything: projectile flight under gravity and quadratic drag.
#pragma once

#include "midair/air.hpp"
#include "midair/analytic.hpp"
#include "midair/balls.hpp"
#include "midair/characteristics.hpp"
#include "midair/drag.hpp"
#include "midair/error.hpp"
#include "midair/exact.hpp"
#include "midair/fit.hpp"
#include "midair/launch.hpp"
#include "midair/model.hpp"
#include "midair/parabolic.hpp"
#include "midair/rk4.hpp"
#include "midair/version.hpp"
#include "midair/optimize.hpp"
#include "midair/sweep.hpp"
#include "midair/batch.hpp"
