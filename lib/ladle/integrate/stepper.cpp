// SPDX-License-Identifier: MIT
#include "ladle/integrate/stepper.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "ladle/boundary/ghost_update.hpp"
#include "ladle/core/thread_partition.hpp"
#include "ladle/integrate/guard_advice.hpp"
#include "ladle/kernels/cubic_spline.hpp"
#include "ladle/kernels/wendland_c2.hpp"
#include "ladle/physics/eos_tait.hpp"
#include "ladle/physics/fluid_rates.hpp"
#include "ladle/physics/heat_conduction.hpp"
#include "ladle/physics/particle_shifting.hpp"

namespace ladle {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Inside a parallel region: body(i) for this thread's share of [0, n) in `partition`.
template <class F>
void for_share(const ThreadPartition& partition, size_t n, F&& body) {
  const auto share = partition.range(n, omp_get_thread_num(), omp_get_num_threads());
  for (size_t i = share.first; i < share.second; ++i) body(i);
}

/// 1/rho and p/rho^2 of a source, once per step (the fluid's come out of the predictor).
void reciprocals(const std::vector<Real>& rho, const std::vector<Real>& p, std::vector<Real>& inv,
                 std::vector<Real>& p_rho2) {
  const size_t m = rho.size();
  inv.resize(m);
  p_rho2.resize(m);
  for (size_t k = 0; k < m; ++k) {  // serial: a stream, not worth a synchronisation
    inv[k] = 1.0 / rho[k];
    p_rho2[k] = p[k] / (rho[k] * rho[k]);
  }
}

/// eta^2 / h^2 of the Morris denominator and of the density diffusion (Molteni & Colagrossi
/// 2009 write eta = 0.1 h). The fused rate loop shares one 1/(r^2 + eta^2) among them and
/// Eq. (10), so it runs where artificial_viscosity_eta = 0.1 too.
constexpr double kEta2PerH2 = 0.01;

/// Eq. (T4): a wall is wholly wet once its Shepard sum reaches this share of a lattice
/// half-space's. Under still metal the sum moves by a few per cent with the particles' disorder
/// (0.487 on average against the lattice's 0.5005 in the still pool of tests/integrate/test_thermal.cpp,
/// which took 2.5 % off the loss); less metal (a film, a drop) wets its share.
constexpr double kWholeWetShare = 0.9;

/// Heat steps: the energy equation's rates (Eq. (T3)'s conduction in the rate loop, Eq. (T4)'s
/// loss to the mold) are computed once per heat interval and held over its steps, in the metal
/// (FluidParticles::enthalpy_rate) and in the mold (MoldColumns::hold_power), so that both
/// sides move the same heat. The step is set by the sound (about 1e-5 to 1e-4 s) and the heat
/// moves on the scale of h^2 / alpha (0.05 s for A356 at h = 1.3 mm): holding the rates for
/// a millisecond is forward Euler with that step, well inside its limit: a pool of A356 over a
/// die cools within 0.011 % of its drop of every step's (tests/integrate/test_thermal.cpp,
/// Thermal.HeatStepsAgreeWithEveryStep), and the energy equation's cost falls from +18 to +20 %
/// of the step to +5 to +8 % (docs/performance.md). The interval is
/// ThermalSettings::heat_interval (1 ms), at most a tenth of
/// rho c h^2 / k (the conduction's explicit limit, Cleary & Monaghan 1999) and of
/// rho c dx / h (a wall row's cooling time); the viscosity and the held state still follow
/// each step's enthalpy.
double heat_step_interval(const SolverSettings& s) {
  const ThermalSettings& t = s.thermal;
  const double rho_c = s.rho0 * t.specific_heat;
  const double k = std::max(t.conductivity_liquid, t.conductivity_solid);
  return std::min({t.heat_interval, 0.1 * rho_c * s.h * s.h / k, 0.1 * rho_c * s.dx / t.heat_transfer_coefficient});
}

template <class Kernel, int D, bool Periodic>
class PhasedStepper final : public Stepper {
 public:
  PhasedStepper(Domain& domain, const WallGuard& guard, RankExchange& ranks, AirModel* air);
  void step(Domain& domain, Real dt_cap) override;
  size_t memory_bytes() const override;
  std::string_view rate_loop() const override { return fused_ ? "fused" : "two_pass"; }

 private:
  void sort(Domain& dm);
  void detect_air(Domain& dm);
  void bubble_force(Domain& dm);
  void predict(Domain& dm);
  void ghosts(Domain& dm);
  void rates(Domain& dm);
  /// The energy equation: each particle's temperature, solid fraction and what follows from
  /// them (conductivity, viscosity, held or not), after the sort; the inlet at the pour's.
  void thermal_state(const Domain& dm);
  /// Eq. (T4): the metal's loss to the mold, added to the rates of the conduction, and the
  /// mold's heat flows (a heat step).
  void wall_heat(Domain& dm);
  /// The mold over the step just chosen, under its held heat flows (thermal/mold_columns.hpp).
  void heat_mold(Domain& dm);
  void shift_directions(const Domain& dm);
  void choose_dt(Domain& dm, Real dt_cap);
  /// The wall guard's put-backs of a step, and the deepest of them past the surface (m).
  struct WallTally {
    long long contacts = 0;
    double deepest = 0.0;
  };
  WallTally kick_drift(Domain& dm);
  void inlets(Domain& dm, WallTally wall);
  /// Throws InstabilityError naming the step, the particle and `what`, then `advice` if any.
  [[noreturn]] void fail(const Domain& dm, size_t i, const std::string& what, const std::string& advice = {}) const;
  /// With several ranks: every rank stops at a failure any rank found (else the others would
  /// wait for it at the next reduction); the finder names the particle.
  void fail_together(const Domain& dm, bool here, size_t i, const std::string& what, const std::string& advice = {}) const;
  /// The ghosts whose Shepard sums span ranks, for the current decomposition.
  void defer_shared_ghosts(const Domain& dm);
  void fixed_grids(Domain& dm);
  SphSource fluid_source(const Domain& dm) const;
  /// Counts a put-back and keeps its depth in `deepest`, flags a leak.
  int guard_particle(FluidParticles& f, size_t i, double& deepest);

