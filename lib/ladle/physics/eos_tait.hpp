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
///
/// Departure, with it: the density that Eq. (6) carries is floored at the floor's density,
/// rho0 (1 - tension_limit)^(1/7) (2364 kg/m3 for A356 at 0.1, 0.985 rho0). Below it Eq. (11)
/// gives the floor whatever the density, so a falling density is torn liquid, not stretched:
/// kept, it is a debt that a fragment must compress back before it pushes on anything, and it
/// trips the guard. In the fluidity channel at dx = 2 mm a five-particle fragment ahead of the
/// front, under tension, was pulled into the top wall by its own tension (the symmetric
/// pressure term with the wall's ghosts, whose pressure is floored at 0) while a pair of it
/// flew apart at 2.3 m/s, and the Lennard-Jones layer threw it back: Eq. (6) took
/// the density from 2399 to 1706 kg/m3 in 25 steps, at the floor's pressure all along, and the
/// guard stopped the run (docs/architecture.md, departures).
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
        min_pressure(-tension_limit * p0),
        min_density(tension_limit < 1.0 ? density(min_pressure) : 0.0) {}
  /// kg/m3: the density of the floor, below which Eq. (6)'s density is not carried (0: none).
  double min_density = 0.0;
  /// Eq. (6)'s density, floored at min_density.
  double carried(double rho) const { return rho < min_density ? min_density : rho; }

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
