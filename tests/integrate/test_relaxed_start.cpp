// SPDX-License-Identifier: MIT
// The relaxed initial packing (integrate/relaxed_start.hpp): the shift drives the colour
// gradient of the jittered lattice down, keeps each particle near its site, inside the mold and
// under the block's surface, gives the same packing on any number of threads, and sets the
// blocks to hydrostatic density again from their new heights.
#include <omp.h>

#include <gtest/gtest.h>

#include <cmath>

#include "ladle/integrate/simulation.hpp"
#include "support/box_case.hpp"

using namespace ladle;

namespace {
struct Tank {
  test::BoxCase box;
  SolverSettings settings;
  PointCloud mesh;
  ImageGrid cavity;
};

Tank half_full_tank(int dimension, InitialPacking packing) {
  Tank t;
  const double dx = 0.005;
  t.box = dimension == 2 ? test::tank_2d(dx, Vec3(0.1, 0.1, 0), Vec3::Zero(), Vec3(0.1, 0.05, 0)) : test::BoxCase{};
  if (dimension == 3) {
    t.box.dimension = 3;
    t.box.dx = dx;
    t.box.hi = Vec3(0.06, 0.06, 0.04);
    t.box.fluid_hi = Vec3(0.06, 0.03, 0.04);
  }
  SolverSettings& s = t.settings;
  s.dimension = dimension;
  s.dx = dx;
  s.h = 1.3 * dx;
  s.sound_speed = 10;
  s.lj_r0 = 0.25 * dx;
  s.end_time = 1;
  s.initial_packing = packing;
  t.box.support = 2 * s.h;
  t.mesh = test::make_box_particles(t.box);
  t.cavity = test::make_box_cavity(t.box);
  return t;
}
}  // namespace

TEST(RelaxedStart, DrivesTheColourGradientDownAndKeepsTheBlockInPlace) {
  for (int dimension : {2, 3}) {
    Tank t = half_full_tank(dimension, InitialPacking::Relaxed);
    Tank lattice = half_full_tank(dimension, InitialPacking::Lattice);
    Simulation sim(t.settings, t.mesh, &t.cavity);
    Simulation kept(lattice.settings, lattice.mesh, &lattice.cavity);
    const RelaxedStart& r = sim.relaxed_start();
    std::printf("%dD: %zu particles, %zu fixed, %d sweeps, max |grad C| h %.3g -> %.3g, mean move %.3f dx, %.3f s\n",
                dimension, r.particles, r.fixed, r.sweeps, r.residual_jittered, r.residual, r.mean_displacement,
                r.seconds);
    ASSERT_EQ(r.particles, sim.fluid().size());
    EXPECT_GT(r.sweeps, 5);
    EXPECT_LT(r.residual, 0.2 * r.residual_jittered);
    EXPECT_GT(r.mean_displacement, 0.02);
    EXPECT_EQ(kept.relaxed_start().particles, 0u);

    const double dx = t.settings.dx, top = t.box.fluid_hi.y() - 0.5 * dx;
    const Real g = 9.81, rho0 = t.settings.rho0;
    for (size_t i = 0; i < sim.fluid().size(); ++i) {
      const Vec3& x = sim.fluid().x[i];
      const Vec3& site = kept.fluid().x[i];  // same mesh, same order
      EXPECT_LE((x - site).norm(), 0.5 * dx + 1e-12) << i;
      EXPECT_GE(sim.wall_guard().signed_distance(x), t.settings.lj_r0) << i << " at " << x.transpose() << " site " << site.transpose();
      EXPECT_LE(x.y(), top + 0.2 * dx + 1e-12) << i;
      EXPECT_NEAR(sim.fluid().p[i], rho0 * g * (top - x.y() + 0.5 * dx), 1e-9 * rho0 * g) << i;
      EXPECT_DOUBLE_EQ(sim.fluid().m[i], sim.fluid().rho[i] * std::pow(dx, dimension));
    }
  }
}

TEST(RelaxedStart, SamePackingOnOneAndTwoThreads) {
  Tank t = half_full_tank(2, InitialPacking::Relaxed);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  Simulation one(t.settings, t.mesh, &t.cavity);
  omp_set_num_threads(2);
  Simulation two(t.settings, t.mesh, &t.cavity);
  omp_set_num_threads(threads);
  ASSERT_EQ(one.fluid().size(), two.fluid().size());
  for (size_t i = 0; i < one.fluid().size(); ++i) ASSERT_EQ(one.fluid().x[i], two.fluid().x[i]) << i;
  EXPECT_EQ(one.relaxed_start().sweeps, two.relaxed_start().sweeps);
}

// A run resumed from a checkpoint takes its packing from the checkpoint: the relaxation is not
// run again (it would be thrown away by read_state), and the run goes on bit for bit.
TEST(RelaxedStart, ResumeTakesThePackingFromTheCheckpoint) {
  Tank t = half_full_tank(2, InitialPacking::Relaxed);
  Simulation first(t.settings, t.mesh, &t.cavity);
  ASSERT_GT(first.relaxed_start().particles, 0u);
  for (int k = 0; k < 20; ++k) first.step();
  StateWriter saved;
  first.write_state(saved);
  for (int k = 0; k < 20; ++k) first.step();

  Simulation resumed(t.settings, t.mesh, &t.cavity, StartFrom::Checkpoint);
  EXPECT_EQ(resumed.relaxed_start().particles, 0u);
  EXPECT_EQ(resumed.relaxed_start().sweeps, 0);
  StateReader in(saved.bytes());
  resumed.read_state(in);
  EXPECT_TRUE(in.at_end());
  for (int k = 0; k < 20; ++k) resumed.step();
  EXPECT_EQ(resumed.step_count(), first.step_count());
  EXPECT_TRUE(resumed.fluid().x == first.fluid().x) << "positions differ after the restart";
  EXPECT_TRUE(resumed.fluid().v == first.fluid().v);
  EXPECT_TRUE(resumed.fluid().rho == first.fluid().rho);
}