  // Chosen once from the settings.
  const SolverSettings s_;
  const Kernel kernel_;
  const TaitEos eos_;
  const Real volume_;
  MomentumParameters mp_;
  DensityDiffusion diffusion_;
  GhostUpdateParameters gp_;
  bool fused_ = true;
  bool mixed_pairs_ = false;  ///< the fused loop's pair terms in float (PairPrecision::Mixed)
  bool shifting_ = false;
  ShiftingParameters shift_;
  bool thermal_ = false;                       ///< [thermal] model = "enthalpy"
  double heat_interval_ = 0.0;                 ///< s, between heat steps (heat_step_interval)
  const EnthalpyCurve* curve_ = nullptr;       ///< the domain's
  double half_space_sum_ = 0.5;                ///< S_half of Eq. (T4)
  /// Eq. (T4)'s kernel: half the smoothing length, so that the wall draws its heat from the
  /// first row of metal (dx/2 from it), as a finite volume's face would.
  Kernel wall_kernel_;
  const WallGuard& guard_;
  RankExchange& ranks_;
  AirModel* air_;

  // Derived each step from the domain; never saved.
  CellGrid fluid_grid_, ghost_grid_, wall_grid_, inlet_grid_;
  // 3D: the fluid again, in support-size cells with a 3^3 stencil, for the ghosts' Shepard
  // sums: 27 cells to walk instead of 125 for 1.7 times the candidates, 20 % less ghost time in
  // the casting fill (in 2D, 9 cells against 25, no gain: the fluid grid serves).
  static constexpr bool kShepardGrid = D == 3 && !Periodic;
  CellGrid shepard_grid_;
  CellGrid& ghost_search_grid() { return kShepardGrid ? shepard_grid_ : fluid_grid_; }
  std::vector<std::uint32_t> ghosts_near_fluid_;  ///< scratch of the ghost update
  GhostCells ghost_cells_;  ///< the ghosts' cells in the grid their Shepard sums search (fixed)
  // Inlet particles as a neighbour source, in their grid's order: rho, p from the fluid ahead.
  std::vector<Real> inlet_rho_, inlet_p_, inlet_m_;
  std::vector<int> inlet_gate_;
  std::vector<std::array<Real, 6>> inlet_strain_;
  std::vector<Vec3> inlet_x_, inlet_v_;
  std::vector<std::uint8_t> leaving_;  ///< leak flags, per fluid particle
  ThreadPartition partition_;  ///< the fluid's split among the threads, kept by every per-particle loop
  std::vector<Real> fluid_inv_rho_, fluid_p_rho2_, ghost_inv_rho_, ghost_p_rho2_, inlet_inv_rho_, inlet_p_rho2_;
  std::vector<Vec3> air_points_;    ///< fluid and inlet positions, for the air model's detections
  std::vector<Real> fluid_volume_;  ///< their m / rho
  std::vector<Real> inlet_inside_;  ///< each inlet particle's volume inside the cavity
  std::vector<Vec3> shift_direction_;  ///< grad C per fluid particle, zero at a free surface (shifting)
  // Several ranks: the fluid's masses with the halo copies' set to zero (a Shepard sum that
  // spans ranks adds each rank's own particles once), and the ghosts whose sums span ranks.
  std::vector<Real> own_mass_;
  /// 1 for an own particle, 0 for a halo copy: the rates' targets (set in ghosts(), before them)
  std::vector<std::uint8_t> own_;
  DeferredGhosts deferred_ghosts_;
  std::uint64_t deferred_for_ = ~std::uint64_t(0);  ///< the decomposition deferred_ghosts_ is for
  std::uint64_t fixed_for_ = 0;  ///< the Domain's fixed_revision that the fixed grids are of
  std::vector<Real> shift_volume_;     ///< m / rho per fluid particle, for grad C
  // The energy equation: per fluid particle (cell order) T, k, mu, whether held, dH/dt; the
  // ghosts' (no conduction, the liquid's viscosity) and the inlet's; per wall Eq. (T4)'s sums
  // (a heat step's).
  std::vector<Real> fluid_temperature_, fluid_conductivity_, fluid_viscosity_;
  std::vector<std::uint8_t> held_;
  std::vector<Real> ghost_temperature_, ghost_conductivity_, ghost_viscosity_;
  std::vector<Real> inlet_temperature_, inlet_conductivity_, inlet_viscosity_;
  std::vector<Real> wall_sum_, wall_temperature_sum_, wall_conductivity_sum_, wall_factor_, wall_temperature_;
  bool heat_step_ = false;  ///< this step computes the energy equation's rates (else holds them)
  CellGrid wall_heat_grid_;  ///< the Type I particles in cells of wall_kernel_'s support (h), a 3^d stencil
  double max_viscosity_ = 0.0;  ///< Pa s, the largest of this step (the viscous step limit)
};

template <class Kernel, int D, bool Periodic>
PhasedStepper<Kernel, D, Periodic>::PhasedStepper(Domain& dm, const WallGuard& guard, RankExchange& ranks,
                                                  AirModel* air)
    : s_(dm.settings),
      kernel_(s_.h, D),
      eos_(s_.rho0, s_.sound_speed, s_.tension_limit),
      volume_(dm.particle_volume()),
      wall_kernel_(0.5 * s_.h, D),
      guard_(guard),
      ranks_(ranks),
      air_(air) {
  const SolverSettings& s = s_;
  mp_.gravity = s.gravity;
  mp_.viscosity = s.viscosity;
  mp_.sound_speed = s.sound_speed;
  mp_.model = s.viscosity_model;
  mp_.av = ArtificialViscosity{s.alpha, s.beta, s.h, std::pow(s.eta_ratio * s.h, 2)};
  mp_.lj = LennardJones{s.lj_r0, s.lj_b0, s.lj_a, s.lj_b};
  const double eta2 = kEta2PerH2 * s.h * s.h;
  mp_.eta2 = eta2;
  diffusion_ = DensityDiffusion{2.0 * s.density_diffusion * s.h * s.sound_speed, eta2,
                                s.rho0 * s.gravity / (s.sound_speed * s.sound_speed)};
  gp_ = GhostUpdateParameters{s.wall, s.ghost_pressure, s.gravity, 0.05};
  shifting_ = s.shifting == ShiftingChoice::Fickian && s.shifting_coefficient > 0;
  shift_ = ShiftingParameters{s.shifting_coefficient, s.h, s.dx};
  gp_.skip_unseen = !s.needs_strain();
  auto close = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); };
  fused_ = !s.needs_strain() && close(mp_.eta2, mp_.av.eta2) &&
           (diffusion_.coefficient == 0.0 || close(mp_.eta2, diffusion_.eta2));
  mixed_pairs_ = fused_ && s.pair_precision == PairPrecision::Mixed;

  // Half-support cells with a 5^d stencil: about 1.7 (3D) / 1.4 (2D) times fewer candidates
  // than support-size cells with 3^d. The Lennard-Jones walls act only within r0 < h: cells
  // of h with a 3^d stencil.
  for (CellGrid* g : {&fluid_grid_, &ghost_grid_, &inlet_grid_}) g->configure(dm.lo, dm.hi, s.h, D, s.periodic_axis, 2);
  wall_grid_.configure(dm.lo, dm.hi, std::max(s.h, s.lj_r0), D, s.periodic_axis, 1);
  if (kShepardGrid) shepard_grid_.configure(dm.lo, dm.hi, 2.0 * s.h, D, -1, 1);

  thermal_ = s.thermal.enabled();
  if (thermal_) {
    if (!fused_ || !dm.enthalpy_curve)
      throw std::logic_error("the energy equation needs the fused rate loop (Morris viscosity, eta = 0.1 h)");
    curve_ = &*dm.enthalpy_curve;
    heat_interval_ = heat_step_interval(s);
    half_space_sum_ = half_space_kernel_sum(wall_kernel_, s.dx, D);
    wall_heat_grid_.configure(dm.lo, dm.hi, wall_kernel_.support(), D, s.periodic_axis, 1);
  }
  fixed_grids(dm);
}

