// SPDX-License-Identifier: MIT
// The inlet of section 2.4: layers turn into fluid once they have moved dx, and the injected
// volume stays within one layer of the schedule's integral, for constant, flow-rate and
// time-table schedules.
#include <gtest/gtest.h>

#include "ladle/inlet/gate_inlet.hpp"

using namespace ladle;

namespace {
GateInlet make_gate(FlowSchedule s) {
  GateInlet g;
  g.dx = 1e-3;
  g.dimension = 2;
  g.normal = Vec3(0, 1, 0);
  for (int i = 0; i < 10; ++i) g.front_layer.emplace_back((i - 4.5) * 1e-3, -0.5e-3, 0);
  g.open_area = 10 * g.dx;
  g.schedule = s;
  return g;
}
}  // namespace

TEST(GateInlet, FourLayersBehindThePlane) {
  FlowSchedule s;
  s.velocity = 2.0;
  GateInlet g = make_gate(s);
  InletParticles p;
  place_inlet_particles({g}, 0.0, p);
  ASSERT_EQ(p.size(), 40u);
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_LT(p.x[i].y(), 0.0);
    EXPECT_NEAR(p.x[i].y(), -(p.layer[i] + 0.5) * 1e-3, 1e-12);
    EXPECT_DOUBLE_EQ(p.v[i].y(), 2.0);
  }
}

TEST(GateInlet, MassBalanceWithinOneLayer) {
  for (int kind = 0; kind < 3; ++kind) {
    FlowSchedule s;
    if (kind == 0) s.velocity = 0.45;
    if (kind == 1) {
      s.kind = ScheduleKind::FlowRate;
      s.flow_rate = 4500e-6;  // 4500 mm2/s per unit depth: 0.45 m/s through 10 mm
    }
    if (kind == 2) {
      s.kind = ScheduleKind::Table;
      s.table = {{0.0, 0.0}, {0.1, 1.0}, {0.3, 0.2}};
    }
    GateInlet g = make_gate(s);
    size_t emitted = 0;
    double t = 0, dt = 7e-6;
    while (t < 0.4) {
      advance_gate(g, t, dt, [&](const Vec3& x, const Vec3& v) {
        ++emitted;
        EXPECT_GT(x.y(), 0.0);
        EXPECT_GE(v.y(), 0.0);
      });
      t += dt;
      const double expected = s.distance(t, g.open_area) * g.open_area;
      ASSERT_LT(std::abs(g.injected_volume() - expected), g.layer_volume()) << "kind " << kind << " t " << t;
      ASSERT_NEAR(g.scheduled_volume, expected, 1e-9 * g.layer_volume() + 1e-3 * expected);
    }
    EXPECT_EQ(emitted, size_t(g.layers_converted) * 10);
    EXPECT_GT(emitted, 100u);
  }
}
