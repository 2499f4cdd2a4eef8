// SPDX-License-Identifier: MIT
#pragma once
/// The time step of the seed paper's weakly compressible SPH with the composite wall, built
/// once from the resolved settings: `make_stepper` picks the kernel, the dimension and the
/// periodic minimum image, the rate loop and every constant of the physics, and the step
/// never re-decides them. Phases (leapfrog, Eq. (12), Liu & Liu 2003 section 4.4.3):
///               -> RankExchange::exchange_halo (copies of the neighbours' fluid)
///   sort        fluid into cells (section 2.5), inlet layers placed and sorted
///   air         every [air] period steps: the dry regions, the bubbles and their pressures
///               (air/air_model.hpp); stops the run when a bubble is compressed past the model
///   predict     v_n, rho_n from the half step and the last step's rates; p from Eq. (11)
///   ghosts      Type II ghosts from their detecting points, Eqs. (13)-(15); inlet pressure
///               -> RankExchange::sum_in_place (the sums that span ranks)
///   rates       continuity Eq. (6), momentum Eq. (7) with Eqs. (9), (10), (16); then the
///               bubbles' pressure on the metal, Eq. (A2) of air/air_model.hpp
///   choose_dt   corrector, diagnostics, CFL / force / viscous limits -> RankExchange::min, max, sum
///   kick_drift  kick, drift and the wall guard's put-back and leak test
///   inlets      gates advance, full layers turn into fluid (section 2.4), leaks are removed
///               -> RankExchange::migrate
#include <memory>
#include <string>
#include <stdexcept>
#include <string_view>

#include "ladle/air/air_model.hpp"
#include "ladle/boundary/wall_guard.hpp"
#include "ladle/domain/domain.hpp"
#include "ladle/integrate/rank_exchange.hpp"

namespace ladle {

/// Raised by the instability guard; the caller writes a diagnostic snapshot and exits non-zero.
/// With several ranks every rank raises it at the same step; `found_here` is false on the
/// ranks that only learnt of it from another, which print nothing.
struct InstabilityError : std::runtime_error {
  explicit InstabilityError(const std::string& what, bool found_here = true)
      : std::runtime_error(what), found_here(found_here) {}
  bool found_here = true;
};

class Stepper {
 public:
  virtual ~Stepper() = default;
  /// Advances the domain by one step; `dt_cap` bounds the step (to land on output times).
  virtual void step(Domain& domain, Real dt_cap) = 0;
  /// Bytes held by the grids and scratch (container capacities).
  virtual size_t memory_bytes() const = 0;
  /// The rate loop chosen at start-up: "fused" (one pass over the neighbours, the default
  /// settings) or "two_pass" (the strain-rate viscosity, or an artificial-viscosity eta other
  /// than the one the fused loop shares with the Morris and diffusion terms).
  virtual std::string_view rate_loop() const = 0;
};

/// Builds the step for `domain`'s settings. Sorts the domain's fixed ghosts into cell order
/// (once). `guard`, `ranks` and `air` (null: no air model) must outlive the stepper.
std::unique_ptr<Stepper> make_stepper(Domain& domain, const WallGuard& guard, RankExchange& ranks, AirModel* air);

}  // namespace ladle
