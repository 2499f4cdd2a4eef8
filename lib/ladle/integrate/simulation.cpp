// SPDX-License-Identifier: MIT
#include "ladle/integrate/simulation.hpp"

namespace ladle {

std::optional<DistanceImage> distance_image(const ImageGrid* cavity) {
  if (!cavity) return std::nullopt;
  const PointField* sdf = cavity->find("signed_distance");
  if (!sdf) return std::nullopt;
  DistanceImage d;
  d.origin = cavity->origin;
  d.spacing = cavity->spacing;
  d.cells = cavity->cells;
  d.values = sdf->values;
  return d;
}

namespace {
WallGuardGeometry guard_geometry(const Domain& dm) {
  const SolverSettings& s = dm.settings;
  // The deep-inside lookup uses the fluid grid's cells (h), so it costs one cell lookup.
  return WallGuardGeometry{s.dimension, s.dx, s.lj_r0, s.periodic_axis, dm.lo, dm.hi, s.h};
}
}  // namespace

Simulation::Simulation(const SolverSettings& settings, const PointCloud& mesh, const ImageGrid* cavity)
    : domain_(settings, mesh),
      guard_(guard_geometry(domain_), distance_image(cavity)),
      stepper_(make_stepper(domain_, guard_, ranks_)) {}

}  // namespace ladle