/// Ghosts and walls never move: sorted by cell so that their sums read memory in order, in
/// grids marked once, so that a fluid particle away from the mold skips their stencils. Again
/// where the fixed particles a rank holds change (Domain::hold_fixed_particles).
template <class Kernel, int D, bool Periodic>
void PhasedStepper<Kernel, D, Periodic>::fixed_grids(Domain& dm) {
  ghost_grid_.build(dm.ghosts.x);
  dm.reorder_ghosts(ghost_grid_.order());
  ghost_grid_.build(dm.ghosts.x);
  wall_grid_.build(dm.walls.x);
  ghost_grid_.mark_stencils_with_particles();
  wall_grid_.mark_stencils_with_particles();
  ghost_cells_.assign(ghost_search_grid(), dm.ghosts);
  if (thermal_) {
    ghost_temperature_.assign(dm.ghosts.size(), 0.0);
    ghost_conductivity_.assign(dm.ghosts.size(), 0.0);
    ghost_viscosity_.assign(dm.ghosts.size(), s_.viscosity);
    wall_heat_grid_.build(dm.walls.x);
    wall_heat_grid_.mark_stencils_with_particles();
  }
  fixed_for_ = dm.fixed_revision;
  deferred_for_ = ~std::uint64_t(0);
}

template <class Kernel, int D, bool Periodic>
void PhasedStepper<Kernel, D, Periodic>::step(Domain& dm, Real dt_cap) {
  // Each phase adds its wall time to the domain's per-phase totals (run_summary.json).
  auto timed = [](double& total, auto&& phase) {
    const auto t0 = Clock::now();
    phase();
    total += seconds_since(t0);
  };
  PhaseTimes& times = dm.times;
  ranks_.exchange_halo(dm);
  if (fixed_for_ != dm.fixed_revision) timed(times.sort, [&] { fixed_grids(dm); });
  timed(times.sort, [&] { sort(dm); });
  heat_step_ = thermal_ && dm.time >= dm.heat_step_due;
  if (heat_step_) dm.heat_step_due = dm.time + heat_interval_;
  if (thermal_) timed(times.thermal, [&] { thermal_state(dm); });
  if (air_ && air_->due(dm.steps)) timed(times.air_detect, [&] { detect_air(dm); });
  timed(times.predict, [&] { predict(dm); });
  timed(times.ghosts, [&] { ghosts(dm); });
  timed(times.rates, [&] { rates(dm); });
  if (heat_step_) timed(times.thermal, [&] { wall_heat(dm); });
  if (shifting_) timed(times.rates, [&] { shift_directions(dm); });  // counted with the rates (same sweep kind)
  if (air_) timed(times.air, [&] { bubble_force(dm); });
  WallTally wall;
  timed(times.integrate, [&] {
    choose_dt(dm, dt_cap);
    wall = kick_drift(dm);
  });
  if (thermal_) timed(times.thermal, [&] { heat_mold(dm); });
  if (air_) timed(times.air, [&] { air_->flow_through_vents(dm.dt); });  // Eq. (A5), over this step
  timed(times.inlet, [&] { inlets(dm, wall); });
  ranks_.migrate(dm);
}

/// Counting sort of the fluid by cell, its arrays permuted to match; the inlet layers placed
/// from each gate's travelled distance (section 2.4) and sorted by their grid.
template <class Kernel, int D, bool Periodic>
void PhasedStepper<Kernel, D, Periodic>::sort(Domain& dm) {
  partition_.rebalance(omp_get_max_threads());  // from the last step's rate loop
  fluid_grid_.build(dm.fluid.x);
  dm.fluid.permute(fluid_grid_.order(), &partition_);
  fluid_grid_.set_identity_order();  // the permuted particles are in cell order: no second sort

  place_inlet_particles(dm.gates, dm.time, dm.inlet);
  const size_t ni = dm.inlet.size();
  inlet_rho_.assign(ni, s_.rho0);
  inlet_p_.assign(ni, 0.0);
  inlet_m_.assign(ni, s_.rho0 * volume_);
  if (dm.fluid.with_strain) inlet_strain_.assign(ni, {0, 0, 0, 0, 0, 0});
  inlet_grid_.build(dm.inlet.x);
  const auto& order = inlet_grid_.order();
  inlet_x_.resize(order.size());
  inlet_v_.resize(order.size());
  inlet_gate_.resize(order.size());
  for (size_t k = 0; k < order.size(); ++k) {
    inlet_x_[k] = dm.inlet.x[order[k]];
    inlet_v_[k] = dm.inlet.v[order[k]];
    inlet_gate_[k] = dm.inlet.gate[order[k]];
  }
  inlet_grid_.set_identity_order();
}

