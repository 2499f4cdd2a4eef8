// SPDX-License-Identifier: MIT
#pragma once
/// The seams where one rank's step meets the others'. A Stepper calls each at its place in
/// the step; on one rank (SingleRank) each is the identity, so the serial build pays nothing.
///
///   start          once, before the first step: the first decomposition; each rank keeps
///                  the fluid of its subdomain
///   exchange_halo  at the start of a step (before the sort): copies of the neighbours' fluid
///                  within the kernel support 2h of the subdomain, appended to the fluid and
///                  flagged in FluidParticles::copy. They carry the half-step state, so the
///                  predictor gives them the values their owner computes (x, v, rho, p, m,
///                  1/rho, p/rho^2), and the ghosts' Shepard sums, the inlet pressure and the
///                  rates read them as neighbours (the rates are not computed for them). On
///                  its first call a rank keeps the fixed particles within reach of its box
///                  only (Domain::hold_fixed_particles); migrate moves them with the boxes
///   sum_in_place   the Shepard sums of the ghosts and inlet particles whose neighbourhood
///                  spans ranks (sums_are_local false): each rank adds its own fluid's part
///   min/max/sum    global reductions: the time step, the diagnostics, the wall contacts
///   gather_all     the air model's detection points: every rank sees every rank's fluid
///   migrate        after the inlets: the copies are dropped, particles that left the
///                  subdomain move to their new owner (ids travel with them), and the
///                  decomposition is redone when the ranks' work has drifted apart
///   owns           which rank adds the fluid an inlet layer becomes
///
/// An MPI build implements this interface (parallel/mpi_exchange.hpp); nothing else in the
/// step changes.
#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "ladle/core/types.hpp"
#include "ladle/io/point_cloud.hpp"
#include "ladle/io/state_file.hpp"

namespace ladle {

struct Domain;

class RankExchange {
 public:
  virtual ~RankExchange() = default;
  virtual int rank() const = 0;
  virtual int ranks() const = 0;
  virtual void start(Domain& domain) = 0;
  virtual void exchange_halo(Domain& domain) = 0;
  virtual void migrate(Domain& domain) = 0;
  /// Whether this rank's subdomain holds `x` (each point has exactly one owner).
  virtual bool owns(const Vec3& x) const = 0;
  /// Whether all the fluid within the support of `a` and of `b` lies in one subdomain (so that
  /// a Shepard sum at a, read by fluid near b, is complete on that rank).
  virtual bool sums_are_local(const Vec3& a, const Vec3& b) const = 0;
  /// Whether a particle within the kernel support of `x` may be this rank's own.
  virtual bool within_reach(const Vec3& x) const = 0;
  /// Counts the decompositions: a Stepper redoes what depends on them when it changes.
  virtual std::uint64_t decomposition() const = 0;
  virtual double min(double local) const = 0;
  virtual double max(double local) const = 0;
  virtual double sum(double local) const = 0;
  /// Element-wise sum over the ranks, in place (the same length on every rank).
  virtual void sum_in_place(std::vector<double>& values) const = 0;
  /// Replaces each rank's points and values by all ranks' (rank 0's first).
  virtual void gather_all(std::vector<Vec3>& points, std::vector<Real>& values) const = 0;
  /// Replaces each rank's ids by the sorted union of all ranks' (without repeats).
  virtual void union_all(std::vector<std::uint32_t>& ids) const = 0;
  /// Rank 0 receives every rank's points and fields (in rank order), the others an empty cloud.
  virtual PointCloud gather_to_root(const PointCloud& local) const = 0;
  /// What the exchange measured, for run_summary.json (empty on one rank). Collective.
  virtual std::vector<std::pair<std::string, double>> summary() const { return {}; }
  /// The decomposition, for a checkpoint (nothing on one rank: serial checkpoints are unchanged).
  virtual void write_state(StateWriter& out) const = 0;
  virtual void read_state(StateReader& in) = 0;
};

/// One rank holds the whole mold: no halo, no migration, reductions are the local values.
class SingleRank final : public RankExchange {
 public:
  int rank() const override { return 0; }
  int ranks() const override { return 1; }
  void start(Domain&) override {}
  void exchange_halo(Domain&) override {}
  void migrate(Domain&) override {}
  bool owns(const Vec3&) const override { return true; }
  bool sums_are_local(const Vec3&, const Vec3&) const override { return true; }
  bool within_reach(const Vec3&) const override { return true; }
  std::uint64_t decomposition() const override { return 0; }
  double min(double local) const override { return local; }
  double max(double local) const override { return local; }
  double sum(double local) const override { return local; }
  void sum_in_place(std::vector<double>&) const override {}
  void gather_all(std::vector<Vec3>&, std::vector<Real>&) const override {}
  void union_all(std::vector<std::uint32_t>& ids) const override {
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  }
  PointCloud gather_to_root(const PointCloud& local) const override { return local; }
  void write_state(StateWriter&) const override {}
  void read_state(StateReader&) override {}
};

}  // namespace ladle
