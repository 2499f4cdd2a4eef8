// SPDX-License-Identifier: MIT
#pragma once
/// The seams where one rank's step meets the others'. A Stepper calls each at its place in
/// the step; on one rank (SingleRank) each is the identity, so the serial build pays nothing.
///
///   exchange_halo  after the predictor: copies of the neighbours' fluid within 2h of the
///                  subdomain (x, v, rho, p, m, 1/rho, p/rho^2) for the ghosts' Shepard sums,
///                  the inlet pressure and the rates
///   migrate        after the drift: particles that left the subdomain move to their new rank
///   min / max / sum  global reductions: the time step, the diagnostics, the wall contacts
///
/// An MPI build implements this interface; nothing else in the step changes.
#include "ladle/core/types.hpp"

namespace ladle {

struct Domain;

class RankExchange {
 public:
  virtual ~RankExchange() = default;
  virtual int rank() const = 0;
  virtual int ranks() const = 0;
  virtual void exchange_halo(Domain& domain) = 0;
  virtual void migrate(Domain& domain) = 0;
  virtual double min(double local) const = 0;
  virtual double max(double local) const = 0;
  virtual double sum(double local) const = 0;
};

/// One rank holds the whole mold: no halo, no migration, reductions are the local values.
class SingleRank final : public RankExchange {
 public:
  int rank() const override { return 0; }
  int ranks() const override { return 1; }
  void exchange_halo(Domain&) override {}
  void migrate(Domain&) override {}
  double min(double local) const override { return local; }
  double max(double local) const override { return local; }
  double sum(double local) const override { return local; }
};

}  // namespace ladle