/// The dry regions of the metal at the start of the step (fluid positions at time n, volumes
/// from the half-step density; the inlet layers): the bubbles and their regions
/// (air/air_model.hpp).
/// With ranks, the labels and the bubbles' sums need a reduction over the ranks here.
template <class Kernel, int D, bool Periodic>
void PhasedStepper<Kernel, D, Periodic>::detect_air(Domain& dm) {
  // The inlet layers behind each gate are metal too: without them the cells at a gate's plane
  // would be a film of "air" between the gate and the metal that has entered.
  // With several ranks every rank runs the same detection on every rank's own fluid (a
  // gather each [air] period), so that the bubbles, their pressures and the air model's
  // state are the same everywhere; the inlet particles are on every rank already.
  const FluidParticles& f = dm.fluid;
  const std::uint8_t* copy = f.copy.empty() ? nullptr : f.copy.data();
  air_points_.clear();
  fluid_volume_.clear();
  for (size_t i = 0; i < f.size(); ++i) {
    if (copy && copy[i]) continue;
    air_points_.push_back(f.x[i]);
    fluid_volume_.push_back(f.m[i] / f.rho_half[i]);
  }
  ranks_.gather_all(air_points_, fluid_volume_);
  for (size_t k = 0; k < dm.inlet.size(); ++k) {
    air_points_.push_back(dm.inlet.x[k]);
    fluid_volume_.push_back(volume_);
  }
  air_->detect(air_points_, fluid_volume_, dm.time);
}

/// Eqs. (A1)-(A3) of air/air_model.hpp: each bubble's volume and pressure from the particles
/// at time n, and its gauge pressure's push on the metal beside it.
template <class Kernel, int D, bool Periodic>
void PhasedStepper<Kernel, D, Periodic>::bubble_force(Domain& dm) {
  if (air_->bubbles().empty()) return;  // no bubble, no push
  FluidParticles& f = dm.fluid;
  // Each inlet particle's volume inside the cavity: the part of its dx layer past the gate's
  // plane (the front layer is placed dx/2 behind it).
  const InletParticles& in = dm.inlet;
  inlet_inside_.resize(in.size());
  for (size_t k = 0; k < in.size(); ++k) {
    const GateInlet& g = dm.gates[size_t(in.gate[k])];
    const Real past = (in.x[k] - g.front_layer.front()).dot(g.normal) / s_.dx;
    inlet_inside_[k] = volume_ * std::clamp(past, 0.0, 1.0);
  }
  air_->push_fluid(f.x.data(), f.m.data(), f.rho.data(), f.a.data(), f.size(), in.x.data(), inlet_inside_.data(),
                   in.size());
  if (auto why = air_->limit_exceeded()) throw InstabilityError(*why);
}

/// Values at integer time n from the half step and the last step's rates, Eq. (12) leapfrog
/// (after the sort, so that v, rho and p need no reordering); 1/rho and p/rho^2 once per
/// particle per step for the Shepard sums and the rate loop.
template <class Kernel, int D, bool Periodic>
void PhasedStepper<Kernel, D, Periodic>::predict(Domain& dm) {
  FluidParticles& f = dm.fluid;
  const size_t n = f.size();
  const double half_prev = 0.5 * dm.dt_prev;
  fluid_inv_rho_.resize(n);
  fluid_p_rho2_.resize(n);
  const std::uint8_t* held = thermal_ ? held_.data() : nullptr;
#pragma omp parallel if (n > kParallelStream)
  for_share(partition_, n, [&](size_t i) {
    f.v[i] = f.v_half[i] + half_prev * f.a[i];
    if (held && held[i]) f.v[i] = Vec3::Zero();  // frozen: it moves with the mold
    const double rho = f.rho_half[i] + half_prev * f.drho[i];
    const double p = eos_.pressure(rho);
    f.rho[i] = rho;
    f.p[i] = p;
    fluid_inv_rho_[i] = 1.0 / rho;
    fluid_p_rho2_[i] = p / (rho * rho);
  });
}

template <class Kernel, int D, bool Periodic>
SphSource PhasedStepper<Kernel, D, Periodic>::fluid_source(const Domain& dm) const {
  const FluidParticles& f = dm.fluid;
  return SphSource{&fluid_grid_,  f.x.data(), f.v.data(), f.rho.data(), f.p.data(), f.m.data(),
                   f.with_strain ? f.strain.data() : nullptr, nullptr, fluid_inv_rho_.data(), fluid_p_rho2_.data(),
                   thermal_ ? fluid_temperature_.data() : nullptr, thermal_ ? fluid_conductivity_.data() : nullptr,
                   thermal_ ? fluid_viscosity_.data() : nullptr};
}

