// SPDX-License-Identifier: MIT
#include "ladle/thermal/mold_columns.hpp"

#include <cmath>

namespace ladle {

MoldColumns::MoldColumns(const ThermalSettings& t, size_t walls)
    : fixed_(t.mold_model == MoldThermal::FixedTemperature), walls_(walls), initial_(t.mold_temperature) {
  h_eff_ = t.heat_transfer_coefficient;
  power_.assign(walls, 0.0);
  if (fixed_) return;
  k_ = t.mold_conductivity;
  rho_c_ = t.mold_density * t.mold_specific_heat;
  const Real alpha = k_ / rho_c_;
  Real d = kFirstCellPerDiffusionLength * std::sqrt(alpha * 1.0);
  for (int c = 0; c < kCells; ++c, d *= kGrowth) dz_.push_back(d);
  h_eff_ = 1.0 / (1.0 / t.heat_transfer_coefficient + dz_[0] / (2 * k_));
  temperature_.assign(walls * kCells, initial_);
  touched_.assign(walls, 0);
  pending_.assign(walls, 0.0);
}

void MoldColumns::take_step(Real dt) {
  Real heat = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : heat) if (walls_ > 4096)
  for (size_t w = 0; w < walls_; ++w) {
    heat += power_[w] * dt;
    if (!fixed_ && power_[w] != 0) pending_[w] += power_[w] * dt;
  }
  heat_taken_ += heat;
  pending_time_ += dt;
}

void MoldColumns::put_in(const std::vector<Real>& area) {
  const Real dt = pending_time_;
#pragma omp parallel for schedule(static) if (walls_ > 4096)
  for (size_t w = 0; w < walls_; ++w) {
    advance(w, pending_[w] / (area[w] * dt), dt);
    pending_[w] = 0.0;
  }
  pending_time_ = 0.0;
}

void MoldColumns::advance(size_t w, Real q, Real dt) {
  if (fixed_ || (q == 0 && !touched_[w])) return;
  touched_[w] = 1;
  // Implicit Euler: rho c dz_c (T'_c - T_c) / dt = flux in - flux out, with conductances
  // between cell centres k / ((dz_c + dz_c+1) / 2) and to the far end (at the initial
  // temperature) k / (dz_last / 2). Thomas algorithm, one column of kCells.
  Real* temp = &temperature_[w * kCells];
  Real a[kCells], b[kCells], c[kCells], r[kCells];
  for (int i = 0; i < kCells; ++i) {
    const Real cap = rho_c_ * dz_[size_t(i)] / dt;
    const Real g_up = i > 0 ? k_ / (0.5 * (dz_[size_t(i - 1)] + dz_[size_t(i)])) : 0.0;
    const Real g_down = i + 1 < kCells ? k_ / (0.5 * (dz_[size_t(i)] + dz_[size_t(i + 1)])) : k_ / (0.5 * dz_[size_t(i)]);
    a[i] = -g_up;
    c[i] = i + 1 < kCells ? -g_down : 0.0;
    b[i] = cap + g_up + g_down;
    r[i] = cap * temp[i] + (i == 0 ? q : 0.0) + (i + 1 == kCells ? g_down * initial_ : 0.0);
  }
  for (int i = 1; i < kCells; ++i) {
    const Real m = a[i] / b[i - 1];
    b[i] -= m * c[i - 1];
    r[i] -= m * r[i - 1];
  }
  temp[kCells - 1] = r[kCells - 1] / b[kCells - 1];
  for (int i = kCells - 2; i >= 0; --i) temp[i] = (r[i] - c[i] * temp[i + 1]) / b[i];
}

void MoldColumns::write_state(StateWriter& out) const {
  out.put(heat_taken_);
  out.put_vector(power_);
  if (fixed_) return;
  out.put(pending_time_);
  out.put_vector(pending_);
  std::vector<std::uint64_t> which;
  for (size_t w = 0; w < walls_; ++w)
    if (touched_[w]) which.push_back(w);
  out.put_vector(which);
  for (std::uint64_t w : which)
    for (int i = 0; i < kCells; ++i) out.put(temperature_[w * kCells + size_t(i)]);
}

void MoldColumns::read_state(StateReader& in) {
  heat_taken_ = in.get<Real>();
  in.get_vector(power_);
  if (power_.size() != walls_) throw StateFileError("mold heat flows of another number of walls");
  if (fixed_) return;
  pending_time_ = in.get<Real>();
  in.get_vector(pending_);
  if (pending_.size() != walls_) throw StateFileError("mold heat of another number of walls");
  std::vector<std::uint64_t> which;
  in.get_vector(which);
  std::fill(touched_.begin(), touched_.end(), 0);
  std::fill(temperature_.begin(), temperature_.end(), initial_);
  for (std::uint64_t w : which) {
    if (w >= walls_) throw StateFileError("a mold column beyond the walls of this mesh");
    touched_[w] = 1;
    for (int i = 0; i < kCells; ++i) temperature_[w * kCells + size_t(i)] = in.get<Real>();
  }
}

}  // namespace ladle
