// SPDX-License-Identifier: MIT
#pragma once
/// Particle shifting for free-surface flows (an option, `[solver] shifting = "fickian"`): after
/// each drift a fluid particle moves down the gradient of the particle concentration, so that
/// the particles stay evenly spread where the flow stretches them (Lind, Xu, Stansby & Rogers
/// 2012, J. Comput. Phys. 231, Eqs. (8)-(9); the coefficient of Skillen et al. 2013, CMAME 265):
///   grad C_i = sum_j V_j grad_i W_ij            over fluid, ghosts and inlet particles
///   delta r_i = -A h |v_i| dt grad C_i,         A = shifting_coefficient (2 by default)
/// capped at kMaxShift dx a step. At a free surface grad C points into the fluid because the
/// support is cut, not because the particles bunch, so a particle whose divergence of the
/// position, div r_i = -sum_j V_j (r_ij . grad_i W_ij) (d in a full support), is below
/// surface_divergence does not shift. (Lind et al. keep the tangential part there, with a
/// normal from another estimate; with n = grad C / |grad C| that part is zero, so this is the
/// same rule as theirs with that normal. DualSPHysics' free-surface shifting does the same.)
/// Velocity and density are not corrected for the shift: A h |grad C| is about 0.1-0.5 inside
/// the fluid, so the shift is a fraction of the step's own drift |v| dt.
#include <cmath>
#include <cstdint>

#include "ladle/core/types.hpp"
#include "ladle/neighbors/cell_grid.hpp"

namespace ladle {

struct ShiftingParameters {
  Real coefficient = 2.0;  ///< A
  Real h = 1e-3, dx = 1e-3;
  static constexpr Real kMaxShift = 0.1;  ///< of dx, per step
  /// div r below this marks a free-surface particle: 1.5 in 2D (Lind et al. 2012), 2.4 in 3D.
  static constexpr Real surface_divergence(int dimension) { return dimension == 2 ? 1.5 : 2.4; }
};

/// A neighbour set for the colour gradient: positions binned by `grid`, and each particle's
/// volume (or `uniform_volume` where `volume` is null). `order` is the grid's order() where the
/// positions are not sorted by it (the start-up relaxation's), null where they are (the step's).
struct ShiftSource {
  const CellGrid* grid = nullptr;
  const Vec3* x = nullptr;
  const Real* volume = nullptr;
  Real uniform_volume = 0.0;
  const std::uint32_t* order = nullptr;
};

/// grad C_i and div r_i of particle i at x_i (skips j == self in the first source).
template <class Kernel, int NSources>
void colour_gradient(const Kernel& kernel, const Vec3& xi, size_t self, const ShiftSource (&sources)[NSources],
                     Vec3& grad, Real& divergence) {
  const double support2 = kernel.support() * kernel.support();
  grad = Vec3::Zero();
  divergence = 0.0;
  for (int s = 0; s < NSources; ++s) {
    const ShiftSource& src = sources[s];
    if (!src.grid) continue;
    src.grid->for_each_stencil_range(xi, [&](std::uint32_t b, std::uint32_t e) {
      for (std::uint32_t k = b; k < e; ++k) {
        const std::uint32_t j = src.order ? src.order[k] : k;
        if (s == 0 && j == self) continue;
        Vec3 d = xi - src.x[j];
        src.grid->wrap_displacement(d);
        const double r2 = d.squaredNorm();
        if (r2 >= support2 || r2 == 0.0) continue;
        const double r = std::sqrt(r2);
        const double vf = (src.volume ? src.volume[j] : src.uniform_volume) * kernel.grad_factor(r);
        grad += vf * d;
        divergence -= vf * r2;
      }
    });
  }
}

/// The direction part of delta r_i: grad C_i, or nothing at a free surface.
inline Vec3 shift_direction(const Vec3& grad, Real divergence, int dimension) {
  return divergence >= ShiftingParameters::surface_divergence(dimension) ? grad : Vec3::Zero();
}

/// delta r_i from the direction, the particle's speed and the step, capped.
inline Vec3 shift_step(const ShiftingParameters& p, const Vec3& direction, Real speed, Real dt) {
  Vec3 dr = -p.coefficient * p.h * speed * dt * direction;
  const double cap = ShiftingParameters::kMaxShift * p.dx, len = dr.norm();
  if (len > cap) dr *= cap / len;
  return dr;
}

}  // namespace ladle
