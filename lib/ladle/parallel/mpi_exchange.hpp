// SPDX-License-Identifier: MIT
#pragma once
/// ladle-solve on MPI ranks (issue 19; built with -DLADLE_MPI=ON, Debian's OpenMPI and Zoltan).
///
/// The decomposition: recursive coordinate bisection by Zoltan (Devine et al. 2002; the
/// partitioner PySPH uses) of the fluid and the ghosts, weighted by their work. Each rank
/// owns the fluid inside its box; the boxes tile space (the outer ones reach to infinity), so
/// every point has one owner. A rank holds the fixed particles (ghosts, Type I walls) within
/// two kernel supports of its box (a ghost: or of its detecting point), every neighbour its own
/// fluid and its halo copies have; at each new decomposition they move to the ranks that reach
/// them now. A ghost's Shepard sum that spans ranks is added over them
/// (RankExchange::sum_in_place). The inlet layers, a few hundred particles placed each step
/// from the gates' progress, are on every rank; an inlet layer becomes fluid on the rank that
/// owns its place (docs/architecture.md, "MPI ranks").
///
/// Each step (integrate/rank_exchange.hpp): the halo, copies of every particle within the
/// kernel support 2h of another rank's box, goes to that rank before the sort; after the
/// inlets the copies are dropped and particles that left their box move to its owner. Every
/// `[parallel] rebalance_interval` steps the ranks compare their work (the step's wall time
/// less the time spent waiting for the others, or their particle counts) and bisect again
/// when the largest exceeds the mean by more than `rebalance_threshold`.
///
/// MPI and Zoltan types stay in mpi_exchange.cpp.
#include <cstdint>
#include <memory>
#include <vector>

#include "ladle/core/case_types.hpp"
#include "ladle/integrate/rank_exchange.hpp"

namespace ladle {

struct SolverSettings;

/// MPI_Init_thread ... MPI_Finalize for a program's lifetime (threads: funnelled; only the
/// main thread calls MPI).
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int ranks() const { return ranks_; }
  /// The lowest rank for which `mine` is true (ranks() where none): who prints an error
  /// every rank raised. Collective.
  int lowest_rank_with(bool mine) const;
  /// Ends every rank with `code` (a failure only this rank saw: no rank may wait for it).
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, ranks_ = 1;
};

class MpiExchange final : public RankExchange {
 public:
  /// The halo is the kernel support (2h); `settings.balance` says how work is measured.
  explicit MpiExchange(const SolverSettings& settings);
  ~MpiExchange() override;

  int rank() const override;
  int ranks() const override;
  void start(Domain& domain) override;
  void exchange_halo(Domain& domain) override;
  void migrate(Domain& domain) override;
  bool owns(const Vec3& x) const override;
  bool sums_are_local(const Vec3& a, const Vec3& b) const override;
  bool within_reach(const Vec3& x) const override;
  std::uint64_t decomposition() const override;
  double min(double local) const override;
  double max(double local) const override;
  double sum(double local) const override;
  void sum_in_place(std::vector<double>& values) const override;
  void gather_all(std::vector<Vec3>& points, std::vector<Real>& values) const override;
  void union_all(std::vector<std::uint32_t>& ids) const override;
  PointCloud gather_to_root(const PointCloud& local) const override;
  void write_state(StateWriter& out) const override;
  void read_state(StateReader& in) override;

  /// halo, migrate and reduce seconds (the slowest rank's), halo copies and own fluid summed
  /// over steps and ranks, the halo's share of the particles, decompositions. Collective.
  std::vector<std::pair<std::string, double>> summary() const override;
  /// The box of rank q (lo, hi; +-1e308 where it reaches to infinity).
  std::pair<Vec3, Vec3> box(int q) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ladle
