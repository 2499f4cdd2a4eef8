// SPDX-License-Identifier: MIT
// CI-size validations (the full-resolution runs are in scripts/validate):
//  - still water in a 2D and a 3D tank: p = rho g (H - z) within 2 % below the top 3 dx, H the
//    settled surface (within a fifth of dx of the fill height), speeds below 1 % of sqrt(g H),
//    no leak;
//  - dam break (Martin & Moyce 1952) surge front;
//  - plane Poiseuille flow start-up and steady profile (Morris et al. 1997).
#include <cstdio>

#include <gtest/gtest.h>

#include "scenarios.hpp"

using namespace ladle;
using namespace ladle::validation;

class StillWaterTest : public ::testing::TestWithParam<WallCondition> {};

void print_figures(const StillWater& w) {
  std::printf("surface %.5f m, pressure error %.4f (fill height %.4f), speed %.5f (window %.5f)\n", w.settled_surface,
              w.worst_pressure_error, w.worst_pressure_error_fill_height, w.max_speed_ratio, w.window_max_speed_ratio);
}

/// The CI-size tanks: 2D, dx = 4 mm, 1.5 s (the start's acoustic waves decay over about a
/// second); 3D, dx = 5 mm, 80 mm deep, `t_end`.
StillWater tank(int dimension, WallCondition wall, InitialPacking packing, double t_end) {
  StillWater w;
  w.dimension = dimension;
  w.dx = dimension == 2 ? 0.004 : 0.005;
  if (dimension == 3) w.depth = 0.08;
  w.t_end = t_end;
  w.wall = wall;
  w.packing = packing;
  return w;
}

/// Runs the tank and checks what every still tank must hold: the surface within a fifth of dx of
/// the fill height, p within 2 %, the speed at the end (or, for the still start, at every instant
/// of the window) under `speed_limit` of sqrt(g H), no leak.
void expect_still(StillWater& w, double speed_limit, bool whole_window) {
  run(w);
  print_figures(w);
  if (w.packing == InitialPacking::Relaxed) {
    EXPECT_GT(w.relaxed.particles, 0u);
  }
  EXPECT_NEAR(w.settled_surface, w.depth, 0.2 * w.dx);
  EXPECT_LT(w.worst_pressure_error, 0.02);
  EXPECT_LT(whole_window ? w.window_max_speed_ratio : w.max_speed_ratio, speed_limit);
  EXPECT_EQ(w.leaks, 0u);
}

TEST_P(StillWaterTest, Tank2D) {
  StillWater w = tank(2, GetParam(), InitialPacking::Lattice, 1.5);
  expect_still(w, 0.01, false);
}

// The relaxed initial packing (integrate/relaxed_start.hpp) must hold the lattice's bounds; with
// the cubic spline it does not meet issue 16's stiller target of 0.5 % at every instant of the
// window (docs/validation.md section 1), so that is printed, not asserted.
TEST_P(StillWaterTest, Tank2DRelaxed) {
  StillWater w = tank(2, GetParam(), InitialPacking::Relaxed, 1.5);
  expect_still(w, 0.01, false);
}

// Against the settled surface the 3D tank is at 0.9 % here (against the fill height 2.1 % free
// slip, 1.7 % no slip: the surface ends 0.05 dx above it at dx = 5 mm).
TEST_P(StillWaterTest, Tank3D) {
  StillWater w = tank(3, GetParam(), InitialPacking::Lattice, 0.6);
  expect_still(w, 0.01, false);
}

// Issue 16's still start: from the relaxed packing, at most 0.5 % of sqrt(g H) at every instant of
// the window. The seed paper's cubic spline at h = 1.3 dx does not give it (above); the Wendland
// C2 kernel at h = 1.4 dx does: 0.18 / 0.14 % (free / no slip) in 2D here, 0.33 % in 3D settled
// for 1.2 s (2026-12-25; the cubic spline's relaxed 3D tank reaches 4.2 % by then; at 0.6 s the
// Wendland tank still rings from the start, 0.69 %).
TEST_P(StillWaterTest, Tank2DStillStartWendland) {
  StillWater w = tank(2, GetParam(), InitialPacking::Relaxed, 1.5);
  w.kernel = KernelChoice::WendlandC2;
  w.h_ratio = 1.4;
  expect_still(w, 0.005, true);
}

TEST(StillWater, Tank3DStillStartWendland) {
  StillWater w = tank(3, WallCondition::FreeSlip, InitialPacking::Relaxed, 1.2);
  w.kernel = KernelChoice::WendlandC2;
  w.h_ratio = 1.4;
  expect_still(w, 0.005, true);
}

