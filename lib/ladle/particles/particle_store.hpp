// SPDX-License-Identifier: MIT
#pragma once
/// Particle data as structures of arrays, one per role of the composite boundary method.
///
/// FluidParticles  real SPH particles; they move, and are reordered by cell every step so that
///                 neighbours are near in memory. `id` is stable across reorders.
/// GhostParticles  Type II (section 2.3): fixed positions inside the mold; density, pressure
///                 and velocity are refreshed each step from their detecting points, Eqs. (13)-(15).
/// WallParticles   Type I: fixed on the mold surface, they only exert Eq. (16).
/// InletParticles  four layers per gate moving at the gate velocity (section 2.4).
///
/// Each solver phase is a loop over an index range of one of these arrays that reads neighbours
/// through a CellGrid, so a subdomain with halo particles or a GPU kernel can run it unchanged.
#include <cstdint>
#include <tuple>
#include <vector>

#include "ladle/core/thread_partition.hpp"
#include "ladle/core/types.hpp"

namespace ladle {

struct FluidParticles {
  std::vector<Vec3> x;         ///< m, position at integer time n
  std::vector<Vec3> v;         ///< m/s, velocity at time n (predicted, then corrected)
  std::vector<Vec3> v_half;    ///< m/s, leapfrog half-step velocity n - 1/2
  /// m/s2, acceleration at time n; between steps the last step's, which the next predictor
  /// reads (so no separate copy of the previous step's rates is kept)
  std::vector<Vec3> a;
  std::vector<Real> rho;       ///< kg/m3 at time n
  std::vector<Real> rho_half;  ///< kg/m3 at n - 1/2
  std::vector<Real> drho;      ///< kg/m3/s, continuity Eq. (6); between steps as a
  std::vector<Real> p;         ///< Pa, Eq. (11)
  std::vector<Real> m;         ///< kg
  std::vector<std::array<Real, 6>> strain;  ///< shear strain rate eps^{ab} (xx yy zz xy xz yz), 1/s
  std::vector<std::int64_t> id;
  /// J/kg, specific enthalpy at time n (the energy equation only; otherwise empty): temperature
  /// and solid fraction follow from it (thermal/enthalpy_curve.hpp).
  std::vector<Real> enthalpy;
  /// J/(kg s), dH/dt of the last heat step (conduction and loss to the mold), held over the
  /// steps of one heat interval (integrate/stepper.cpp); with `enthalpy` only. A new particle
  /// starts at 0 until the next heat step.
  std::vector<Real> enthalpy_rate;
  /// With several ranks, during a step only: 1 for a halo copy of another rank's particle
  /// (parallel/mpi_exchange.hpp). Empty between steps and on one rank, so that the serial
  /// step, the snapshots and the checkpoints never see it.
  std::vector<std::uint8_t> copy;
  /// Whether `strain` is kept (the strain-rate viscosity model only); otherwise it stays empty.
  bool with_strain = true;
  /// Whether `enthalpy` and `enthalpy_rate` are kept (`[thermal] model = "enthalpy"`).
  bool with_enthalpy = false;

  size_t size() const { return x.size(); }
  /// Bytes held by the fields and the reorder scratch (capacities).
  size_t memory_bytes() const;
  void resize(size_t n);
  /// Appends one particle at rest state values; returns its index.
  size_t push(const Vec3& pos, const Vec3& vel, Real density, Real mass, std::int64_t pid);
  /// Returns the spare capacity of every field (after the initial fill by push()).
  void shrink_to_fit();
  /// Removes particle i by moving the last one into its place.
  void swap_remove(size_t i);
  /// Keeps the particles with keep[i] != 0, in their order (every field; `copy` is cleared).
  void keep(const std::vector<std::uint8_t>& keep);
  /// Appends particle i of `from` (every field this set keeps); returns its index here.
  size_t append_from(const FluidParticles& from, size_t i);
  /// Reorders the fields the next step reads: new[k] = old[order[k]]. v, rho and p (which the
  /// predictor recomputes right after the sort) and strain (a rate, recomputed before use) are
  /// left stale. No allocation once the scratch has grown. With a partition, each thread
  /// writes its share of it (the share its next loops read); without, equal shares.
  void permute(const std::vector<std::uint32_t>& order, const ThreadPartition* partition = nullptr);

 private:
  /// Every per-particle field but `copy` (those this set does not keep are empty).
  static constexpr auto fields() {
    using P = FluidParticles;
    return std::tuple{&P::x,    &P::v, &P::v_half, &P::a,  &P::rho,      &P::rho_half,     &P::drho,
                      &P::p,    &P::m, &P::strain, &P::id, &P::enthalpy, &P::enthalpy_rate};
  }

  std::vector<Vec3> scratch_vec_;
  std::vector<Real> scratch_real_;
  std::vector<std::int64_t> scratch_id_;
  std::vector<std::uint8_t> scratch_copy_;
};

struct GhostParticles {
  std::vector<Vec3> x;                ///< m, fixed
  std::vector<Vec3> detecting_point;  ///< m, A' of Fig. 2, fixed
  std::vector<Vec3> normal;           ///< unit, from the ghost towards A' (into the fluid)
  std::vector<Vec3> v;                ///< m/s, mirrored Shepard velocity
  std::vector<Real> rho, p, m;        ///< refreshed each step; m = rho * volume
  std::vector<std::array<Real, 6>> strain;
  /// 1 where fluid lies near the detecting point and within the ghost's support this step
  std::vector<std::uint8_t> active;
  /// The ghost's place among the mesh's ghosts, fixed. With several ranks each holds only the
  /// ghosts within reach of its subdomain, in the order these give (parallel/mpi_exchange.hpp).
  std::vector<std::uint32_t> id;
  Real volume = 0.0;                  ///< dx^d
  size_t size() const { return x.size(); }
  /// Keeps the ghosts with keep[a] != 0 and appends `more`'s, ordered by id: the fixed fields
  /// only (x, detecting_point, normal, id); the values are to be set again.
  void hold(const std::vector<std::uint8_t>& keep, const GhostParticles& more);
};

/// Type I particles: only their places enter Eq. (16). The mesh's normals of them
/// (particles.vtp) are not kept, nor their measures unless the heat loss reads them (13 bytes
/// a particle of the 3D benchmark, issue 18).
struct WallParticles {
  std::vector<Vec3> x;  ///< m, on the mold surface
  /// m2 (2D: m), the mold surface each stands for (the mesh's measure): with the energy
  /// equation only, for the heat the metal gives the mold; otherwise empty.
  std::vector<Real> area;
  std::vector<std::uint32_t> id;  ///< its place among the mesh's walls (as GhostParticles::id)
  size_t size() const { return x.size(); }
  /// As GhostParticles::hold: x, area (where kept) and id.
  void hold(const std::vector<std::uint8_t>& keep, const WallParticles& more);
};

struct InletParticles {
  std::vector<Vec3> x;
  std::vector<Vec3> v;
  std::vector<int> gate;   ///< index into the case's gates
  std::vector<int> layer;  ///< 0 = front
  size_t size() const { return x.size(); }
};

}  // namespace ladle
