// SPDX-License-Identifier: MIT
#pragma once
/// What one rank owns and checkpoints: the four particle sets of the composite boundary
/// method, the gates' progress, the leaks and wall contacts, the particle ids it hands out and
/// the clock. A `Stepper` (integrate/stepper.hpp) advances it; everything a Stepper derives
/// from it (grids, reciprocals, scratch) lives in the Stepper and is rebuilt, never saved.
///
/// On one rank the Domain holds the whole mold. With several ranks each holds its subdomain's
/// particles plus, between the halo exchange and the rates, copies of its neighbours' (the
/// seams are named in integrate/rank_exchange.hpp).
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "ladle/domain/solver_settings.hpp"
#include "ladle/inlet/gate_inlet.hpp"
#include "ladle/io/point_cloud.hpp"
#include "ladle/io/state_file.hpp"
#include "ladle/particles/particle_store.hpp"
#include "ladle/thermal/enthalpy_curve.hpp"
#include "ladle/thermal/mold_columns.hpp"

namespace ladle {

/// A fluid particle removed because it crossed the mold wall.
struct Leak {
  Real time;
  std::int64_t id;
  Vec3 position;
  Vec3 velocity;
};

enum class TimeStepLimit { Cfl, Force, Viscous, Output };
std::string_view limit_name(TimeStepLimit l);

struct StepDiagnostics {
  Real kinetic_energy = 0.0;       ///< J (3D) or J/m (2D)
  Real max_speed = 0.0;            ///< m/s
  Real max_density_deviation = 0.0;///< max |rho - rho0| / rho0
  Real max_acceleration = 0.0;
};

/// Per-phase wall time, seconds, accumulated over all steps (saved in checkpoints, so a
/// resumed run's run_summary.json counts the whole run). The layout is part of the state file.
struct PhaseTimes {
  double predict = 0, sort = 0, ghosts = 0, rates = 0, integrate = 0, inlet = 0;
  double air_detect = 0;  ///< the air model's detections (air/air_model.hpp)
  double air = 0;         ///< the bubbles' volumes, pressures and push, every step
  double thermal = 0;     ///< the energy equation outside the rate loop: states, wall loss, mold
};

/// Particle ids that stay unique across ranks: rank r of n hands out r, r + n, r + 2n, ...
/// (one rank: 0, 1, 2, ...). An id never changes when a particle is reordered or migrates.
class ParticleIds {
 public:
  explicit ParticleIds(int rank = 0, int ranks = 1) : next_(rank), stride_(ranks) {}
  std::int64_t take() {
    const std::int64_t id = next_;
    next_ += stride_;
    return id;
  }
  std::int64_t next() const { return next_; }
  void set_next(std::int64_t next) { next_ = next; }

 private:
  std::int64_t next_;
  std::int64_t stride_;
};

struct Domain {
  /// Builds the particle sets from the mesher's particles (fields of geometry/mesher.hpp):
  /// fluid blocks at hydrostatic density, ghosts at rest, walls, each gate's front layer.
  /// Periodic runs drop the walls that close the periodic direction and what lies beyond it.
  Domain(const SolverSettings& settings, const PointCloud& mesh);

  SolverSettings settings;  ///< as resolved at start-up; read, never changed
  FluidParticles fluid;
  GhostParticles ghosts;
  WallParticles walls;
  InletParticles inlet;
  std::vector<GateInlet> gates;
  /// With the energy equation: the metal's H(T) (a setting, never changed) and the mold's heat.
  std::optional<EnthalpyCurve> enthalpy_curve;
  MoldColumns mold;
  /// s, when the energy equation's next heat step is due: its rates are computed then and held
  /// until this time comes again (integrate/stepper.cpp, "heat steps").
  Real heat_step_due = 0;
  std::vector<Leak> leaks;
  std::int64_t wall_contacts = 0;  ///< fluid particles put back into the cavity (all steps)
  Real max_wall_penetration = 0.0;  ///< m, the deepest a put-back particle had crossed the surface (all steps)
  ParticleIds ids;
  /// The box every particle must stay in: the mesh's particles plus 2h + 2dx on each side
  /// (2D: z within +-h; a periodic axis: the period).
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();

