// SPDX-License-Identifier: MIT
#pragma once
/// The mold behind the metal: what the heat the metal gives up does to the mold's surface.
///
/// Each Type I particle w stands for a patch of mold surface of area A_w (the mesher's measure;
/// 2D: a length per metre of depth). The metal loses, per unit of wetted wall,
///   q_w = h_eff (T_metal,w - T_w),                                                    (T4)
/// where T_metal,w is the metal's Shepard temperature at the particle (physics/heat_conduction.hpp).
/// `fixed`: T_w is the mold's temperature and h_eff = h. `semi_infinite`: behind each patch a 1D
/// column of mold material (finite volumes, the first kFirstCellPerDiffusionLength sqrt(alpha_m
/// x 1 s) thick, each next kGrowth times thicker, kCells of them: about 36 sqrt(alpha_m x 1 s)
/// deep, so a semi-infinite solid for a minute), whose far end stays at the
/// initial temperature. T_w is the first cell's, and h_eff = 1 / (1/h + d_0 / (2 k_m)) adds the
/// half cell's resistance. The columns advance by implicit Euler (Thomas) with the flux of the
/// step, explicit in T_w, which is what the metal lost: energy is conserved to rounding.
/// Tested against the surface temperature of a semi-infinite solid heated through h from a
/// fluid at a fixed temperature (Carslaw & Jaeger 1959, section 2.7), with the step of put_in.
#include <cstdint>
#include <vector>

#include "ladle/core/case_types.hpp"
#include "ladle/io/state_file.hpp"

namespace ladle {

class MoldColumns {
 public:
  static constexpr int kCells = 24;
  static constexpr Real kGrowth = 1.3;
  static constexpr Real kFirstCellPerDiffusionLength = 0.02;

  MoldColumns() = default;
  MoldColumns(const ThermalSettings& t, size_t walls);

  size_t size() const { return walls_; }
  /// The mold's face under the flux q (W/m2): the first cell's temperature plus its half
  /// cell's drop, K.
  Real face_temperature(size_t w, Real q) const { return fixed_ ? initial_ : surface_temperature(w) + q * half_cell_resistance(); }
  Real half_cell_resistance() const { return fixed_ ? 0.0 : dz_[0] / (2 * k_); }
  /// T_w of Eq. (T4), K.
  Real surface_temperature(size_t w) const {
    return fixed_ ? initial_ : (touched_[w] ? temperature_[w * kCells] : initial_);
  }
  /// h_eff of Eq. (T4), W/(m2 K).
  Real effective_h() const { return h_eff_; }
  /// Advances column w by dt under the flux q (W/m2, into the mold) of Eq. (T4).
  void advance(size_t w, Real q, Real dt);
  /// The columns move every kInterval of simulated time (a solver step is a hundredth of
  /// that): `gather` adds a step's heat flow (W) into wall w, `due` says when the gathered
  /// heat is to be put in, `put_in` advances every column by the gathered time under its mean
  /// flux. The metal sees the mold's face of the last put_in, at most kInterval old (the
  /// first cell's own time, d0^2 / alpha_m, is 4e-4 s).
  static constexpr Real kInterval = 1e-3;
  /// The heat flow (W; 2D: W/m) into wall w of Eq. (T4), set at each heat step of the solver
  /// and held over its heat interval, as the metal holds its rates (integrate/stepper.cpp).
  void hold_power(size_t w, Real power) { power_[w] = power; }
  /// A solver step of dt under the held powers: the heat taken, and each column's gathered heat.
  void take_step(Real dt);
  bool due() const { return !fixed_ && pending_time_ >= kInterval; }
  void put_in(const std::vector<Real>& area);
  /// The heat the mold has taken up since the start, J (2D: J/m), over every column.
  Real heat_taken() const { return heat_taken_; }
  bool fixed() const { return fixed_; }

  /// The held powers and the touched columns' temperatures (a column no metal reached is at
  /// the initial one).
  void write_state(StateWriter& out) const;
  void read_state(StateReader& in);

 private:
  bool fixed_ = true;
  size_t walls_ = 0;
  Real initial_ = 293.15, h_eff_ = 0, k_ = 1, rho_c_ = 1;
  std::vector<Real> dz_;           ///< cell thicknesses, m
  std::vector<Real> temperature_;  ///< walls x kCells, K (allocated for touched columns' use)
  std::vector<std::uint8_t> touched_;
  std::vector<Real> power_;    ///< W (2D: W/m) per wall, held since the last heat step
  std::vector<Real> pending_;  ///< J (2D: J/m) gathered per wall since the last put_in
  Real pending_time_ = 0;
  Real heat_taken_ = 0;
};

}  // namespace ladle
