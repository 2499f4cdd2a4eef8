// SPDX-License-Identifier: MIT
#include "ladle/inlet/gate_inlet.hpp"

#include <cmath>

namespace ladle {

Real GateInlet::injected_volume() const { return Real(layers_converted) * layer_volume(); }

Real GateInlet::layer_volume() const { return Real(front_layer.size()) * std::pow(dx, dimension); }

void place_inlet_particles(const std::vector<GateInlet>& gates, Real t, InletParticles& inlet) {
  inlet.x.clear();
  inlet.v.clear();
  inlet.gate.clear();
  inlet.layer.clear();
  for (size_t g = 0; g < gates.size(); ++g) {
    const GateInlet& gate = gates[g];
    const Vec3 vel = gate.speed(t) * gate.normal;
    for (int k = 0; k < kInletLayers; ++k)
      for (const Vec3& p0 : gate.front_layer) {
        inlet.x.push_back(p0 + (gate.travelled - k * gate.dx) * gate.normal);
        inlet.v.push_back(vel);
        inlet.gate.push_back(int(g));
        inlet.layer.push_back(k);
      }
  }
}

void advance_gate(GateInlet& gate, Real t, Real dt, const std::function<void(const Vec3&, const Vec3&)>& emit) {
  const Real v0 = gate.speed(t), v1 = gate.speed(t + dt);
  gate.travelled += 0.5 * (v0 + v1) * dt;
  gate.scheduled_volume += 0.5 * (v0 + v1) * dt * gate.open_area;
  while (gate.travelled >= gate.dx) {
    gate.travelled -= gate.dx;
    // The front layer sits dx/2 + travelled past the plane: on the fluid lattice when travelled = 0.
    for (const Vec3& p0 : gate.front_layer) emit(p0 + (gate.travelled + gate.dx) * gate.normal, v1 * gate.normal);
    ++gate.layers_converted;
  }
}

}  // namespace ladle
