// SPDX-License-Identifier: MIT
// The air model (air/air_model.hpp) against Boyle's law in a still tank: air held under water
// in an inverted cup, data/cases/validation/inverted-cup-2d.toml through the CAD pipeline
// (ladle-mesh's mesher, then the solver). Labelled validation: a 1.5 s settling run, too slow
// for the sanitizer build.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "ladle/geometry/mesher.hpp"
#include "ladle/integrate/simulation.hpp"
#include "ladle/io/case_config.hpp"

using namespace ladle;

namespace {

/// The inverted cup at rest (data/cases/validation/inverted-cup-2d.toml), time averages over the
/// last 30 % of the run.
struct InvertedCup {
  double v0 = 0;          ///< the cup's air when it closed, m2
  double volume = 0;      ///< the bubble's volume (Eq. (A2)), m2
  double pressure = 0;    ///< the bubble's pressure (Eq. (A1)), Pa
  double level_in = 0;    ///< the water's level inside the cup, from the particles, m
  double level_out = 0;   ///< the level outside it, m
  double air_mass_change = 0;
  int bubbles_seen = 0;   ///< the most bubbles at one detection
  double dx = 0, p_atm = 0, rho0 = 0, g = 0;  ///< the case's
};

/// The mean height over columns of width dx in [x0, x1] of the highest particle below `ceiling`,
/// plus dx/2: the level of the water's surface.
double surface_level(const FluidParticles& f, double dx, double x0, double x1, double ceiling) {
  const int n = int(std::floor((x1 - x0) / dx));
  std::vector<double> top(size_t(n), -1e9);
  for (size_t i = 0; i < f.size(); ++i) {
    const int col = int(std::floor((f.x[i].x() - x0) / dx));
    if (col < 0 || col >= n || f.x[i].y() >= ceiling) continue;
    top[size_t(col)] = std::max(top[size_t(col)], f.x[i].y());
  }
  double mean = 0;
  for (double y : top) mean += (y + 0.5 * dx) / n;
  return mean;
}

InvertedCup settle_inverted_cup() {
  const CaseConfig c = read_case(std::string(LADLE_SOURCE_DIR) + "/data/cases/validation/inverted-cup-2d.toml");
  MeshResult mesh = build_mesh(c);
  Simulation sim(SolverSettings::from_case(c), mesh.particles, &mesh.cavity);
  // The cup, run coordinates (the mold's, mm -> m): x [0, 80] mm, roof at y = 120 mm.
  const double dx = c.dx, cup_right = 0.080, roof = 0.120, end = c.end_time;
  InvertedCup r;
  r.dx = dx;
  r.p_atm = c.air.atmospheric_pressure;
  r.rho0 = c.density;
  r.g = c.gravity.norm();
  double m0 = 0;
  int samples = 0;
  while (sim.time() < end) {
    sim.step();
    const auto& bubbles = sim.air()->bubbles();
    r.bubbles_seen = std::max(r.bubbles_seen, int(bubbles.size()));
    if (bubbles.size() != 1) continue;
    if (r.v0 == 0) r.v0 = bubbles[0].volume, m0 = bubbles[0].air_mass;  // closed at t = 0, at p_atm
    r.air_mass_change = std::max(r.air_mass_change, std::abs(bubbles[0].air_mass / m0 - 1));
    if (sim.time() < 0.7 * end || sim.step_count() % 50 != 0) continue;
    r.volume += bubbles[0].volume;
    r.pressure += bubbles[0].pressure;
    r.level_in += surface_level(sim.fluid(), dx, dx, cup_right - dx, roof);
    r.level_out += surface_level(sim.fluid(), dx, cup_right + 0.012 + dx, 0.160 - dx, 1.0);
    ++samples;
  }
  for (double* v : {&r.volume, &r.pressure, &r.level_in, &r.level_out}) *v /= std::max(samples, 1);
  return r;
}

}  // namespace

// Prove-it 2 of the air issue: air held under water in an inverted cup. At rest, Boyle with the
// hydrostatic pressure at the interface, p_atm V0 = (p_atm + rho g (level_out - level_in)) V,
// gives the volume; the water inside stands where that volume ends, V / (the cup's width) below
// its roof. Without air (model "none") the cup would fill.
TEST(InvertedCup, AirUnderWaterFollowsBoyleWithItsHead) {
  const InvertedCup r = settle_inverted_cup();
  const double p_atm = r.p_atm, dx = r.dx, width = 0.080, roof = 0.120;
  const double head = r.rho0 * r.g * (r.level_out - r.level_in);
  const double boyle = p_atm * r.v0 / (p_atm + head);
  const double level_boyle = roof - boyle / width;
  std::printf("inverted cup: V0 %.1f mm2, V %.1f mm2 against Boyle's %.1f mm2 (%+.2f %%; the air gave up %.1f %%); "
              "p %.1f Pa against p_atm + rho g dh = %.1f Pa; level inside %.2f mm against %.2f mm (%+.2f dx), "
              "outside %.2f mm; air mass kept to %.1e\n",
              r.v0 * 1e6, r.volume * 1e6, boyle * 1e6, 100 * (r.volume / boyle - 1), 100 * (1 - r.volume / r.v0),
              r.pressure, p_atm + head, r.level_in * 1e3, level_boyle * 1e3, (r.level_in - level_boyle) / dx,
              r.level_out * 1e3, r.air_mass_change);
  EXPECT_EQ(r.bubbles_seen, 1) << "the cup's air is the one bubble";
  EXPECT_GT(1 - r.volume / r.v0, 0.1) << "the head compresses the air by about 20 %";
  EXPECT_NEAR(r.volume, boyle, 0.02 * boyle);
  EXPECT_NEAR(r.level_in, level_boyle, dx);
  EXPECT_LT(r.air_mass_change, 1e-12);
}
