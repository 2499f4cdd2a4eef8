// SPDX-License-Identifier: MIT
#pragma once
/// Tait equation of state, Eq. (11) of the seed paper: p = p0 [ (rho / rho0)^gamma - 1 ],
/// gamma = 7, p0 = rho0 c^2 / gamma, so that c is the sound speed at rho0 (Monaghan 1994).
///
/// Departure: the pressure is floored at -tension_limit * p0 ([solver] tension_limit). Weakly
/// compressible water in a channel under head can tear from the inlet layers: its density falls,
/// Eq. (11) returns a tension of a large fraction of p0 that pulls particles into clumps (the
/// tensile instability, Swegle et al. 1995) and the step collapses. Real water cavitates near
/// its vapour pressure instead of pulling harder; the floor plays that part.
#include <cmath>
#include <limits>

namespace ladle {

struct TaitEos {
  /// The exponent of Eq. (11). A constant, not a setting: pressure() multiplies r^7 out.
  static constexpr double gamma = 7.0;
  double rho0 = 1000.0;
  double c0 = 40.0;
  double p0 = 1000.0 * 40.0 * 40.0 / gamma;
  double min_pressure = -std::numeric_limits<double>::infinity();  ///< Pa, -tension_limit * p0

  /// tension_limit: the largest tension as a fraction of p0; infinity = Eq. (11) unbounded.
  TaitEos(double reference_density, double sound_speed,
          double tension_limit = std::numeric_limits<double>::infinity())
      : rho0(reference_density), c0(sound_speed), p0(reference_density * sound_speed * sound_speed / gamma),
        min_pressure(-tension_limit * p0) {}

  double pressure(double rho) const {
    const double r = rho / rho0;
    const double r2 = r * r;
    const double r7 = r2 * r2 * r2 * r;  // r^gamma without std::pow in the hot loop
    static_assert(gamma == 7.0, "pressure() multiplies out r^7");
    const double p = p0 * (r7 - 1.0);
    return p < min_pressure ? min_pressure : p;
  }
  /// Inverse: the density at which the pressure is p.
  double density(double p) const { return rho0 * std::pow(1.0 + p / p0, 1.0 / gamma); }
  /// Local sound speed c = sqrt(dp/drho) = c0 (rho/rho0)^((gamma-1)/2).
  double sound_speed(double rho) const { return c0 * std::pow(rho / rho0, 0.5 * (gamma - 1.0)); }
};

}  // namespace ladle
