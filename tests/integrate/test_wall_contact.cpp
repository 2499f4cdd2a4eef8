// SPDX-License-Identifier: MIT
// Wall contact and leaks through the whole step (the Stepper's kick_drift and inlets, with
// boundary/wall_guard.hpp): a fluid particle whose centre crossed the wall by less than dx is
// put back r0 inside the cavity, its velocity into the wall removed, and counted; one beyond
// dx is removed and recorded as a leak.
#include <gtest/gtest.h>

#include "ladle/integrate/simulation.hpp"
#include "support/box_case.hpp"

using namespace ladle;

TEST(WallContact, PutsBackShallowCrossingsAndRemovesDeepOnes) {
  test::BoxCase box = test::tank_2d(0.005, Vec3(0.2, 0.2, 0), Vec3(0.05, 0.0, 0), Vec3(0.15, 0.05, 0));
  SolverSettings s;
  s.dimension = 2;
  s.dx = box.dx;
  s.h = 1.3 * box.dx;
  s.sound_speed = 20;
  s.gravity = Vec3(0, -9.81, 0);
  s.lj_r0 = 0.25 * box.dx;
  s.end_time = 1;
  box.support = 2 * s.h;
  const PointCloud mesh = test::make_box_particles(box);
  const ImageGrid cavity = test::make_box_cavity(box);
  Simulation sim(s, mesh, &cavity);
  ASSERT_GT(sim.fluid().size(), 10u);

  // Particle 0: half a spacing into the floor (on a ghost site), moving down; particle 1: two
  // and a half spacings below the floor.
  FluidParticles& f = sim.fluid();
  f.x[0] = Vec3(0.1, -0.5 * box.dx, 0);
  f.v_half[0] = Vec3(0.1, -0.5, 0);
  f.x[1] = Vec3(0.12, -2.5 * box.dx, 0);
  const std::int64_t shallow = f.id[0], deep = f.id[1];
  const size_t before = f.size();
  sim.step();

  EXPECT_EQ(sim.wall_contacts(), 1);
  ASSERT_EQ(sim.leaks().size(), 1u);
  EXPECT_EQ(sim.leaks()[0].id, deep);
  EXPECT_EQ(sim.fluid().size(), before - 1);
  bool found = false;
  for (size_t i = 0; i < sim.fluid().size(); ++i) {
    if (sim.fluid().id[i] != shallow) continue;
    found = true;
    EXPECT_NEAR(sim.fluid().x[i].y(), s.lj_r0, 1e-9) << "put back r0 inside the floor";
    EXPECT_GE(sim.fluid().v_half[i].y(), 0.0) << "no velocity into the wall left";
    EXPECT_NEAR(sim.fluid().v_half[i].x(), 0.1, 0.05) << "the tangential velocity stays";
  }
  EXPECT_TRUE(found);
  // Everything else stayed in the cavity.
  for (const Vec3& x : sim.fluid().x) EXPECT_GE(x.y(), 0.0);
}