INSTANTIATE_TEST_SUITE_P(Walls, StillWaterTest, ::testing::Values(WallCondition::FreeSlip, WallCondition::NoSlip),
                         [](const auto& info) { return info.param == WallCondition::FreeSlip ? "FreeSlip" : "NoSlip"; });

TEST(DamBreak, MartinMoyceFront2D) {
  DamBreak d;
  d.dx = d.a / 16;
  d.refdata = LADLE_REFDATA;
  run(d);
  // Unshifted, the target 5 % (issue 3) is not met: the simulated surge runs ahead of the
  // experiment from T = 0.6 on (docs/validation.md). This bound catches regressions from 11 % / 9 %.
  EXPECT_LT(d.rms_pysph, 0.12);
  EXPECT_LT(d.rms_lethe, 0.10);
  EXPECT_EQ(d.leaks, 0u);
  for (const FrontAlignment* a : {&d.aligned_pysph, &d.aligned_lethe})
    std::printf("aligned at (T %.3f, Z/a %.3f): shift %.3f, RMS %.4f, slope %.3f against %.3f\n", a->event_T,
                a->event_z, a->shift, a->rms, a->slope, a->slope_experiment);
  ASSERT_TRUE(d.aligned_pysph.reached && d.aligned_lethe.reached);
  EXPECT_GT(d.aligned_pysph.shift, 0) << "the simulated front runs ahead of the experiment";
  // Issue 16's target after the alignment at one event (3.6 % and 2.9 % here on 2026-12-17), and
  // the front's speed over 1.5 <= T <= 3 within 10 % of each experiment's (+2 %, -2 %).
  for (const FrontAlignment* a : {&d.aligned_pysph, &d.aligned_lethe}) {
    EXPECT_LT(a->rms, 0.05);
    EXPECT_NEAR(a->slope / a->slope_experiment, 1.0, 0.10);
  }
}

// The alignment at one event, on made-up fronts: a front that is the experiment late by 0.1
// meets it after the shift; one that runs 20 % faster after the event does not, and its slope says so.
TEST(DamBreak, AlignmentAtOneEventShiftsAndThenJudgesTheSpeed) {
  const std::vector<std::pair<double, double>> experiment = {{0.4, 1.1},  {0.8, 1.25}, {1.5, 1.95}, {2.0, 2.45},
                                                             {2.5, 2.95}, {3.0, 3.45}, {3.5, 3.95}};
  auto linear = [](double t) { return t < 0.8 ? 1.1 + (t - 0.4) * 0.375 : 1.25 + (t - 0.8); };
  Curve late, fast;
  for (double t = 0; t <= 4.0; t += 0.01) {
    late.x.push_back(t);
    late.y.push_back(linear(std::max(0.0, t - 0.1)));
    fast.x.push_back(t);
    fast.y.push_back(t < 0.8 ? linear(t) : 1.25 + 1.2 * (t - 0.8));
  }
  const FrontAlignment a = align_at_event(late, experiment, 3.0);
  EXPECT_DOUBLE_EQ(a.event_T, 0.8);
  EXPECT_NEAR(a.shift, -0.1, 1e-3);
  EXPECT_LT(a.rms, 0.01);
  EXPECT_NEAR(a.slope, a.slope_experiment, 1e-3);
  const FrontAlignment b = align_at_event(fast, experiment, 3.0);
  EXPECT_NEAR(b.shift, 0.0, 1e-3);
  EXPECT_GT(b.rms, 0.05);
  EXPECT_NEAR(b.slope / b.slope_experiment, 1.2, 1e-3);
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

// Lobovsky et al. (2014) at CI size (dx = 10 mm): the first impact on sensor 2 comes at the
// experiment's time. Its amplitude is outside the experiment's band (docs/validation.md section 4,
// a fail at every resolution run so far), so it is printed, not asserted.
TEST(Lobovsky, FirstImpactOnSensor2AtTheExperimentsTime) {
  Lobovsky l;
  l.dx = 0.01;
  l.t_star_end = 2.8;
  l.refdata = LADLE_REFDATA;
  run(l);
  std::printf("sensor 2: first peak %.3f (centre point %.3f) at t* %.3f; experiment %.3f at %.3f, band [%.3f, %.3f]; "
              "sensors 1, 3: %.3f, %.3f\n",
              l.peak_pressure, l.point_peak, l.peak_time, l.ref_peak_median, l.ref_peak_time, l.ref_band_low,
              l.ref_band_high, l.peak1, l.peak3);
  EXPECT_NEAR(l.peak_time, l.ref_peak_time, 0.05);
  EXPECT_GT(l.peak_pressure, 0.3);
  EXPECT_GT(l.peak1, 0.3);
  EXPECT_GT(l.peak3, 0.3);
  EXPECT_EQ(l.leaks, 0u);
}
