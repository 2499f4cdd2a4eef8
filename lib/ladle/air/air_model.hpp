// SPDX-License-Identifier: MIT
#pragma once
/// Entrapped air with a pressure: the adiabatic bubble model (issue 15; FLOW-3D's "adiabatic
/// bubbles" are the commercial precedent, Hirt 2013). No equation of it is in the seed paper,
/// which has no air; docs/architecture.md lists it among the departures.
///
/// Every `period` steps the solver labels the dry regions of the cavity with ladle-post's
/// wet/dry rule (voids/cavity_grid.hpp: the colour function on the dx/2 cavity grid, wall
/// corrected), the dry cells opened by dx (voids/regions.hpp: a liquid film of one or two
/// particles, which the colour reads as broken, joins no regions; without it the seed fill's
/// lower pores vented through their splashing cover 20 times and lost half their area). A region that touches a [[vent]] box or the grid's open border is vented
/// (gauge 0); a region smaller than (2 dx)^d is below resolution (gauge 0); every other region
/// is a bubble (air/bubbles.hpp) with the pressure of Eq. (A1):
///   p_b = p_atm (m_b / (rho_atm V_b))^kappa.
///
/// The labels are refreshed every `period` steps, the volumes every step. A count of dry cells
/// moves in steps of a cell, and a pressure held for `period` steps lags the bubble's own
/// oscillation: both drive the bubble and the liquid under it unstable (a 2 % volume step is
/// 3 kPa). So each detection fixes, per bubble b, the weights w_c of its missing neighbours:
/// the dry fraction 1 - C/C_ref (clamped to [0, 1]) of its cells and of the cavity cells within
/// 2h of them, and in the mold cells that of their nearest cavity cell (the Type II ghosts
/// beside dry cells see no fluid and are inactive; those beside wet ones stand for liquid).
/// With S_b(x) = sum_c w_c V_c W(x - x_c), the smoothed dry fraction (1/2 on the bubble's
/// surface wherever the surface lies in its cells), and L_b = sum_i V_i S_b(x_i) over the fluid
/// (V_i = m_i / rho_i) and the inlet layers (V_i: the part of a particle's dx layer past its
/// gate's plane; the layers cross it steadily, while the fluid grows a layer at a time):
///   V_b(t) = V_b(t_d) - 2 (L_b(t) - L_b(t_d)),                                   (A2)
/// t_d the detection. Liquid that moves into the bubble by d A raises L_b by S_b d A = d A / 2 at
/// its surface. V_b(t_d) is the integral of 1 - C/C_ref (ladle-post's wall-corrected dry
/// fraction) over the bubble's cells and the cavity cells within 2h of them, which hold the
/// surface's whole colour transition: sum_c V_c (1 - C_c / C_ref,c), from the detection's
/// colour at the cell centres.
///
/// The gauge pressure acts on the metal as the pressure of the missing neighbours at the
/// bubble's side of its surface. With the symmetric pressure term of Eq. (7), a missing
/// neighbour j at pressure P adds -m_j (P/rho_i^2 + P/rho_j^2) grad_i W_ij; with the weighted
/// cells standing for the missing particles (m_j / rho_j = w_c V_c, rho_j = rho_i):
///   a_i += -(2 (p_b - p_atm) / rho_i) grad S_b(x_i),                              (A3)
/// which is also minus the gradient of the air's energy (dE = -(p_b - p_atm) dV_b) with V_b of
/// Eq. (A2): the coupling conserves energy, and the force acts where the volume is measured.
/// A bubble at p_atm exerts no force; over a flat surface of area A the force sums to
/// (p_b - p_atm) A (tested); a droplet inside a bubble is pressed alike from every side.
/// A bubble below p_atm pulls, but never harder than the liquid's own tension floor lets it
/// (physics/eos_tait.hpp: tension_limit x B): the push takes
///   max(p_b - p_atm, -tension_limit B)                                           (A6)
/// for p_b - p_atm. The liquid beside the bubble cannot hold a lower pressure, so a stronger
/// pull threw the surface's particles into the bubble (the fluidity channel at dx = 1 mm,
/// whose fragmented stream's pockets read 0.02 to 30 kPa absolute; docs/architecture.md).
/// S_b and its gradient are computed at the cell centres at each detection and interpolated
/// (multi-linear) at the particles. A bubble smaller than a kernel support (a disc or ball of
/// radius 2h: 21 dx^2, 74 dx^3) stays at the atmosphere's state: the colour smears a surface
/// over 2h on either side, so such a bubble has no dry core and its volume swings with each
/// particle that passes (a 4 dx^2 bubble riding the seed fill's jet read 2.3 to 4.1 bar). Its
/// push on the metal starts at four supports' volume and rises linearly to the whole gauge
/// pressure at sixteen (340 dx^2 in 2D, a ball of 8 h radius in 3D): in the seed fill's splash
/// zone, pockets of 20 to 200 dx^2 among the droplets read -8 to +60 kPa from one detection to
/// the next and threw their particles at up to 5e4 m/s^2 (the run stopped at 0.39 s). Their
/// pressures are still reported.
///
/// Between detections a permeable mold wall (Darcy, isothermal ideal gas through a wall of
/// thickness L) lets a bubble's air out (or in) at
///   dm/dt = -(k / (mu_air L)) A_wall (p_b^2 - p_atm^2) / (2 R T),               (A4)
/// with A_wall the faces its cells share with the mold.
///
/// A [[vent]] with an `area` A is an orifice, not an opening: a region that touches it stays a
/// bubble, and every step its air flows through the orifices it touches (their areas summed) as
/// isentropic nozzle flow of air (gamma = 1.4, whatever the bubble's kappa), from the side at the
/// higher pressure p_u, density rho_u, to the other at p_d:
///   dm/dt = -+ C_d A sqrt(2 gamma/(gamma - 1) p_u rho_u (r^(2/gamma) - r^((gamma+1)/gamma))),   (A5)
/// r = max(p_d / p_u, (2/(gamma+1))^(gamma/(gamma-1)) = 0.528): choked past the critical ratio
/// (e.g. ISO 5167's orifice with the expansion of an ideal gas; C_d = [air]
/// vent_discharge_coefficient, 0.61 for a sharp edge). Explicit over the step, never past the
/// atmosphere's state. So a small vent holds pressure for a while; an open vent releases it at once.
///
/// The model holds while the liquid's compression under the gauge pressure, about
/// (p_b - p_atm)/(rho0 c0^2), stays small: the run stops with one line when a bubble's gauge
/// pressure passes half of the Tait stiffness B = rho0 c0^2 / 7 (the liquid then gives up 6 %
/// of its volume), before the solver blows up.
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ladle/air/bubbles.hpp"
#include "ladle/core/case_types.hpp"
#include "ladle/io/state_file.hpp"
#include "ladle/voids/cavity_grid.hpp"

