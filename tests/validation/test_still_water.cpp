// SPDX-License-Identifier: MIT
// Still water in a tank (CI size): after settling, the pressure along the depth follows
// rho g (H - z) within 2 % below the top 3 dx, speeds stay below 1 % of sqrt(g H), and no
// particle crosses a wall.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>

#include "ladle/integrate/simulation.hpp"
#include "support/box_case.hpp"

using namespace ladle;

namespace {
struct StillWaterResult {
  double worst_pressure_error = 0.0;  // max over layers of |<p> - p_exact| / p_exact
  double max_speed = 0.0;
  size_t leaks = 0;
  size_t fluid = 0;
};

StillWaterResult run_still_water(int dim, double dx, double depth, double t_end, WallCondition wall) {
  test::BoxCase box;
  box.dimension = dim;
  box.dx = dx;
  box.lo = Vec3::Zero();
  box.hi = Vec3(0.1, depth * 1.2, dim == 3 ? 0.05 : 0.0);
  box.fluid_lo = Vec3::Zero();
  box.fluid_hi = Vec3(0.1, depth, dim == 3 ? 0.05 : 0.0);
  SolverSettings s;
  s.dimension = dim;
  s.dx = dx;
  s.h = 1.3 * dx;
  box.support = 2 * s.h;
  s.rho0 = 1000;
  s.gravity = dim == 3 ? Vec3(0, -9.81, 0) : Vec3(0, -9.81, 0);
  s.sound_speed = 10 * std::sqrt(9.81 * depth);
  s.viscosity = 1e-3;
  s.alpha = 0.05;
  s.wall = wall;
  s.lj_r0 = 0.25 * dx;
  PointCloud mesh = test::make_box_particles(box);
  ImageGrid cavity = test::make_box_cavity(box);
  Simulation sim(s, mesh, &cavity);
  // Settle for 70 % of the time, then average the pressure error over the rest (acoustic
  // waves of a weakly compressible fluid ring on for a while).
  const double g = 9.81;
  std::map<long, std::pair<double, int>> layers;  // depth bin -> (sum of p - p_exact, count)
  int samples = 0;
  while (sim.time() < t_end) {
    sim.step();
    if (sim.time() > 0.7 * t_end && sim.step_count() % 50 == 0) {
      ++samples;
      const auto& f = sim.fluid();
      for (size_t i = 0; i < f.size(); ++i) {
        long bin = std::lround(f.x[i].y() / dx - 0.5);
        layers[bin].first += f.p[i] - s.rho0 * g * (depth - f.x[i].y());
        layers[bin].second += 1;
      }
    }
  }
  StillWaterResult r;
  r.max_speed = sim.diagnostics().max_speed;
  r.leaks = sim.leaks().size();
  r.fluid = sim.fluid().size();
  for (auto& [bin, sum] : layers) {
    const double z = (bin + 0.5) * dx;
    if (z > depth - 3 * dx) continue;
    const double exact = s.rho0 * g * (depth - z);
    const double err = std::abs(sum.first / sum.second) / exact;
    r.worst_pressure_error = std::max(r.worst_pressure_error, err);
    if (std::getenv("LADLE_VERBOSE"))
      std::printf("bin %ld z %.4f n %d mean error %.2f Pa exact %.2f rel %.4f\n", bin, z, sum.second / std::max(samples, 1),
                  sum.first / sum.second, exact, err);
  }
  return r;
}
}  // namespace

TEST(StillWater, Tank2DFreeSlip) {
  const double depth = 0.1;
  auto r = run_still_water(2, 0.004, depth, 1.0, WallCondition::FreeSlip);
  EXPECT_LT(r.worst_pressure_error, 0.02);
  EXPECT_LT(r.max_speed, 0.01 * std::sqrt(9.81 * depth));
  EXPECT_EQ(r.leaks, 0u);
}

TEST(StillWater, Tank2DNoSlip) {
  const double depth = 0.1;
  auto r = run_still_water(2, 0.004, depth, 1.0, WallCondition::NoSlip);
  EXPECT_LT(r.worst_pressure_error, 0.02);
  EXPECT_LT(r.max_speed, 0.01 * std::sqrt(9.81 * depth));
  EXPECT_EQ(r.leaks, 0u);
}
