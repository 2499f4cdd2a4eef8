// SPDX-License-Identifier: MIT
#pragma once
/// One SPH fill on one rank, assembled from its parts: the Domain (the particles and the
/// clock, domain/domain.hpp), the WallGuard (signed distance, put-back, leak test,
/// boundary/wall_guard.hpp), the AirModel (entrapped air, air/air_model.hpp; it needs the
/// cavity image) and the Stepper built once for the settings (the phases of a step,
/// integrate/stepper.hpp). Programs and tests use this; an MPI driver assembles the
/// same parts with its own RankExchange.
#include <memory>
#include <optional>
#include <string_view>

#include "ladle/boundary/wall_guard.hpp"
#include "ladle/domain/domain.hpp"
#include "ladle/integrate/rank_exchange.hpp"
#include "ladle/integrate/relaxed_start.hpp"
#include "ladle/integrate/stepper.hpp"
#include "ladle/io/point_cloud.hpp"

namespace ladle {

/// The cavity image's `signed_distance` field as the wall guard's distance image; empty when
/// there is no image or no such field.
std::optional<DistanceImage> distance_image(const ImageGrid* cavity);

/// Where a run's fluid comes from: the mesh's blocks (a fresh start, relaxed when the case asks
/// for it), or a checkpoint that read_state will load (no relaxation: the checkpoint holds the
/// packing the run started from).
enum class StartFrom { Mesh, Checkpoint };

class Simulation {
 public:
  /// `mesh` holds the particles written by ladle-mesh (fields of geometry/mesher.hpp).
  /// `cavity` (optional) carries `signed_distance` for the wall guard; without it only the
  /// domain box is checked.
  /// `ranks` (optional, must outlive the Simulation): the other ranks of an MPI run; without
  /// it the Simulation holds the whole mold (SingleRank). With ranks, every rank builds the
  /// whole Domain from the mesh and then keeps its subdomain's fluid (RankExchange::start).
  Simulation(const SolverSettings& settings, const PointCloud& mesh, const ImageGrid* cavity = nullptr,
             StartFrom start = StartFrom::Mesh, RankExchange* ranks = nullptr);

  /// Advances one step; `dt_cap` bounds the step (to land on output times).
  void step(Real dt_cap = 1e300) { stepper_->step(domain_, dt_cap); }

  const Domain& domain() const { return domain_; }
  Domain& domain() { return domain_; }
  const WallGuard& wall_guard() const { return guard_; }
  /// What the relaxation of the initial fluid blocks did (integrate/relaxed_start.hpp); all
  /// zero where the lattice was kept, there were no blocks, or the run starts from a checkpoint.
  const RelaxedStart& relaxed_start() const { return relaxed_; }
  /// The rate loop chosen for the settings (Stepper::rate_loop).
  std::string_view rate_loop() const { return stepper_->rate_loop(); }

  Real time() const { return domain_.time; }
  std::int64_t step_count() const { return domain_.steps; }
  Real last_dt() const { return domain_.dt; }
  TimeStepLimit last_limit() const { return domain_.limit; }
  const StepDiagnostics& diagnostics() const { return domain_.diagnostics; }
  const FluidParticles& fluid() const { return domain_.fluid; }
  FluidParticles& fluid() { return domain_.fluid; }
  const GhostParticles& ghosts() const { return domain_.ghosts; }
  const WallParticles& walls() const { return domain_.walls; }
  const InletParticles& inlet() const { return domain_.inlet; }
  const std::vector<GateInlet>& gates() const { return domain_.gates; }
  const std::vector<Leak>& leaks() const { return domain_.leaks; }
  std::int64_t wall_contacts() const { return domain_.wall_contacts; }
  /// m, the deepest a put-back particle had crossed the mold surface, over the run.
  Real max_wall_penetration() const { return domain_.max_wall_penetration; }
  const SolverSettings& settings() const { return domain_.settings; }
  PointCloud snapshot() const { return domain_.snapshot(); }
  Real fluid_volume() const { return domain_.fluid_volume(); }
  const RankExchange& ranks() const { return ranks_; }
  /// The domain's state, then the air model's (air/air_model.hpp), then the decomposition's
  /// (nothing on one rank).
  void write_state(StateWriter& out) const;
  /// `written_by`: the number of ranks that wrote it (0 = this run's); on another number the
  /// decomposition's block is stepped over, and redistribute() must follow.
  void read_state(StateReader& in, int written_by = 0);
  /// A new decomposition of the Domain's fluid, which every rank holds whole (after reading
  /// every part of a checkpoint written by another number of ranks).
  void redistribute() { ranks_.start(domain_); }
  /// The air model; null with [air] model = "none" or without a cavity image.
  const AirModel* air() const { return air_ ? &*air_ : nullptr; }
  AirModel* air() { return air_ ? &*air_ : nullptr; }
  std::uint64_t fixed_particles_fingerprint() const { return domain_.fixed_particles_fingerprint(); }
  using PhaseTimes = ladle::PhaseTimes;
  const PhaseTimes& phase_times() const { return domain_.times; }
  /// Bytes held by the particle arrays, grids and scratch (container capacities).
  size_t memory_bytes() const {
    return domain_.memory_bytes() + stepper_->memory_bytes() + (air_ ? air_->memory_bytes() : 0);
  }

 private:
  Domain domain_;
  WallGuard guard_;
  RelaxedStart relaxed_;
  std::optional<AirModel> air_;
  SingleRank single_rank_;
  RankExchange& ranks_;
  std::unique_ptr<Stepper> stepper_;
};

}  // namespace ladle
