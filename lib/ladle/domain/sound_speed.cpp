// SPDX-License-Identifier: MIT
#include "ladle/domain/sound_speed.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "ladle/core/text.hpp"
#include "ladle/domain/solver_settings.hpp"
#include "ladle/inlet/gate_inlet.hpp"
#include "ladle/particles/particle_kind.hpp"

namespace ladle {

Real ExpectedSpeed::auto_sound_speed() const { return std::ceil(kSoundSpeedFactor * speed * 10.0 - 1e-9) / 10.0; }

namespace {

/// The highest speed of a schedule: it is piecewise linear, so at one of its nodes.
Real top_scheduled_speed(const FlowSchedule& schedule, Real open_area) {
  Real v = schedule.speed(0.0, open_area);
  for (const auto& node : schedule.table) v = std::max(v, schedule.speed(node.first, open_area));
  return v;
}

}  // namespace

ExpectedSpeed expected_top_speed(const SolverSettings& s, const PointCloud& mesh, const std::string& mesh_file) {
  const auto& kind = mesh.require("kind", 1, mesh_file).values;
  const auto& gate_id = mesh.require("gate_id", 1, mesh_file).values;
  const auto& layer = mesh.require("layer", 1, mesh_file).values;
  const Real g = s.gravity.norm();
  const Vec3 up = g > 0 ? Vec3(-s.gravity / g) : Vec3::Zero();
  Real wall_lo = 1e300, wall_hi = -1e300, fluid_lo = 1e300, fluid_hi = -1e300;
  std::vector<Real> gate_height(s.gates.size(), 0.0);
  std::vector<size_t> gate_front(s.gates.size(), 0);
  for (size_t i = 0; i < mesh.points.size(); ++i) {
    const Real z = mesh.points[i].dot(up);
    switch (static_cast<ParticleKind>(int(kind[i]))) {
      case ParticleKind::Wall: wall_lo = std::min(wall_lo, z), wall_hi = std::max(wall_hi, z); break;
      case ParticleKind::Fluid: fluid_lo = std::min(fluid_lo, z), fluid_hi = std::max(fluid_hi, z); break;
      case ParticleKind::Inlet: {
        const size_t gi = size_t(gate_id[i]);
        if (int(layer[i]) != 0 || gi >= s.gates.size()) break;  // Domain names a bad gate id
        gate_height[gi] += z;
        ++gate_front[gi];
        break;
      }
      case ParticleKind::Ghost: break;
    }
  }
  if (wall_lo > wall_hi) wall_lo = wall_hi = 0.0;
  ExpectedSpeed top;
  auto consider = [&](Real v, std::string source) {
    if (v > top.speed) top = ExpectedSpeed{v, std::move(source)};
  };
  for (size_t gi = 0; gi < s.gates.size(); ++gi) {
    if (gate_front[gi] == 0) continue;
    const Real v = top_scheduled_speed(s.gates[gi].schedule, inlet_open_area(gate_front[gi], s.dx, s.dimension));
    const Real fall = std::max(0.0, gate_height[gi] / Real(gate_front[gi]) - wall_lo);
    consider(std::sqrt(v * v + 2.0 * g * fall),
             "gate '" + s.gates[gi].name + "': " + printf_string("%.3g m/s plus a free fall of %.3g m", v, fall));
  }
  if (fluid_lo <= fluid_hi) {
    const Real top_z = fluid_hi + 0.5 * s.dx, depth = top_z - (fluid_lo - 0.5 * s.dx);
    consider(2.0 * std::sqrt(g * depth),
             printf_string("the initial fluid's collapse, 2 sqrt(g H) with H = %.3g m", depth));
    const Real fall = std::max(0.0, top_z - wall_lo);
    consider(std::sqrt(2.0 * g * fall),
             printf_string("the initial fluid's free fall of %.3g m to the mold's bottom", fall));
  }
  if (top.source.empty())
    consider(std::sqrt(2.0 * g * (wall_hi - wall_lo)),
             printf_string("a free fall over the mold's height, %.3g m", wall_hi - wall_lo));
  return top;
}

}  // namespace ladle
