// SPDX-License-Identifier: MIT
// The Domain (what one rank owns and checkpoints): particle ids unique across ranks, the
// particle sets built from a mesh, the hydrostatic start, the state round trip, and the
// solver's refusal of a mesh sampled at another dx.
#include <gtest/gtest.h>

#include <set>

#include "ladle/core/error.hpp"
#include "ladle/domain/domain.hpp"
#include "support/box_case.hpp"

using namespace ladle;

namespace {

test::BoxCase tank() { return test::tank_2d(0.01, Vec3(0.3, 0.3, 0), Vec3(0.0, 0.0, 0), Vec3(0.1, 0.2, 0)); }

SolverSettings tank_settings() {
  SolverSettings s;
  s.dimension = 2;
  s.dx = 0.01;
  s.h = 0.013;
  s.lj_r0 = 0.0025;
  s.sound_speed = 20;
  return s;
}

}  // namespace

TEST(ParticleIds, StrideKeepsRanksApart) {
  std::set<std::int64_t> seen;
  std::vector<ParticleIds> ranks;
  for (int r = 0; r < 4; ++r) ranks.emplace_back(r, 4);
  for (int k = 0; k < 100; ++k)
    for (auto& ids : ranks) EXPECT_TRUE(seen.insert(ids.take()).second);
  ParticleIds one;
  EXPECT_EQ(one.take(), 0);
  EXPECT_EQ(one.take(), 1);
  one.set_next(41);
  EXPECT_EQ(one.take(), 41);
}

TEST(Domain, BuildsTheParticleSetsAtHydrostaticDensity) {
  const auto box = tank();
  const PointCloud mesh = test::make_box_particles(box);
  const SolverSettings s = tank_settings();
  const Domain dm(s, mesh);
  EXPECT_EQ(dm.fluid.size(), 10u * 20u);
  EXPECT_GT(dm.ghosts.size(), 0u);
  EXPECT_GT(dm.walls.size(), 0u);
  EXPECT_EQ(dm.ids.next(), std::int64_t(dm.fluid.size()));
  // Compressed by its own weight: at rest density the block is 1 + p/(rho0 c^2) larger, with
  // the mean head p = rho0 g H / 2 (Tait to first order; the second order is 4e-7 here).
  EXPECT_NEAR(dm.fluid_volume(), 0.1 * 0.2 * (1 + 1000.0 * 9.81 * 0.1 / (1000.0 * 20 * 20)), 1e-6);
  // The deepest row's centre lies dx/2 above the floor: rho0 g (H - dx/2).
  double p_max = 0.0;
  for (double p : dm.fluid.p) p_max = std::max(p_max, p);
  EXPECT_NEAR(p_max, 1000.0 * 9.81 * (0.2 - 0.005), 1e-6);
  for (int a = 0; a < 2; ++a) {
    EXPECT_LT(dm.lo[a], -2 * s.h);
    EXPECT_GT(dm.hi[a], 0.3 + 2 * s.h);
  }
  EXPECT_DOUBLE_EQ(dm.lo.z(), -s.h);
}

TEST(Domain, StateRoundTripAndFingerprint) {
  const PointCloud mesh = test::make_box_particles(tank());
  Domain a(tank_settings(), mesh);
  a.time = 0.125;
  a.steps = 7;
  a.leaks.push_back(Leak{0.1, 3, Vec3(1, 2, 3), Vec3(4, 5, 6)});
  a.ids.take();
  StateWriter out;
  a.write_state(out);
  Domain b(tank_settings(), mesh);
  StateReader in(out.bytes());
  b.read_state(in);
  EXPECT_TRUE(in.at_end());
  EXPECT_EQ(b.time, 0.125);
  EXPECT_EQ(b.steps, 7);
  EXPECT_EQ(b.ids.next(), a.ids.next());
  ASSERT_EQ(b.leaks.size(), 1u);
  EXPECT_EQ(b.leaks[0].id, 3);
  EXPECT_EQ(b.fluid.x, a.fluid.x);

  // Reordered ghosts are another layout: the state is refused.
  Domain c(tank_settings(), mesh);
  std::vector<std::uint32_t> reversed(c.ghosts.size());
  for (size_t k = 0; k < reversed.size(); ++k) reversed[k] = std::uint32_t(reversed.size() - 1 - k);
  c.reorder_ghosts(reversed);
  StateReader again(out.bytes());
  EXPECT_THROW(c.read_state(again), StateFileError);
}

TEST(SolverSettings, RefusesAMeshOfAnotherDx) {
  PointCloud mesh = test::make_box_particles(tank());
  SolverSettings s = tank_settings();
  mesh.metadata["dimension"] = "2";
  mesh.metadata["dx"] = "0.01";
  EXPECT_NO_THROW(s.check_mesh(mesh, "mesh/particles.vtp"));
  s.dx = 0.005;
  try {
    s.check_mesh(mesh, "mesh/particles.vtp");
    FAIL() << "a mesh of dx = 10 mm passed for a case of 5 mm";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("mesh/particles.vtp"), std::string::npos) << what;
    EXPECT_NE(what.find("dx = 10 mm"), std::string::npos) << what;
    EXPECT_NE(what.find("ladle-mesh"), std::string::npos) << what;
  }
  s.dx = 0.01;
  s.dimension = 3;
  EXPECT_THROW(s.check_mesh(mesh, "mesh/particles.vtp"), InputError);
}