namespace ladle {

/// Eq. (A5): the mass flow (kg/s; 2D: kg/(s m)) through an orifice of C_d A (m2; 2D: m) from
/// the side at (p_up, rho_up) to the side at p_down <= p_up, choked past the critical ratio.
Real orifice_flow(Real cd_area, Real p_up, Real rho_up, Real p_down);

class AirModel {
 public:
  /// `mask` is the cavity on its grid (cavity.vti); `dx`, `h` the particle spacing and the
  /// smoothing length; `liquid_stiffness` the Tait B (Pa). Not for periodic runs: the grid's
  /// border is open, and the labels do not wrap.
  /// `liquid_tension` the Tait floor's tension (Pa, tension_limit × B; infinity: none), which
  /// bounds a bubble's pull on the metal.
  AirModel(const AirSettings& settings, CavityMask mask, Real dx, Real h, Real liquid_stiffness,
           Real liquid_tension = std::numeric_limits<Real>::infinity());

  const AirSettings& settings() const { return settings_; }
  /// Whether step `step` starts with a detection.
  bool due(std::int64_t step) const { return step % settings_.period == 0; }
  /// Labels the dry regions of the fluid particles `x` with volumes m/rho at `time`, carries
  /// the bubbles' air (Eq. (A4) since the last detection first), and builds each bubble's
  /// region, volume and force fields.
  void detect(std::span<const Vec3> x, std::span<const Real> volume, Real time);
  /// Every step, for the fluid particles [0, n) at positions `x` with mass `m` and density
  /// `rho`, and the `ni` inlet-layer particles at `inlet_x` with `inlet_inside` of their
  /// volume past their gate's plane: each bubble's volume by Eq. (A2), its pressure by
  /// Eq. (A1), and the pressure's force, Eq. (A3), added to the fluid's `a`. With ranks, the
  /// per-bubble sums are a reduction here.
  void push_fluid(const Vec3* x, const Real* m, const Real* rho, Vec3* a, size_t n, const Vec3* inlet_x = nullptr,
                  const Real* inlet_inside = nullptr, size_t ni = 0);
  /// Every step after push_fluid: the air that flows through the orifice vents over a step of
  /// `dt`, Eq. (A5), at the pressures of push_fluid.
  void flow_through_vents(Real dt);
  /// Air that left (positive) or entered the bubbles through orifice vents so far.
  Real orifice_mass() const { return orifice_mass_; }

  const std::vector<Bubble>& bubbles() const { return tracker_.bubbles(); }
  BubbleTracker& tracker() { return tracker_; }
  const BubbleTracker& tracker() const { return tracker_; }
  /// Events since the last call.
  std::vector<BubbleEvent> take_events() { return std::exchange(events_, {}); }
  /// The one-line reason to stop when a bubble is compressed past the model's limit, else empty.
  std::optional<std::string> limit_exceeded() const;
  /// Air let out through permeable walls so far.
  Real wall_leak_mass() const { return wall_leak_mass_; }
  const CavityMask& mask() const { return mask_; }

