// SPDX-License-Identifier: MIT
#include "ladle/analysis/gate_velocity.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "ladle/io/case_config.hpp"

namespace ladle::analysis {

bool GatePatch::covers(const Vec3& x) const {
  const Vec3 r = x - centre;
  if (circle) {
    const Vec3 lateral = r - r.dot(normal) * normal;
    return lateral.norm() <= radius * (1 + 1e-9);
  }
  if (std::abs(r.dot(u)) > half_u * (1 + 1e-9)) return false;
  return dimension == 2 || std::abs(r.dot(v)) <= half_v * (1 + 1e-9);
}

std::vector<GatePatch> gate_patches_in_run(const CaseConfig& config) {
  std::vector<GatePatch> out;
  for (const auto& g : config.gates) {
    GatePatch p;
    p.name = g.name;
    p.dimension = config.dimension;
    p.circle = g.shape == GateShape::Circle;
    p.radius = 0.5 * g.width;
    const Vec3 w3 = g.width_direction, l3 = g.normal.cross(g.width_direction);
    if (config.dimension == 2) {
      p.centre = config.to_run(g.centre);
      p.normal = config.to_run(g.normal, true);
      if (p.normal.norm() < 1e-12) p.normal = Vec3::UnitY();
      p.normal.normalize();
      p.u = Vec3(-p.normal.y(), p.normal.x(), 0.0);
      // In-plane extent: the projection of the 3D rectangle onto the run's lateral direction.
      const Real ext = g.width * std::abs(config.to_run(w3, true).dot(p.u)) +
                       g.length * std::abs(config.to_run(l3, true).dot(p.u));
      p.half_u = 0.5 * ext;
      p.circle = false;
      if (g.shape == GateShape::Circle) p.half_u = 0.5 * g.width;
    } else {
      p.centre = g.centre;
      p.normal = g.normal.normalized();
      p.u = w3.normalized();
      p.v = l3.normalized();
      p.half_u = 0.5 * g.width;
      p.half_v = 0.5 * g.length;
    }
    out.push_back(p);
  }
  return out;
}

GateSample gate_normal_speed(const GatePatch& gate, const Particles& particles, Real depth) {
  GateSample s;
  double sum = 0;
  for (size_t i = 0; i < particles.size(); ++i) {
    const Vec3& x = particles.position[i];
    const Real along = (x - gate.centre).dot(gate.normal);
    if (!(along > 0 && along <= depth) || !gate.covers(x)) continue;
    sum += particles.velocity[i].dot(gate.normal);
    ++s.particles;
  }
  s.speed = s.particles ? sum / s.particles : std::numeric_limits<double>::quiet_NaN();
  return s;
}

}  // namespace ladle::analysis
