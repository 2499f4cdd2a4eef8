// SPDX-License-Identifier: MIT
#pragma once
/// A read-only view of one particle set as a neighbour source for kernel sums: positions,
/// velocities, densities, pressures, masses and strain rates, found through its CellGrid.
/// Fluid, Type II ghosts and inlet particles are all sources for the fluid's sums.
#include <array>
#include <cstdint>

#include "ladle/core/types.hpp"
#include "ladle/neighbors/cell_grid.hpp"

namespace ladle {

struct SphSource {
  const CellGrid* grid = nullptr;
  const Vec3* x = nullptr;
  const Vec3* v = nullptr;
  const Real* rho = nullptr;
  const Real* p = nullptr;
  const Real* m = nullptr;
  const std::array<Real, 6>* strain = nullptr;  ///< may be null (zero strain)
  const std::uint8_t* active = nullptr;         ///< may be null (all active)
  const Real* inv_rho = nullptr;                ///< 1 / rho, for the fused rate loop
  const Real* p_rho2 = nullptr;                 ///< p / rho^2, for the fused rate loop
  // The energy equation's fields (the fused loop's heat instances read them).
  const Real* temperature = nullptr;            ///< K
  const Real* conductivity = nullptr;           ///< W/(m K); 0 = takes no part in the conduction
  const Real* viscosity = nullptr;              ///< Pa s, per particle (it rises with the solid fraction)
  bool empty() const { return grid == nullptr || grid->order().empty(); }
};

/// Strain components are stored xx, yy, zz, xy, xz, yz.
inline constexpr int strain_slot(int a, int b) {
  if (a == b) return a;
  const int lo = a < b ? a : b, hi = a < b ? b : a;
  return lo == 0 ? (hi == 1 ? 3 : 4) : 5;
}

}  // namespace ladle
