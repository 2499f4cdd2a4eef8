// SPDX-License-Identifier: MIT
// Violent impacts run through at the sound speed "auto" chooses (issue 16; domain/sound_speed.hpp),
// with the instability guard at its default and no leak, through the CAD pipeline:
// - data/cases/validation/impact-2d.toml: a 2D dam break that strikes the far wall, runs up into
//   the ceiling's corner and falls back;
// - data/cases/validation/obstacle-3d.toml: a 3D dam break whose front strikes a box on the floor,
//   then the far wall (SPHERIC benchmark 2 at 1:10).
// Labelled validation: runs of a minute or two, too slow for the sanitizer build.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "ladle/geometry/mesher.hpp"
#include "ladle/integrate/simulation.hpp"
#include "ladle/io/case_config.hpp"
#include "ladle/io/case_keys.hpp"

using namespace ladle;

namespace {

struct ImpactRun {
  double sound_speed = 0, expected_speed = 0;  ///< what "auto" chose, and the rule's speed
  std::string failure;                         ///< the guard's message, empty when it ran through
  double end_time = 0, time = 0;
  size_t leaks = 0;
  long long wall_contacts = 0;
  double penetration = 0;       ///< m, the deepest wall contact
  double max_deviation = 0;     ///< the largest density deviation of any step
  double far_wall_reach = 0;    ///< m, the highest fluid within 3 dx of the far wall (x = far_x)
};

/// Runs a case of data/cases/validation/ to `end_time` (0: the case's), at `sound_speed`.
ImpactRun run_impact(const std::string& name, double far_x, double end_time = 0, Real sound_speed = kAutoValue) {
  CaseConfig c = read_case(std::string(LADLE_SOURCE_DIR) + "/data/cases/validation/" + name + ".toml");
  EXPECT_EQ(c.sound_speed, kAutoValue) << name << " must leave the sound speed to \"auto\"";
  c.sound_speed = sound_speed;
  if (end_time > 0) c.end_time = end_time;
  const MeshResult mesh = build_mesh(c);
  SolverSettings s = SolverSettings::from_case(c);
  ImpactRun r;
  r.expected_speed = s.resolve_sound_speed(mesh.particles, name).speed;
  r.sound_speed = s.sound_speed;
  r.end_time = c.end_time;
  omp_set_num_threads(1);  // ctest runs two tests side by side
  Simulation sim(s, mesh.particles, &mesh.cavity);
  const int up = c.dimension == 2 ? 1 : 2;
  try {
    while (sim.time() < c.end_time) {
      sim.step(c.end_time - sim.time());
      r.max_deviation = std::max(r.max_deviation, sim.diagnostics().max_density_deviation);
      if (sim.step_count() % 20 != 0) continue;
      const FluidParticles& f = sim.fluid();
      for (size_t i = 0; i < f.size(); ++i)
        if (f.x[i].x() > far_x - 3 * c.dx) r.far_wall_reach = std::max(r.far_wall_reach, f.x[i][up]);
    }
  } catch (const InstabilityError& e) {
    r.failure = e.what();
  }
  r.time = sim.time();
  r.leaks = sim.leaks().size();
  r.wall_contacts = sim.wall_contacts();
  r.penetration = sim.max_wall_penetration();
  std::printf("%s: c0 %.4g m/s (rule: ten times %.3g m/s); %s at t = %.4g s; max density deviation %.1f %%; "
              "%zu leaks, %lld wall contacts, deepest %.3g dx; fluid reached %.1f mm up the far wall\n",
              name.c_str(), r.sound_speed, r.expected_speed, r.failure.empty() ? "ran through" : "guard tripped",
              r.time, 100 * r.max_deviation, r.leaks, r.wall_contacts, r.penetration / c.dx, 1e3 * r.far_wall_reach);
  return r;
}

}  // namespace

// The tank is 4L x 2.7L (L = 50 mm), the column L x 2L: auto takes ten times 2 sqrt(g 2L).
TEST(Impacts, DamBreakIntoTheCeilingCornerRunsThroughAtAutoSoundSpeed) {
  const ImpactRun r = run_impact("impact-2d", 0.200);
  EXPECT_NEAR(r.sound_speed, 19.9, 1e-12);
  EXPECT_EQ(r.failure, "");
  EXPECT_NEAR(r.time, r.end_time, 1e-9);
  EXPECT_EQ(r.leaks, 0u);
  EXPECT_GT(r.far_wall_reach, 0.125) << "the run-up must reach the ceiling (135 mm) to test the corner impact";
}

// The same tank at seven times the collapse speed, where a user's dam breaks stopped: before the
// density floor (physics/eos_tait.hpp) the guard tripped here at 0.2125 s in the ceiling's
// corner (29.9 % density); torn liquid no longer carries the density debt whose recompression
// spiked there, and the run goes through (docs/validation.md section 6).
TEST(Impacts, TheCornerImpactRunsThroughAtSevenTimesTheCollapseSpeed) {
  const ImpactRun r = run_impact("impact-2d", 0.200, 0.4, 7.0 * 1.98);
  EXPECT_EQ(r.failure, "");
  EXPECT_NEAR(r.time, r.end_time, 1e-9);
  EXPECT_EQ(r.leaks, 0u);
  EXPECT_GT(r.far_wall_reach, 0.125) << "the run-up must reach the ceiling (135 mm) to test the corner impact";
}

// The 1:10 MARIN tank: the front meets the box at about 0.13 s and the far wall at about 0.17 s.
// CI runs it to 0.25 s, past both impacts; scripts/validate to the case's 0.6 s.
TEST(Impacts, DamBreakOverABoxRunsThroughAtAutoSoundSpeed) {
  const ImpactRun r = run_impact("obstacle-3d", 0.322, 0.25);
  EXPECT_NEAR(r.sound_speed, 14.7, 1e-12);
  EXPECT_EQ(r.failure, "");
  EXPECT_NEAR(r.time, r.end_time, 1e-9);
  EXPECT_EQ(r.leaks, 0u);
  EXPECT_GT(r.far_wall_reach, 0.02) << "the front must reach the far wall and run up it";
}