/// Type II ghosts from their detecting points, Eqs. (13)-(15); inlet particles carry the
/// pressure of the fluid in front of their gate (inlet/gate_inlet.hpp).
template <class Kernel, int D, bool Periodic>
void PhasedStepper<Kernel, D, Periodic>::ghosts(Domain& dm) {
  const SphSource fluid_src = fluid_source(dm);
  // The grid the ghosts search, marked so that ghosts far from the fluid skip their sums.
  CellGrid& shepard_grid = ghost_search_grid();
  if (kShepardGrid) shepard_grid.build(dm.fluid.x);
  shepard_grid.mark_stencils_with_particles();
  SphSource shepard_src = fluid_src;
  shepard_src.grid = &shepard_grid;
  if (ranks_.ranks() == 1) {
    update_ghosts(kernel_, dm.ghosts, 0, dm.ghosts.size(), shepard_src, fluid_grid_, eos_, gp_, &ghosts_near_fluid_,
                  &ghost_cells_);
    update_inlet_pressure(kernel_, dm.gates, inlet_gate_.data(), inlet_x_.data(), inlet_x_.size(), fluid_src,
                          fluid_grid_, eos_, s_.gravity, volume_, inlet_rho_.data(), inlet_p_.data(), inlet_m_.data());
    return;
  }
  // Several ranks: each Shepard sum counts this rank's own fluid; where a neighbourhood spans
  // ranks (the deferred ghosts, every inlet particle) the ranks' sums are added before use.
  const FluidParticles& f = dm.fluid;
  own_mass_.resize(f.size());
  own_.resize(f.size());
  for (size_t i = 0; i < f.size(); ++i) {
    own_mass_[i] = f.copy[i] ? 0.0 : f.m[i];
    own_[i] = !f.copy[i];
  }
  shepard_src.m = own_mass_.data();
  SphSource own_src = fluid_src;
  own_src.m = own_mass_.data();
  if (deferred_for_ != ranks_.decomposition()) defer_shared_ghosts(dm);
  update_ghosts(kernel_, dm.ghosts, 0, dm.ghosts.size(), shepard_src, fluid_grid_, eos_, gp_, &ghosts_near_fluid_,
                &ghost_cells_, &deferred_ghosts_);
  ranks_.sum_in_place(deferred_ghosts_.sums);
  finish_deferred_ghosts(dm.ghosts, deferred_ghosts_, eos_, gp_);
  update_inlet_pressure(kernel_, dm.gates, inlet_gate_.data(), inlet_x_.data(), inlet_x_.size(), own_src, fluid_grid_,
                        eos_, s_.gravity, volume_, inlet_rho_.data(), inlet_p_.data(), inlet_m_.data(),
                        [&](std::vector<double>& sums) { ranks_.sum_in_place(sums); });
}

template <class Kernel, int D, bool Periodic>
void PhasedStepper<Kernel, D, Periodic>::defer_shared_ghosts(const Domain& dm) {
  const GhostParticles& g = dm.ghosts;
  DeferredGhosts& d = deferred_ghosts_;
  d.slot.assign(g.size(), -1);
  d.unread.assign(g.size(), 0);
  d.ghosts.clear();
  std::vector<std::uint32_t> mine, shared_ids;  // this rank's shared ghosts; their ids
  for (size_t a = 0; a < g.size(); ++a) {
    const bool shared = !ranks_.sums_are_local(g.detecting_point[a], g.x[a]);
    d.unread[a] = !ranks_.within_reach(g.x[a]) && !(shared && ranks_.within_reach(g.detecting_point[a]));
    if (!shared) continue;
    mine.push_back(std::uint32_t(a));
    shared_ids.push_back(g.id[a]);
  }
  // A slot for every ghost that any rank shares, in the mesh's order: each rank holds only its
  // part of the ghosts, and the ranks' sums are added slot by slot.
  ranks_.union_all(shared_ids);
  d.ghosts.assign(shared_ids.size(), DeferredGhosts::kNotHeld);
  for (std::uint32_t a : mine) {
    d.slot[a] = std::int32_t(std::lower_bound(shared_ids.begin(), shared_ids.end(), g.id[a]) - shared_ids.begin());
    d.ghosts[size_t(d.slot[a])] = a;
  }
  d.sums.assign(kShepardWidth * d.ghosts.size(), 0.0);
  deferred_for_ = ranks_.decomposition();
}

/// Eq. (6), strain rate, Eq. (7) with Eqs. (9), (10), (16): the fused one-pass loop, or the
/// two-pass loops where the strain rate is needed (chosen at start-up).
template <class Kernel, int D, bool Periodic>
void PhasedStepper<Kernel, D, Periodic>::rates(Domain& dm) {
  FluidParticles& f = dm.fluid;
  GhostParticles& g = dm.ghosts;
  reciprocals(g.rho, g.p, ghost_inv_rho_, ghost_p_rho2_);
  reciprocals(inlet_rho_, inlet_p_, inlet_inv_rho_, inlet_p_rho2_);
  const SphSource ghost_src{&ghost_grid_, g.x.data(), g.v.data(), g.rho.data(), g.p.data(), g.m.data(),
                            g.strain.empty() ? nullptr : g.strain.data(), g.active.data(), ghost_inv_rho_.data(),
                            ghost_p_rho2_.data(), ghost_temperature_.data(), ghost_conductivity_.data(),
                            ghost_viscosity_.data()};
  const SphSource inlet_src{&inlet_grid_, inlet_x_.data(), inlet_v_.data(), inlet_rho_.data(), inlet_p_.data(),
                            inlet_m_.data(), inlet_strain_.empty() ? nullptr : inlet_strain_.data(), nullptr,
                            inlet_inv_rho_.data(), inlet_p_rho2_.data(), inlet_temperature_.data(),
                            inlet_conductivity_.data(), inlet_viscosity_.data()};
  const std::array<SphSource, 3> sources{fluid_source(dm), ghost_src, inlet_src};
  // Several ranks: the halo copies are sources only (32 % more rate work at 64 ranks otherwise,
  // docs/performance.md, "MPI ranks").
  const std::uint8_t* own = ranks_.ranks() > 1 ? own_.data() : nullptr;
  const SphTargets ft{&fluid_grid_, f.x.data(), f.v.data(), f.rho.data(), f.p.data(), f.m.data(), own,
                      fluid_temperature_.data(), fluid_conductivity_.data(), fluid_viscosity_.data()};
  if (thermal_) {  // the energy equation's instances of the fused loop: Eq. (T3) on heat steps
    const Vec3* wx = dm.walls.x.data();
    auto run = [&]<class P, PairHeat Heat>() {
      fused_rates<D, Periodic, Kernel, 3, P, Heat>(kernel_, ft, 0, f.size(), sources, &wall_grid_, wx, mp_, diffusion_,
                                                   f.drho.data(), f.a.data(), partition_, f.enthalpy_rate.data());
    };
    if (mixed_pairs_) {
      if (heat_step_) run.template operator()<float, PairHeat::Conduction>();
      else run.template operator()<float, PairHeat::Viscosity>();
    } else {
      if (heat_step_) run.template operator()<double, PairHeat::Conduction>();
      else run.template operator()<double, PairHeat::Viscosity>();
    }
    return;
  }
  if (mixed_pairs_) {
    fused_rates<D, Periodic, Kernel, 3, float>(kernel_, ft, 0, f.size(), sources, &wall_grid_, dm.walls.x.data(), mp_,
                                               diffusion_, f.drho.data(), f.a.data(), partition_);
    return;
  }
  if (fused_) {
    fused_rates<D, Periodic>(kernel_, ft, 0, f.size(), sources, &wall_grid_, dm.walls.x.data(), mp_, diffusion_,
                             f.drho.data(), f.a.data(), partition_);
    return;
  }
  const bool need_strain = s_.needs_strain();
  density_rate_and_strain(kernel_, ft, 0, f.size(), sources, f.drho.data(), need_strain ? f.strain.data() : nullptr,
                          diffusion_);
  if (need_strain && g.size() > 0) {
    const SphTargets gt{&fluid_grid_, g.x.data(), g.v.data(), g.rho.data(), g.p.data(), g.m.data(), g.active.data()};
    density_rate_and_strain(kernel_, gt, 0, g.size(), sources, nullptr, g.strain.data());
  }
  acceleration(kernel_, ft, f.strain.data(), 0, f.size(), sources, &wall_grid_, dm.walls.x.data(), mp_, f.a.data());
}

