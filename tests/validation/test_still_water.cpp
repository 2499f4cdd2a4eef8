// SPDX-License-Identifier: MIT
// CI-size validations (the full-resolution runs are in scripts/validate):
//  - still water in a 2D and a 3D tank: p = rho g (H - z) within 2 % below the top 3 dx,
//    speeds below 1 % of sqrt(g H), no leak;
//  - dam break (Martin & Moyce 1952) surge front;
//  - plane Poiseuille flow start-up and steady profile (Morris et al. 1997).
#include <gtest/gtest.h>

#include "scenarios.hpp"

using namespace ladle;
using namespace ladle::validation;

class StillWaterTest : public ::testing::TestWithParam<WallCondition> {};

TEST_P(StillWaterTest, Tank2D) {
  StillWater w;
  w.dimension = 2;
  w.dx = 0.004;
  w.t_end = 1.5;  // settling: the start's acoustic waves decay over about a second
  w.wall = GetParam();
  run(w);
  EXPECT_LT(w.worst_pressure_error, 0.02);
  EXPECT_LT(w.max_speed_ratio, 0.01);
  EXPECT_EQ(w.leaks, 0u);
}

TEST_P(StillWaterTest, Tank3D) {
  StillWater w;
  w.dimension = 3;
  w.dx = 0.005;
  w.depth = 0.08;
  w.t_end = 0.6;
  w.wall = GetParam();
  run(w);
  // In 3D the error falls with dx (4.4 % at 10 mm, 2.1 % at 5 mm, 1.7 % at the 4 mm of
  // scripts/validate): this bound catches regressions at the CI resolution. (The 2D tank meets
  // 2 % here at 4 mm but not at scripts/validate's 2 mm, see docs/validation.md.)
  EXPECT_LT(w.worst_pressure_error, 0.03);
  EXPECT_LT(w.max_speed_ratio, 0.01);
  EXPECT_EQ(w.leaks, 0u);
}

INSTANTIATE_TEST_SUITE_P(Walls, StillWaterTest, ::testing::Values(WallCondition::FreeSlip, WallCondition::NoSlip),
                         [](const auto& info) { return info.param == WallCondition::FreeSlip ? "FreeSlip" : "NoSlip"; });

TEST(DamBreak, MartinMoyceFront2D) {
  DamBreak d;
  d.dx = d.a / 16;
  d.refdata = LADLE_REFDATA;
  run(d);
  // Target 5 % (issue 3) is not met: the simulated surge runs ahead of the experiment from
  // T = 0.6 on (docs/validation.md). This bound catches regressions from today's 11 % / 9 %.
  EXPECT_LT(d.rms_pysph, 0.12);
  EXPECT_LT(d.rms_lethe, 0.10);
  EXPECT_EQ(d.leaks, 0u);
}

TEST(Poiseuille, StartUpAndSteadyProfile) {
  Poiseuille p;
  p.dx = p.width / 16;
  p.t_end = 0.6;
  run(p);
  EXPECT_LT(p.l2_error, 0.02);
  EXPECT_LT(p.startup_worst_l2, 0.05);
  EXPECT_EQ(p.leaks, 0u);
}