  Real time = 0.0;
  Real dt = 0.0;       ///< the last step
  Real dt_prev = 0.0;  ///< the step before it (the leapfrog's predictor reads it)
  TimeStepLimit limit = TimeStepLimit::Cfl;
  std::int64_t steps = 0;
  StepDiagnostics diagnostics;
  PhaseTimes times;

  /// Volume of one particle, dx^d (m3 in 3D, m2 in 2D).
  Real particle_volume() const;
  /// Total fluid volume at rest density (sum m / rho0).
  Real fluid_volume() const;
  /// Adds a fluid particle at rest density (a converted inlet layer's; with the energy
  /// equation at the pour temperature of `time`); returns its index.
  size_t add_fluid(const Vec3& x, const Vec3& v);
  /// The fluid's highest point along -gravity (m; -1e300 without fluid).
  Real fluid_top() const;
  /// Sets every fluid particle's pressure, density and mass from its depth below `top` (the
  /// top row lies dx/2 below the surface): the blocks' initial state, also after relaxation.
  void set_fluid_hydrostatic(Real top);
  /// Reorders the fixed ghosts (at start-up, and where the fixed particles a rank holds
  /// change: cell order for the sums' memory reads).
  void reorder_ghosts(const std::vector<std::uint32_t>& order);
  /// Several ranks: this rank keeps the fixed particles flagged in ghost_keep and wall_keep and
  /// takes `more_ghosts` and `more_walls` from the others (parallel/mpi_exchange.hpp), each set
  /// in the mesh's order; the ghosts' values start again as at rest. Counts in fixed_revision.
  void hold_fixed_particles(const std::vector<std::uint8_t>& ghost_keep, const std::vector<std::uint8_t>& wall_keep,
                            const GhostParticles& more_ghosts, const WallParticles& more_walls);
  /// Counts the changes of the fixed particles held (hold_fixed_particles): a Stepper sorts
  /// them and builds their grids again when it moves.
  std::uint64_t fixed_revision = 0;
  /// The mold's ghosts and Type I walls, every rank's together (the mesh's counts).
  size_t mold_ghosts = 0, mold_walls = 0;

  /// Fluid and inlet particles with velocity, density, pressure, mass, kind, id (snapshot fields;
  /// with the energy equation also temperature, K, and solid_fraction).
  /// `with_inlet` false: the fluid only (MPI ranks other than 0: the inlet is on every rank).
  PointCloud snapshot(bool with_inlet = true) const;

  /// Restart state (checkpoints, issue 7): everything that evolves, in its current memory order
  /// so that a resumed run sums in the same order and repeats the uninterrupted one bit for
  /// bit: fluid arrays, inlet particles and each gate's progress, leaks, time, step, the last
  /// time step, the next particle id. Ghosts and walls come from the mesh (every ghost value
  /// is recomputed each step before it is read); read_state checks their fingerprint and
  /// throws StateFileError when the mesh or the particle layout changed.
  void write_state(StateWriter& out) const;
  void read_state(StateReader& in);
  /// FNV-1a of the fixed particles' positions (ghosts, walls) and the gates' front layers: of
  /// the whole mold's, also once a rank holds only its part.
  std::uint64_t fixed_particles_fingerprint() const;
  /// Bytes held by the particle arrays (container capacities).
  size_t memory_bytes() const;

 private:
  void add_mesh_particles(const PointCloud& mesh, std::vector<Vec3>& fluid_blocks);
  void fill_blocks_hydrostatic(const std::vector<Vec3>& blocks);
  void set_box();
  void init_ghost_values();
  std::uint64_t fingerprint_of_held() const;
  std::optional<std::uint64_t> whole_fingerprint_;  ///< set when a rank first holds only its part
};

}  // namespace ladle