template <class Kernel, int D, bool Periodic>
void PhasedStepper<Kernel, D, Periodic>::thermal_state(const Domain& dm) {
  const FluidParticles& f = dm.fluid;
  const size_t n = f.size();
  for (auto* v : {&fluid_temperature_, &fluid_conductivity_, &fluid_viscosity_}) v->resize(n);
  held_.resize(n);
  const EnthalpyCurve& curve = *curve_;
  double mu_max = curve.liquid_viscosity();
#pragma omp parallel if (n > kParallelStream) reduction(max : mu_max)
  for_share(partition_, n, [&](size_t i) {
    Real temperature, fs;
    curve.state(f.enthalpy[i], temperature, fs);
    fluid_temperature_[i] = temperature;
    fluid_conductivity_[i] = curve.conductivity(fs);
    fluid_viscosity_[i] = curve.viscosity(fs);
    held_[i] = curve.held(fs);
    mu_max = std::max(mu_max, fluid_viscosity_[i]);
  });
  max_viscosity_ = mu_max;
  const size_t ni = inlet_x_.size();
  inlet_temperature_.assign(ni, s_.thermal.pour_temperature_at(dm.time));
  inlet_conductivity_.assign(ni, curve.liquid_conductivity());
  inlet_viscosity_.assign(ni, curve.liquid_viscosity());
}

template <class Kernel, int D, bool Periodic>
void PhasedStepper<Kernel, D, Periodic>::wall_heat(Domain& dm) {
  FluidParticles& f = dm.fluid;
  const WallParticles& w = dm.walls;
  const size_t nw = w.size();
  for (auto* v : {&wall_sum_, &wall_temperature_sum_, &wall_conductivity_sum_, &wall_factor_, &wall_temperature_})
    v->resize(nw);
  wall_metal_sums(wall_kernel_, fluid_grid_, ghost_search_grid(), f.x.data(), fluid_inv_rho_.data(), f.m.data(),
                  fluid_temperature_.data(), fluid_conductivity_.data(), w.x.data(), nw, wall_sum_.data(),
                  wall_temperature_sum_.data(), wall_conductivity_sum_.data());
  const double mold_resistance = 1.0 / dm.mold.effective_h();
#pragma omp parallel for schedule(static) if (nw > 4096)
  for (size_t k = 0; k < nw; ++k) {
    const double s = wall_sum_[k];
    wall_temperature_[k] = dm.mold.surface_temperature(k);
    if (!(s > 0)) {
      wall_factor_[k] = 0.0;
      dm.mold.hold_power(k, 0.0);
      continue;
    }
    const double h_w = 1.0 / (mold_resistance + 0.5 * s_.dx * s / wall_conductivity_sum_[k]);
    wall_factor_[k] = h_w * w.area[k] / std::max(s, kWholeWetShare * half_space_sum_);
    dm.mold.hold_power(k, wall_factor_[k] * (wall_temperature_sum_[k] - wall_temperature_[k] * s));
  }
  wall_heat_loss(wall_kernel_, wall_heat_grid_, w.x.data(), wall_factor_.data(), wall_temperature_.data(), f.x.data(),
                 fluid_inv_rho_.data(), fluid_temperature_.data(), f.size(), f.enthalpy_rate.data());
}

template <class Kernel, int D, bool Periodic>
void PhasedStepper<Kernel, D, Periodic>::heat_mold(Domain& dm) {
  MoldColumns& mold = dm.mold;
  mold.take_step(dm.dt);
  if (mold.due()) mold.put_in(dm.walls.area);
}

/// The colour gradient of each fluid particle at time n, for the shift after the drift
/// (physics/particle_shifting.hpp): the same positions and grids as the rates.
template <class Kernel, int D, bool Periodic>
void PhasedStepper<Kernel, D, Periodic>::shift_directions(const Domain& dm) {
  const FluidParticles& f = dm.fluid;
  const size_t n = f.size();
  shift_volume_.resize(n);
  for (size_t i = 0; i < n; ++i) shift_volume_[i] = f.m[i] * fluid_inv_rho_[i];
  const ShiftSource sources[3] = {{&fluid_grid_, f.x.data(), shift_volume_.data(), 0.0},
                                  {&ghost_grid_, dm.ghosts.x.data(), nullptr, volume_},
                                  {&inlet_grid_, inlet_x_.data(), nullptr, volume_}};
  shift_direction_.resize(n);
#pragma omp parallel
  for_share(partition_, n, [&](size_t i) {
    Vec3 grad;
    Real divergence;
    colour_gradient(kernel_, f.x[i], i, sources, grad, divergence);
    shift_direction_[i] = shift_direction(grad, divergence, D);
  });
}

