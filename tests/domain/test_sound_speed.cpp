// SPDX-License-Identifier: MIT
// sound_speed = "auto" (domain/sound_speed.hpp): ten times the fastest speed a case can reach,
// from its mesh: a dam break's collapse, a gate's speed plus its fall, the mold's height.
#include <gtest/gtest.h>

#include <cmath>

#include "ladle/core/error.hpp"
#include "ladle/domain/domain.hpp"
#include "ladle/io/case_keys.hpp"
#include "support/box_case.hpp"

using namespace ladle;

namespace {

constexpr double kG = 9.81;

SolverSettings settings_2d(double dx) {
  SolverSettings s;
  s.dimension = 2;
  s.dx = dx;
  s.h = 1.3 * dx;
  s.lj_r0 = 0.25 * dx;
  s.sound_speed = kAutoValue;
  return s;
}

/// A gate's first inlet layer: `count` particles at height y, dx apart along x.
void add_gate_layer(PointCloud& mesh, int gate, int count, double dx, double y) {
  auto field = [&](const char* name) -> std::vector<double>& {
    for (PointField& f : mesh.fields)
      if (f.name == name) return f.values;
    throw std::logic_error(name);
  };
  auto& kind = field("kind");
  auto& normal = field("normal");
  auto& detect = field("detecting_point");
  auto& measure = field("measure");
  auto& gate_id = field("gate_id");
  auto& layer = field("layer");
  for (int i = 0; i < count; ++i) {
    const Vec3 x(0.1 + i * dx, y, 0);
    mesh.points.push_back(x);
    kind.push_back(double(ParticleKind::Inlet));
    for (double v : {0.0, -1.0, 0.0}) normal.push_back(v);
    for (int a = 0; a < 3; ++a) detect.push_back(x[a]);
    measure.push_back(dx * dx);
    gate_id.push_back(gate);
    layer.push_back(0);
  }
}

}  // namespace

TEST(SoundSpeed, DamBreakTakesTheCollapseSpeed) {
  // Water 0.1 x 0.2 m in a 0.3 m tank: Ritter's front 2 sqrt(g H) = 2.80 m/s beats the free fall
  // from its top, sqrt(2 g H) = 1.98 m/s.
  const PointCloud mesh =
      test::make_box_particles(test::tank_2d(0.01, Vec3(0.3, 0.3, 0), Vec3(0, 0, 0), Vec3(0.1, 0.2, 0)));
  SolverSettings s = settings_2d(0.01);
  const ExpectedSpeed top = s.resolve_sound_speed(mesh, "mesh");
  EXPECT_NEAR(top.speed, 2.0 * std::sqrt(kG * 0.2), 1e-12);
  EXPECT_NE(top.source.find("collapse"), std::string::npos) << top.source;
  EXPECT_DOUBLE_EQ(s.sound_speed, 28.1);  // 28.01 m/s rounded up to 0.1 m/s
  const Domain dm(s, mesh);
  EXPECT_DOUBLE_EQ(dm.settings.sound_speed, 28.1);
}

TEST(SoundSpeed, GateAddsItsFallToTheMoldBottom) {
  PointCloud mesh = test::make_box_particles(test::tank_2d(0.01, Vec3(0.3, 0.3, 0), Vec3(0, 0, 0), Vec3(0, 0, 0)));
  add_gate_layer(mesh, 0, 5, 0.01, 0.25);
  SolverSettings s = settings_2d(0.01);
  Gate gate;
  gate.name = "top";
  gate.schedule.kind = ScheduleKind::Velocity;
  gate.schedule.velocity = 1.5;
  s.gates = {gate};
  // The bottom wall's Type I particles lie on y = 0.
  EXPECT_NEAR(expected_top_speed(s, mesh, "mesh").speed, std::sqrt(1.5 * 1.5 + 2 * kG * 0.25), 1e-12);
  // A flow rate over the 5 dx open width, and a table's highest node.
  s.gates[0].schedule.kind = ScheduleKind::FlowRate;
  s.gates[0].schedule.flow_rate = 0.1;  // m2/s over 0.05 m: 2 m/s
  EXPECT_NEAR(expected_top_speed(s, mesh, "mesh").speed, std::sqrt(4.0 + 2 * kG * 0.25), 1e-12);
  s.gates[0].schedule.kind = ScheduleKind::Table;
  s.gates[0].schedule.table = {{0.0, 0.0}, {0.1, 3.0}, {1.0, 1.0}};
  const ExpectedSpeed top = expected_top_speed(s, mesh, "mesh");
  EXPECT_NEAR(top.speed, std::sqrt(9.0 + 2 * kG * 0.25), 1e-12);
  EXPECT_NE(top.source.find("gate 'top'"), std::string::npos) << top.source;
}

TEST(SoundSpeed, ANumberStaysAndTheRuleIsStillReported) {
  const PointCloud mesh =
      test::make_box_particles(test::tank_2d(0.01, Vec3(0.3, 0.3, 0), Vec3(0, 0, 0), Vec3(0.1, 0.2, 0)));
  SolverSettings s = settings_2d(0.01);
  s.sound_speed = 15;
  EXPECT_NEAR(s.resolve_sound_speed(mesh, "mesh").auto_sound_speed(), 28.1, 1e-12);
  EXPECT_EQ(s.sound_speed, 15);
}

TEST(SoundSpeed, WithoutGateOrFluidTheMoldHeightRules) {
  const PointCloud mesh = test::make_box_particles(test::tank_2d(0.01, Vec3(0.3, 0.4, 0), Vec3(0, 0, 0), Vec3(0, 0, 0)));
  SolverSettings s = settings_2d(0.01);
  EXPECT_NEAR(expected_top_speed(s, mesh, "mesh").speed, std::sqrt(2 * kG * 0.4), 1e-12);
  s.gravity = Vec3::Zero();
  EXPECT_THROW(s.resolve_sound_speed(mesh, "mesh"), InputError);
  EXPECT_THROW(Domain(s, mesh), std::logic_error);  // "auto" left unresolved is a programming error
}
