// SPDX-License-Identifier: MIT
// CI-size versions of the seed paper's two water-analog fills (issue 4), through the real
// pipeline (case file -> ladle-mesh's build_mesh -> Simulation): mass balance of the inlet,
// zero leaks, and the time the fluid reaches the obstacle against its analytic value
// (high speed: free flight of the jet; low speed: mass balance of the rising level).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "ladle/geometry/mesher.hpp"
#include "ladle/integrate/simulation.hpp"

using namespace ladle;

namespace {

struct FillResult {
  double t_reach = -1;          ///< first time fluid touches the bar's underside in the window
  double worst_balance = 0;     ///< max |injected - scheduled| / layer volume
  size_t leaks = 0;
  size_t fluid = 0;
  double injected_particles = 0;
};

/// Runs a seed case at `dx` until `t_end`. With `level_band`, t_reach is when the level in the
/// side bands reaches the bar's underside (y = 54 mm); otherwise the first time fluid lies at
/// y >= 54 mm - 1.5 dx with |x| in [x_lo, x_hi] (mm).
FillResult run_seed(const std::string& case_name, double dx, double t_end, double x_lo, double x_hi,
                    bool level_band = false) {
  CaseConfig c = read_case(std::string(LADLE_SOURCE_DIR) + "/data/cases/" + case_name + ".toml");
  c.dx = dx;
  MeshResult mesh = build_mesh(c);
  SolverSettings s = SolverSettings::from_case(c);
  Simulation sim(s, mesh.particles, &mesh.cavity);
  FillResult r;
  const double y_bar = 0.054 - 1.5 * dx;
  while (sim.time() < t_end) {
    sim.step();
    for (const auto& g : sim.gates())
      r.worst_balance = std::max(r.worst_balance, std::abs(g.injected_volume() - g.scheduled_volume) / g.layer_volume());
    if (level_band && r.t_reach < 0) {
      // The level beside the obstacle: fluid area in the bands 30 <= |x| <= 45 mm over their
      // width (no voids there in a slow fill), compared with the bar's underside.
      double band = 0;
      for (const Vec3& x : sim.fluid().x)
        if (std::abs(x.x()) >= 0.030 && std::abs(x.x()) <= 0.045 && x.y() > 0) band += 1;
      if (band * dx * dx / 0.030 >= 0.054) r.t_reach = sim.time();
    }
    if (!level_band && r.t_reach < 0) {
      const auto& f = sim.fluid();
      for (size_t i = 0; i < f.size(); ++i) {
        const double ax = std::abs(f.x[i].x());
        if (f.x[i].y() >= y_bar && f.x[i].y() < 0.054 && ax >= x_lo * 1e-3 && ax <= x_hi * 1e-3) {
          r.t_reach = sim.time();
          break;
        }
      }
    }
  }
  r.leaks = sim.leaks().size();
  r.fluid = sim.fluid().size();
  if (std::getenv("LADLE_VERBOSE")) {
    double ymax = -1;
    for (const auto& x : sim.fluid().x)
      if (std::abs(x.x()) > 0.010 && std::abs(x.x()) < 0.025) ymax = std::max(ymax, x.y());
    std::printf("t %.3f fluid %zu leaks %zu ymax beside stem %.4f volume %.3g\n", sim.time(), r.fluid, r.leaks, ymax,
                sim.fluid_volume());
  }
  for (const auto& g : sim.gates()) r.injected_particles += double(g.layers_converted * std::int64_t(g.front_layer.size()));
  return r;
}

}  // namespace

TEST(SeedFill, HighSpeedJetStrikesObstacleAtFreeFlightTime) {
  const double dx = 2e-3;
  FillResult r = run_seed("seed-high-speed", dx, 0.05, 0.0, 5.0);
  // Free flight of the jet front from the inlet (its front layer starts dx/2 above y = -20 mm)
  // to the bar's underside at 2.1 m/s against gravity.
  const double v = 2.1, g = 9.81, rise = 0.054 - 1.5 * dx - (-0.020 + 0.5 * dx);
  const double t_free = (v - std::sqrt(v * v - 2 * g * rise)) / g;
  ASSERT_GT(r.t_reach, 0.0) << "the jet never reached the obstacle";
  EXPECT_NEAR(r.t_reach, t_free, 0.1 * t_free);
  EXPECT_LT(r.worst_balance, 1.0);
  EXPECT_EQ(r.leaks, 0u);
  EXPECT_EQ(double(r.fluid), r.injected_particles);  // nothing lost, nothing created
}

TEST(SeedFill, LowSpeedLevelReachesObstacleAtMassBalanceTime) {
  const double dx = 2.5e-3;
  FillResult r = run_seed("seed-low-speed", dx, 1.40, 0, 0, true);
  // Mass balance: cavity area below the bar (100 x 54 mm) plus the gate channel (10 x 20 mm)
  // filled at 0.45 m/s through 10 mm.
  const double t_balance = (0.100 * 0.054 + 0.010 * 0.020) / (0.45 * 0.010);
  ASSERT_GT(r.t_reach, 0.0) << "the level never reached the obstacle";
  EXPECT_NEAR(r.t_reach, t_balance, 0.1 * t_balance);
  EXPECT_LT(r.worst_balance, 1.0);
  EXPECT_EQ(r.leaks, 0u);
  EXPECT_EQ(double(r.fluid), r.injected_particles);
}