template <class Kernel, int D, bool Periodic>
void PhasedStepper<Kernel, D, Periodic>::fail_together(const Domain& dm, bool here, size_t i, const std::string& what,
                                                        const std::string& advice) const {
  if (here) fail(dm, i, what, advice);
  throw InstabilityError("instability at step " + std::to_string(dm.steps) + " on another rank: " + what, false);
}

template <class Kernel, int D, bool Periodic>
void PhasedStepper<Kernel, D, Periodic>::fail(const Domain& dm, size_t i, const std::string& what,
                                               const std::string& advice) const {
  std::ostringstream o;
  o << "instability at step " << dm.steps << ", t = " << dm.time << " s: " << what << " (fluid particle id "
    << dm.fluid.id[i] << ", position " << dm.fluid.x[i].transpose() << " m)";
  if (!advice.empty()) o << "; " << advice;
  throw InstabilityError(o.str());
}

/// Corrector for time n, the diagnostics and the instability guard, then the step from the
/// CFL, force and viscous criteria (the binding one is recorded); global over the ranks.
template <class Kernel, int D, bool Periodic>
void PhasedStepper<Kernel, D, Periodic>::choose_dt(Domain& dm, Real dt_cap) {
  FluidParticles& f = dm.fluid;
  const size_t n = f.size();
  const double half_prev = 0.5 * dm.dt_prev;
  const double rho0 = s_.rho0;
  double vmax2 = 0.0, amax2 = 0.0, ke = 0.0, dev = 0.0, rho_max = 0.0;
  long bad = -1;
  const std::uint8_t* copy = f.copy.empty() ? nullptr : f.copy.data();  // halo copies: their owner's
  const std::uint8_t* held = thermal_ ? held_.data() : nullptr;
#pragma omp parallel if (n > kParallelStream) reduction(max : vmax2, amax2, dev, rho_max) reduction(+ : ke)
  for_share(partition_, n, [&](size_t i) {
    f.v[i] = f.v_half[i] + half_prev * f.a[i];
    if (held && held[i]) f.v[i] = Vec3::Zero();
    f.rho[i] = f.rho_half[i] + half_prev * f.drho[i];
    if (copy && copy[i]) return;
    const double v2 = f.v[i].squaredNorm();
    vmax2 = std::max(vmax2, v2);
    amax2 = std::max(amax2, f.a[i].squaredNorm());
    dev = std::max(dev, std::abs(f.rho[i] - rho0) / rho0);
    rho_max = std::max(rho_max, f.rho[i]);
    ke += 0.5 * f.m[i] * v2;
    if (!std::isfinite(v2) || !std::isfinite(f.rho[i]) || !std::isfinite(f.a[i].squaredNorm())) {
#pragma omp critical
      bad = long(i);
    }
  });
  const double local_dev = dev;
  vmax2 = ranks_.max(vmax2);
  amax2 = ranks_.max(amax2);
  dev = ranks_.max(dev);
  StepDiagnostics& dg = dm.diagnostics;
  dg.kinetic_energy = ranks_.sum(ke);
  dg.max_speed = std::sqrt(vmax2);
  dg.max_density_deviation = dev;
  dg.max_acceleration = std::sqrt(amax2);
  double vmax_inlet = 0.0;
  for (const auto& g : dm.gates) vmax_inlet = std::max(vmax_inlet, g.speed(dm.time));
  const double vmax = std::max(dg.max_speed, vmax_inlet);
  if (ranks_.max(bad >= 0 ? 1.0 : 0.0) > 0)
    fail_together(dm, bad >= 0, size_t(std::max(bad, 0L)), "non-finite velocity, density or acceleration");
  if (dev > s_.max_density_deviation) {
    size_t worst = 0;
    for (size_t i = 0; i < n; ++i)
      if ((!copy || !copy[i]) && std::abs(f.rho[i] - rho0) > std::abs(f.rho[worst] - rho0)) worst = i;
    std::ostringstream o;
    o << "density deviation " << dev * 100 << " % exceeds max_density_deviation " << s_.max_density_deviation * 100
      << " %";
    const GuardScene scene{dev, s_.max_density_deviation, vmax, s_.sound_speed, s_.h};
    fail_together(dm, local_dev == dev, worst, o.str(), guard_advice(scene));
  }
  // The CFL condition on the largest local sound speed c0 (rho/rho0)^3 (sqrt of Eq. (11)'s dp/drho), not
  // on c0: a droplet that strikes a wall at a third of c0 is compressed 25 %, where sound runs
  // twice as fast, and with c0's step each bounce gained energy (docs/architecture.md,
  // departures). Never above c0's step: tension does not lengthen it.
  const double c_max = eos_.sound_speed(std::max(ranks_.max(rho_max), rho0));
  const double dt_cfl = s_.cfl * s_.h / (c_max + vmax);
  const double dt_force = amax2 > 0 ? 0.25 * std::sqrt(s_.h / std::sqrt(amax2)) : 1e300;
  // With the energy equation the mush's viscosity rises (up to 1000 times the liquid's).
  const double nu = (thermal_ ? max_viscosity_ : s_.viscosity) / s_.rho0;
  const double dt_visc = nu > 0 ? 0.125 * s_.h * s_.h / nu : 1e300;
  double dt = dt_cfl;
  TimeStepLimit limit = TimeStepLimit::Cfl;
  if (dt_force < dt) { dt = dt_force; limit = TimeStepLimit::Force; }
  if (dt_visc < dt) { dt = dt_visc; limit = TimeStepLimit::Viscous; }
  if (dt_cap < dt) { dt = dt_cap; limit = TimeStepLimit::Output; }
  dm.dt = ranks_.min(dt);
  dm.limit = limit;
  // Global: below the guard's step and not cut short by an output time (the same on every rank).
  if (dm.dt < s_.min_time_step && dm.dt < dt_cap) {
    size_t worst = 0;
    for (size_t i = 0; i < n; ++i)
      if ((!copy || !copy[i]) && f.a[i].squaredNorm() > f.a[worst].squaredNorm()) worst = i;
    fail_together(dm, dt == dm.dt, worst,
                  "time step " + std::to_string(dm.dt) + " s below min_time_step (limit: " +
                      std::string(limit_name(limit)) + ")");
  }
}

