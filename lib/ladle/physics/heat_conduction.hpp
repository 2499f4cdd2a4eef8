// SPDX-License-Identifier: MIT
#pragma once
/// Heat in the metal: conduction between particles and the loss to the mold (issue 20; the
/// seed paper writes its energy equation, Eq. (8), and does not solve it).
///
/// Conduction, Eq. (T3) (Cleary & Monaghan 1999, "Conduction modelling using smoothed particle
/// hydrodynamics", J. Comput. Phys. 148, 227-264: Brookshaw's Laplacian with the harmonic mean
/// of the conductivities, exact in flux across a jump of k):
///   dH_i/dt = sum_j m_j / (rho_i rho_j) 4 k_i k_j / (k_i + k_j) (T_i - T_j) x_ij . grad_i W_ij / (r_ij^2 + eta^2)
/// Computed in the fused rate loop (physics/fluid_rates.hpp, its Conduction instance, which packs
/// k_i + k_j and 4 k_i k_j (T_i - T_j) per pair and divides once for 1/(r^2 + eta^2) and
/// 1/(k_i + k_j)). Ghosts take no part (k = 0): the wall is adiabatic to the conduction, and
/// the heat leaves through Eq. (T4).
///
/// Loss to the mold, Eq. (T4) (thermal/mold_columns.hpp has the mold's side): each Type I
/// particle w of area A_w draws
///   P_w = h_w A_w / max(S_w, 0.9 S_half) sum_j V_j W(x_w - x_j) (T_j - T_w),  S_w = sum_j V_j W(x_w - x_j)
///   h_w = 1 / (1 / h_eff + (dx/2) / k_w)
/// (h_eff the interface's and the mold's, thermal/mold_columns.hpp; (dx/2) / k_w the metal's half row
/// between the wall and the first row of particles, k_w their Shepard conductivity)
/// from the fluid j near it, each particle its share, so that dH_i/dt -= P_w's term of i / m_i.
/// The Shepard sum S_w is about S_half (the sum of a lattice half-space at its wall) under metal
/// that wets the wall, less where the metal only touches it: P_w is then h_eff A_w times the
/// wetted share min(1, S_w / (0.9 S_half)) times the metal's Shepard temperature less the
/// wall's (0.9: the particles' disorder moves S_w by a few per cent under still metal).
/// W here has half the smoothing length (support h): the wall draws from the first row of
/// metal, as a finite volume's face would. With the full kernel it drew from 2h deep, past
/// the conduction of the first rows: the still pool of tests/integrate/test_thermal.cpp (Bi = 1,
/// ten rows) then cooled 4 % fast at Fo = 1.5.
#include <cmath>
#include <cstdint>

#include "ladle/core/types.hpp"
#include "ladle/neighbors/cell_grid.hpp"

namespace ladle {

/// The kernel sum of a dx lattice filling the half-space beyond a wall, at a point of the wall
/// (the first row dx/2 from it, the inner-node placement of the seed paper's section 2.3): S_half.
template <class Kernel>
double half_space_kernel_sum(const Kernel& kernel, double dx, int dimension) {
  const int reach = int(std::ceil(kernel.support() / dx)) + 1;
  double sum = 0.0;
  const double volume = std::pow(dx, dimension);
  for (int a = 0; a <= reach; ++a)  // rows into the metal: dx/2, 3dx/2, ...
    for (int b = -reach; b <= reach; ++b)
      for (int c = dimension == 3 ? -reach : 0; c <= (dimension == 3 ? reach : 0); ++c) {
        const double y = (a + 0.5) * dx, x = (b + 0.5) * dx, z = dimension == 3 ? (c + 0.5) * dx : 0.0;
        sum += volume * kernel.w(std::sqrt(x * x + y * y + z * z));
      }
  return sum;
}

/// Eq. (T4)'s sums at walls [0, nw): S_w, sum_j V_j W T_j and sum_j V_j W k_j over the fluid of
/// `fluid_grid`. Walls with no fluid within the support get zeros.
/// `fluid_grid` must be in the fluid's order (order() the identity) and `marks` a grid of the
/// same fluid whose stencil marks reject walls with no fluid near (it may be fluid_grid).
template <class Kernel>
void wall_metal_sums(const Kernel& kernel, const CellGrid& fluid_grid, const CellGrid& marks, const Vec3* fx,
                     const Real* inv_rho, const Real* m, const Real* temperature, const Real* conductivity,
                     const Vec3* wall_x, size_t nw, Real* s_out, Real* st_out, Real* sk_out) {
  const double support = kernel.support(), support2 = support * support;
#pragma omp parallel for schedule(dynamic, 256) if (nw > 4096)
  for (size_t w = 0; w < nw; ++w) {
    double s = 0.0, st = 0.0, sk = 0.0;
    const Vec3 xw = wall_x[w];
    if (marks.stencil_may_hold_particles(xw))
      // The cells that meet the support's ball only (the kernel's support is h: a few cells).
      fluid_grid.for_each_ball_range_of(fluid_grid.coords_of(xw), xw, support, [&](std::uint32_t b, std::uint32_t e) {
        for (std::uint32_t j = b; j < e; ++j) {
          const double r2 = (xw - fx[j]).squaredNorm();
          if (r2 >= support2) continue;
          const double vw = m[j] * inv_rho[j] * kernel.w(std::sqrt(r2));
          s += vw;
          st += vw * temperature[j];
          sk += vw * conductivity[j];
        }
      });
    s_out[w] = s;
    st_out[w] = st;
    sk_out[w] = sk;
  }
}

/// Eq. (T4) on the fluid [0, n): dH_i/dt -= (1 / rho_i) sum_w g_w W(x_i - x_w) (T_i - T_w), with
/// g_w = h_w A_w / max(S_w, 0.9 S_half) (0 for dry walls) and T_w from the mold, through the walls'
/// grid `wall_grid` (its stencil reaching the kernel's support).
template <class Kernel>
void wall_heat_loss(const Kernel& kernel, const CellGrid& wall_grid, const Vec3* wall_x, const Real* g,
                    const Real* wall_temperature, const Vec3* fx, const Real* inv_rho, const Real* temperature,
                    size_t n, Real* dh) {
  const double support2 = kernel.support() * kernel.support();
#pragma omp parallel for schedule(static) if (n > 4096)
  for (size_t i = 0; i < n; ++i) {
    if (!wall_grid.stencil_may_hold_particles(fx[i])) continue;
    double loss = 0.0;
    wall_grid.for_each_candidate(fx[i], [&](std::uint32_t w) {
      if (g[w] == 0.0) return;
      const double r2 = (fx[i] - wall_x[w]).squaredNorm();
      if (r2 >= support2) return;
      loss += g[w] * kernel.w(std::sqrt(r2)) * (temperature[i] - wall_temperature[w]);
    });
    dh[i] -= inv_rho[i] * loss;
  }
}

}  // namespace ladle
