// SPDX-License-Identifier: MIT
#pragma once
/// The fixed-flow-rate inlet of section 2.4 of the seed paper: four layers of inlet particles
/// behind each gate plane move at the gate velocity with fixed properties (rho0, p = 0). When
/// the front layer has moved dx past its place it becomes fluid and a new layer appears at the
/// back. Positions follow from one number per gate, the distance travelled since the front
/// layer was placed, so no particle bookkeeping can drift.
///
/// The paper keeps the inlet's properties fixed. A pump at a fixed flow rate delivers whatever
/// pressure the fill needs, though: with p = 0 in the inlet, the hydrostatic head of a rising
/// fill pushed fluid back through the gate. So each inlet particle takes, like a ghost, the
/// Shepard pressure of the fluid at its mirror image across the gate plane plus the hydrostatic
/// head between the two (never below zero), and the matching density; its velocity stays the gate's.
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "ladle/core/case_types.hpp"
#include "ladle/boundary/ghost_update.hpp"
#include "ladle/neighbors/sph_source.hpp"
#include "ladle/particles/particle_store.hpp"
#include "ladle/physics/eos_tait.hpp"

namespace ladle {

inline constexpr int kInletLayers = 4;

struct GateInlet {
  std::string name;
  Vec3 normal = Vec3::Zero();          ///< run coordinates, into the cavity
  std::vector<Vec3> front_layer;       ///< positions of layer 0 when freshly placed (dx/2 behind the plane)
  Real open_area = 0.0;                ///< m2 (3D) or m (2D): inlet_open_area of the front layer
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

/// A gate's open area from the particles of one inlet layer, each standing for dx^(d-1):
/// m2 in 3D, m (per unit depth) in 2D.
inline Real inlet_open_area(size_t layer_particles, Real dx, int dimension) {
  return Real(layer_particles) * std::pow(dx, dimension - 1);
}

/// Rebuilds the inlet particles of every gate at time t.
void place_inlet_particles(const std::vector<GateInlet>& gates, Real t, InletParticles& inlet);

/// Advances a gate from t to t + dt (trapezoidal in the schedule); calls emit(position,
/// velocity) for each particle of every layer that becomes fluid.
void advance_gate(GateInlet& gate, Real t, Real dt, const std::function<void(const Vec3&, const Vec3&)>& emit);

/// Pressure, density and mass of n inlet particles at x (gate index gate_of[k]), from the fluid.
/// `add_other_ranks` (several ranks): the fluid's masses count this rank's own particles only,
/// and the unnormalised sums of every inlet particle are added over the ranks before use.
template <class Kernel>
void update_inlet_pressure(const Kernel& kernel, const std::vector<GateInlet>& gates, const int* gate_of,
                           const Vec3* x, size_t n, const SphSource& fluid, const CellGrid& wrap_grid,
                           const TaitEos& eos, const Vec3& gravity, Real volume, Real* rho, Real* p, Real* m,
                           const std::function<void(std::vector<double>&)>& add_other_ranks = {}) {
  auto image_of = [&](size_t k) {
    const GateInlet& gate = gates[size_t(gate_of[k])];
    const Vec3 plane = gate.front_layer.front() + 0.5 * gate.dx * gate.normal;
    return Vec3(x[k] + 2.0 * (plane - x[k]).dot(gate.normal) * gate.normal);
  };
  auto assign = [&](size_t k, const Vec3& image, const ShepardSample& sample) {
    p[k] = sample.weight > 0.05 ? std::max(0.0, sample.p + sample.rho * gravity.dot(x[k] - image)) : 0.0;
    rho[k] = eos.density(p[k]);
    m[k] = rho[k] * volume;
  };
  if (!add_other_ranks) {
    for (size_t k = 0; k < n; ++k) {
      const Vec3 image = image_of(k);
      assign(k, image, shepard_sample(kernel, image, fluid, wrap_grid));
    }
    return;
  }
  std::vector<double> sums(kShepardWidth * n);
  for (size_t k = 0; k < n; ++k) put_sums(shepard_sums(kernel, image_of(k), fluid, wrap_grid), &sums[kShepardWidth * k]);
  add_other_ranks(sums);
  for (size_t k = 0; k < n; ++k) assign(k, image_of(k), normalised(get_sums(&sums[kShepardWidth * k])));
}

}  // namespace ladle
