// SPDX-License-Identifier: MIT
#pragma once
/// The fixed-flow-rate inlet of section 2.4 of the seed paper: four layers of inlet particles
/// behind each gate plane move at the gate velocity with fixed properties (rho0, p = 0). When
/// the front layer has moved dx past its place it becomes fluid and a new layer appears at the
/// back. Positions follow from one number per gate, the distance travelled since the front
/// layer was placed, so no particle bookkeeping can drift.
#include <functional>
#include <string>
#include <vector>

#include "ladle/io/case_config.hpp"
#include "ladle/particles/particle_store.hpp"

namespace ladle {

inline constexpr int kInletLayers = 4;

struct GateInlet {
  std::string name;
  Vec3 normal = Vec3::Zero();          ///< run coordinates, into the cavity
  std::vector<Vec3> front_layer;       ///< positions of layer 0 when freshly placed (dx/2 behind the plane)
  Real open_area = 0.0;                ///< m2 (3D) or m (2D): particles per layer * dx^(d-1)
  FlowSchedule schedule;
  Real travelled = 0.0;                ///< m, distance the front layer moved since its placement
  std::int64_t layers_converted = 0;
  Real scheduled_volume = 0.0;         ///< integral of speed * area over time so far
  Real dx = 0.0;
  int dimension = 2;

  Real speed(Real t) const { return schedule.speed(t, open_area); }
  /// Volume turned into fluid so far (m3 in 3D, m2 in 2D).
  Real injected_volume() const;
  /// Volume of one layer: the largest allowed gap between injected and scheduled volume.
  Real layer_volume() const;
};

/// Rebuilds the inlet particles of every gate at time t.
void place_inlet_particles(const std::vector<GateInlet>& gates, Real t, InletParticles& inlet);

/// Advances a gate from t to t + dt (trapezoidal in the schedule); calls emit(position,
/// velocity) for each particle of every layer that becomes fluid.
void advance_gate(GateInlet& gate, Real t, Real dt, const std::function<void(const Vec3&, const Vec3&)>& emit);

}  // namespace ladle