  void write_state(StateWriter& out) const;
  void read_state(StateReader& in);
  /// Bytes held (container capacities); bytes_per_cell() of them scale with the grid.
  size_t memory_bytes() const;
  static constexpr size_t bytes_per_cell() {
    return sizeof(std::uint8_t) /*inside*/ + sizeof(float) /*distance*/ + sizeof(float) /*reference*/ +
           sizeof(std::uint8_t) /*open*/ + sizeof(std::uint8_t) /*grid edge*/ + sizeof(int) /*tags*/ +
           sizeof(FieldCell) /*owner, S, grad S*/ + sizeof(std::uint8_t) /*live*/ + sizeof(float) /*B_b's weight*/;
  }

 private:
  DryRegions classify(const std::vector<std::uint8_t>& dry) const;
  void leak_through_walls(Real elapsed);
  /// Each bubble's volume (Eq. (A2)) from bubble_liquid_, its pressure (Eq. (A1)) and the
  /// gauge pressure that pushes (push_gauge_).
  void update_bubbles();
  /// Takes `out` kg of air (negative: puts it in) from bubble b, explicitly and never past the
  /// atmosphere's state, and sets its pressure; returns what left (Eqs. (A4), (A5)).
  Real let_out(Bubble& b, Real out) const;
  /// field_ from the tracker's cell tags and source_weight_; with the detection's `colour`,
  /// source_weight_ and each bubble's detected volume first (resuming has them from the
  /// checkpoint).
  void build_fields(const std::vector<float>* colour);
  /// S_b and grad S_b into field_ from the weights (build_fields' last pass).
  void sum_fields(const std::vector<int>& owner, const std::vector<std::uint8_t>& compute);
  /// The field values at x: S_b and grad S_b of the bubble owning x's nearest cell (-1: none).
  int interpolate(const Vec3& x, Real* s, Vec3* f) const;
  template <int D>
  int interpolate_in(const Vec3& x, Real* s, Vec3* f) const;
  /// 0 below four kernel supports' volume, rising to 1 at sixteen: the share of a bubble's
  /// gauge pressure that pushes the metal.
  Real resolved_fraction(Real volume) const;
  /// Vent v's orifice area (0: an open vent).
  Real orifice_area(size_t v) const { return v < settings_.vent_areas.size() ? settings_.vent_areas[v] : 0.0; }
  std::vector<Real> push_gauge_;       ///< scratch: per bubble, the gauge pressure that pushes
  std::vector<int> particle_owner_;    ///< scratch of push_fluid
  std::vector<Real> block_liquid_;     ///< scratch: per block of particles and bubble, sum V_i S_b(x_i)
  std::vector<Vec3> particle_force_;   ///< scratch: grad S_b(x_i)
  std::vector<Real> bubble_liquid_;    ///< scratch: L_b

  AirSettings settings_;
  CavityMask mask_;
  Real dx_, h_, stiffness_;
  Real tension_;  ///< Pa: the liquid's tension floor, the largest pull of a bubble (Eq. A6)
  int reach_ = 1;                        ///< cells within the kernel support 2h
  Real inverse_spacing_ = 1;             ///< 1 / the cavity grid's spacing
  std::vector<float> reference_;         ///< colour of the full cavity (wall correction)
  std::vector<std::uint8_t> open_cell_;  ///< cells in reach of a vent box or on an open border
  /// Per cell: which of its neighbours lie outside the grid (edge_bit), so that the spreads and
  /// the change test need no division of the cell index.
  std::vector<std::uint8_t> grid_edge_;
  std::vector<Index> wall_cells_;        ///< cavity cells beside a mold cell, in index order
  /// Cavity cells within half a cell of an orifice vent (one with an area), with the vent's
  /// index, in cell order.
  std::vector<std::pair<Index, int>> orifice_cells_;
  Real resolution_volume_ = 0;  ///< a kernel support's volume: smaller bubbles are at p_atm
  Index min_bubble_cells_ = 1;
  int film_cells_ = 0;  ///< open_dry_cells' radius
  BubbleTracker tracker_;
  std::vector<BubbleEvent> events_;
  Real last_time_ = 0;
  bool detected_ = false;
  Real wall_leak_mass_ = 0;
  Real orifice_mass_ = 0;
  struct Offset {
    int di, dj, dk;
    Real w;       ///< W(x - x_c) for the cell at this offset
    Vec3 grad;    ///< grad W(x - x_c)
  };
  std::vector<Offset> stencil_;
  // The fields of Eqs. (A2), (A3), from the last detection (rebuilt on resume, never saved).
  struct FieldCell {
    int owner = -1;               ///< the bubble b whose fields these are (-1: none)
    float s = 0;                  ///< S_b
    float grad[3] = {0, 0, 0};    ///< grad S_b
  };
  std::vector<FieldCell> field_;  ///< per cell, packed: push_fluid reads all of it at once
  /// Per cell: 1 within a cell of a non-zero S_b or grad S_b (small: it stays in cache for the
  /// particles far from every bubble).
  std::vector<std::uint8_t> live_;
  void mark_live_cells();
  std::vector<float> source_weight_; ///< per cell: its weight in B_b (saved: it needs the colour)
};

}  // namespace ladle
