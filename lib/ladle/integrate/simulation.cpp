// SPDX-License-Identifier: MIT
#include "ladle/integrate/simulation.hpp"

#include "ladle/physics/eos_tait.hpp"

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

std::optional<AirModel> air_model(const SolverSettings& s, const ImageGrid* cavity) {
  // Periodic runs (validation channels) have no air: the labels do not wrap around the period.
  if (!s.air.enabled() || !cavity || s.periodic_axis >= 0) return std::nullopt;
  const TaitEos eos(s.rho0, s.sound_speed, s.tension_limit);  // B = p0 of Eq. (11), and its floor
  return AirModel(s.air, cavity_mask_from_grid(*cavity, s.dimension, "cavity.vti"), s.dx, s.h, eos.p0,
                  -eos.min_pressure);
}
}  // namespace

Simulation::Simulation(const SolverSettings& settings, const PointCloud& mesh, const ImageGrid* cavity,
                       StartFrom start, RankExchange* ranks)
    : domain_(settings, mesh),
      guard_(guard_geometry(domain_), distance_image(cavity)),
      relaxed_(start == StartFrom::Mesh ? relax_fluid_blocks(domain_, guard_) : RelaxedStart{}),
      air_(air_model(domain_.settings, cavity)),
      ranks_(ranks ? *ranks : single_rank_),
      stepper_(make_stepper(domain_, guard_, ranks_, air_ ? &*air_ : nullptr)) {
  ranks_.start(domain_);
}

void Simulation::write_state(StateWriter& out) const {
  domain_.write_state(out);
  out.put<std::uint8_t>(air_.has_value());
  if (air_) air_->write_state(out);
  ranks_.write_state(out);
}

void Simulation::read_state(StateReader& in, int written_by) {
  domain_.read_state(in);
  if (in.get<std::uint8_t>() != std::uint8_t(air_.has_value()))
    throw StateFileError("written with another [air] model");
  if (air_) air_->read_state(in);
  if (written_by == 0 || written_by == ranks_.ranks()) ranks_.read_state(in);
  else if (written_by > 1) in.get_string();  // another decomposition's block
}

}  // namespace ladle