template <class Kernel, int D, bool Periodic>
int PhasedStepper<Kernel, D, Periodic>::guard_particle(FluidParticles& f, size_t i, double& deepest) {
  double depth = 0.0;
  const WallContact c = guard_.check(f.x[i], f.v_half[i], f.v[i], &depth);
  deepest = std::max(deepest, depth);
  leaving_[i] = c == WallContact::Leak;
  return c == WallContact::PutBack;
}

/// Kick and drift, and in the same pass the wall guard's test; the removals (rare) follow in
/// `inlets`, after the particles the gates release have had the same test.
template <class Kernel, int D, bool Periodic>
auto PhasedStepper<Kernel, D, Periodic>::kick_drift(Domain& dm) -> WallTally {
  FluidParticles& f = dm.fluid;
  const size_t n = f.size();
  const double dt = dm.dt;
  const double half = 0.5 * dt;
  leaving_.resize(n);
  long long contacts = 0;
  double deepest = 0.0;
  const std::uint8_t* copy = f.copy.empty() ? nullptr : f.copy.data();
#pragma omp parallel if (n > kParallelStream) reduction(+ : contacts) reduction(max : deepest)
  for_share(partition_, n, [&](size_t i) {
    if (copy && copy[i]) {  // its owner moves it; migrate drops the copy
      leaving_[i] = 0;
      return;
    }
    if (thermal_) {
      f.enthalpy[i] += dt * f.enthalpy_rate[i];
      if (held_[i]) {  // frozen: held fixed; its density still follows Eq. (6)
        f.v_half[i] = Vec3::Zero();
        f.rho_half[i] = eos_.carried(f.rho[i] + half * f.drho[i]);
        leaving_[i] = 0;
        return;
      }
    }
    f.v_half[i] = f.v[i] + half * f.a[i];
    f.rho_half[i] = eos_.carried(f.rho[i] + half * f.drho[i]);
    f.x[i] += dt * f.v_half[i];
    if (shifting_) f.x[i] += shift_step(shift_, shift_direction_[i], f.v_half[i].norm(), dt);
    fluid_grid_.wrap_position(f.x[i]);
    contacts += guard_particle(f, i, deepest);
  });
  dm.dt_prev = dt;
  dm.time += dt;
  ++dm.steps;
  return {contacts, deepest};
}

/// Each gate's layers that have moved dx past their place become fluid (section 2.4) and get
/// the wall guard's test; then the flagged leaks are removed and recorded.
template <class Kernel, int D, bool Periodic>
void PhasedStepper<Kernel, D, Periodic>::inlets(Domain& dm, WallTally wall) {
  FluidParticles& f = dm.fluid;
  const size_t n = f.size();
  // Every rank advances every gate; the rank that owns a new particle's place adds it, and
  // all take its id, so that ids are the same on any number of ranks.
  for (GateInlet& gate : dm.gates)
    advance_gate(gate, dm.time - dm.dt, dm.dt, [&](const Vec3& x, const Vec3& vel) {
      if (ranks_.owns(x)) dm.add_fluid(x, vel);
      else dm.ids.take();
    });
  const size_t nl = f.size();
  leaving_.resize(nl);
  for (size_t i = n; i < nl; ++i) wall.contacts += guard_particle(f, i, wall.deepest);
  dm.wall_contacts += wall.contacts;
  dm.max_wall_penetration = std::max(dm.max_wall_penetration, wall.deepest);
  for (size_t i = nl; i-- > 0;) {
    if (!leaving_[i]) continue;
    dm.leaks.push_back(Leak{dm.time, f.id[i], f.x[i], f.v_half[i]});
    f.swap_remove(i);
  }
}

template <class Kernel, int D, bool Periodic>
size_t PhasedStepper<Kernel, D, Periodic>::memory_bytes() const {
  auto c = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  size_t b = 0;
  for (const CellGrid* g : {&fluid_grid_, &ghost_grid_, &wall_grid_, &inlet_grid_, &shepard_grid_})
    b += g->memory_bytes();
  b += c(inlet_rho_) + c(inlet_p_) + c(inlet_m_) + c(inlet_strain_) + c(inlet_x_) + c(inlet_v_) + c(leaving_) +
       c(ghosts_near_fluid_) + ghost_cells_.memory_bytes() + c(fluid_volume_) +
       c(air_points_) + c(inlet_inside_) + c(shift_direction_) + c(shift_volume_);
  for (const auto* v : {&fluid_inv_rho_, &fluid_p_rho2_, &ghost_inv_rho_, &ghost_p_rho2_, &inlet_inv_rho_,
                        &inlet_p_rho2_})
    b += c(*v);
  return b + guard_.memory_bytes();
}

template <class Kernel>
std::unique_ptr<Stepper> make_for_kernel(Domain& dm, const WallGuard& guard, RankExchange& ranks, AirModel* air) {
  const bool periodic = dm.settings.periodic_axis >= 0;
  if (dm.settings.dimension == 2) {
    if (periodic) return std::make_unique<PhasedStepper<Kernel, 2, true>>(dm, guard, ranks, air);
    return std::make_unique<PhasedStepper<Kernel, 2, false>>(dm, guard, ranks, air);
  }
  if (periodic) return std::make_unique<PhasedStepper<Kernel, 3, true>>(dm, guard, ranks, air);
  return std::make_unique<PhasedStepper<Kernel, 3, false>>(dm, guard, ranks, air);
}

}  // namespace

std::unique_ptr<Stepper> make_stepper(Domain& dm, const WallGuard& guard, RankExchange& ranks, AirModel* air) {
  if (dm.settings.kernel == KernelChoice::CubicSpline) return make_for_kernel<CubicSpline>(dm, guard, ranks, air);
  return make_for_kernel<WendlandC2>(dm, guard, ranks, air);
}

}  // namespace ladle
