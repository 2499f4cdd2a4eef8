// SPDX-License-Identifier: MIT
#pragma once
/// What the instability guard's stop message tells the user to try (issue 16), from what the
/// step saw when the density deviation passed `max_density_deviation`:
/// - the flow faster than a tenth of c0: weak compressibility is lost (density errors grow as
///   the Mach number squared), so a higher sound speed, at least ten times that speed;
/// - slower, and the deviation at most 1.5 times the limit: a brief spike of an impact, so go
///   on from the last checkpoint with a wider limit (the checkpoint allows that change);
/// - slower, and further past the limit: the flow there is thinner than the kernel sees (a
///   jet or a gap under 2h), so a smaller dx.
#include <string>

#include "ladle/core/types.hpp"

namespace ladle {

struct GuardScene {
  Real deviation = 0.0;  ///< max |rho - rho0| / rho0 of the step
  Real limit = 0.3;      ///< max_density_deviation
  Real max_speed = 0.0;  ///< m/s, the fastest fluid particle or gate
  Real sound_speed = 0.0;
  Real h = 0.0;          ///< m, smoothing length
};

/// One clause, "try: ...", for the guard's message.
std::string guard_advice(const GuardScene& scene);

}  // namespace ladle
