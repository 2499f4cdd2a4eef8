// SPDX-License-Identifier: MIT
#pragma once
/// Type II ghost particles take their values from their detecting points A' (section 2.3):
/// Shepard interpolation of the fluid, Eqs. (13)-(15) of the seed paper,
///   f_A' = sum_j f_j (m_j/rho_j) W_A'j / sum_j (m_j/rho_j) W_A'j,
/// then the velocity is mirrored about the wall: v_A = v_t - v_n (free slip) or
/// v_A = -v_t - v_n (no slip; the paper's text prints the free-slip formula for both).
/// With GhostPressure::Hydrostatic the ghost adds the hydrostatic head between A' and A,
/// p_A = max(0, p_A' + rho_A' g . (x_A - x_A')), and takes the matching density from Eq. (11).
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ladle/core/case_types.hpp"
#include "ladle/neighbors/sph_source.hpp"
#include "ladle/particles/particle_store.hpp"
#include "ladle/physics/eos_tait.hpp"

namespace ladle {

/// Mirrors a velocity sampled at A' for the ghost with unit normal n (pointing into the fluid).
inline Vec3 mirror_ghost_velocity(const Vec3& v_detect, const Vec3& n, WallCondition wall) {
  const Vec3 vn = v_detect.dot(n) * n;
  const Vec3 vt = v_detect - vn;
  return wall == WallCondition::FreeSlip ? Vec3(vt - vn) : Vec3(-vt - vn);
}

struct GhostUpdateParameters {
  WallCondition wall = WallCondition::FreeSlip;
  GhostPressure pressure = GhostPressure::Hydrostatic;
  Vec3 gravity = Vec3::Zero();
  /// Minimum Shepard weight sum for a ghost to count as wetted; below it the ghost is inactive
  /// (no fluid near its detecting point) and takes no part in the sums.
  Real min_weight = 0.05;
  /// Set dry the ghosts that no fluid particle can see (none within their support). Only
  /// where the fluid alone reads ghosts: with the strain-rate viscosity a ghost's strain sums
  /// over neighbouring ghosts too, and those may lie beyond every fluid particle's support.
  bool skip_unseen = true;
};

/// Shepard interpolation of the fluid at a point, Eqs. (13)-(15): the weight sum
/// sum_j (m_j/rho_j) W and the normalised pressure, density and velocity (zero where weight is 0).
struct ShepardSample {
  double weight = 0.0, p = 0.0, rho = 0.0;
  Vec3 v = Vec3::Zero();
};

/// `scratch` (optional, reused between calls: one per thread) holds the indices of the fluid
/// within the support: candidates are compacted into it without a branch, then summed, which
/// spares the mispredicted branch of a stencil where about half the candidates lie beyond it.
/// `cell` (optional, >= 0) is the cell of `point` in fluid.grid where the caller knows it.
/// shepard_sums leaves the sums unnormalised (sum f_j V_j W and the weight): what a rank adds
/// to another's where a neighbourhood spans ranks; `normalised` divides them.
template <class Kernel>
ShepardSample shepard_sums(const Kernel& kernel, const Vec3& point, const SphSource& fluid, const CellGrid& wrap_grid,
                           std::vector<std::uint32_t>* scratch = nullptr, int cell = -1) {
  ShepardSample s;
  if (fluid.empty()) return s;
  const double support2 = kernel.support() * kernel.support();
  const bool periodic = wrap_grid.periodic_axis() >= 0;
  const std::uint32_t* order = fluid.grid->order().data();
  std::vector<std::uint32_t> local;
  std::vector<std::uint32_t>& within = scratch ? *scratch : local;
  size_t count = 0;
  // Row ranges of the fluid grid's cells that meet the support's ball around the point: a
  // point with no fluid in its stencil (most of a mold's ghosts, most of the time) costs the
  // cell starts only.
  const int c = cell >= 0 ? cell : fluid.grid->cell_of(point);
  fluid.grid->for_each_ball_range_of(fluid.grid->coords_of_cell(c), point, kernel.support(),
                                     [&](std::uint32_t b, std::uint32_t e) {
    if (within.size() < count + (e - b)) within.resize(2 * (count + (e - b)));
    std::uint32_t* out = within.data();
    for (std::uint32_t k = b; k < e; ++k) {
      const std::uint32_t j = order[k];
      Vec3 d = point - fluid.x[j];
      if (periodic) wrap_grid.wrap_displacement(d);
      out[count] = j;
      count += d.squaredNorm() < support2;
    }
  });
  const std::uint32_t* idx = within.data();
  const double* fx = fluid.x[0].data();
  const double* fv = fluid.v[0].data();
  const double *fm = fluid.m, *frho = fluid.rho, *finv = fluid.inv_rho, *fp = fluid.p;
  const double px = point[0], py = point[1], pz = point[2];
  double weight = 0, p = 0, rho = 0, v0 = 0, v1 = 0, v2 = 0;
  if (!periodic && finv) {
    // The common case as a SIMD loop (no minimum image, per-step 1/rho at hand).
#pragma omp simd reduction(+ : weight, p, rho, v0, v1, v2)
    for (size_t q = 0; q < count; ++q) {
      const std::uint32_t j = idx[q];
      const double d0 = px - fx[3 * j], d1 = py - fx[3 * j + 1], d2 = pz - fx[3 * j + 2];
      const double w = fm[j] * finv[j] * kernel.w(std::sqrt(d0 * d0 + d1 * d1 + d2 * d2));
      weight += w;
      p += fp[j] * w;
      rho += frho[j] * w;
      v0 += fv[3 * j] * w;
      v1 += fv[3 * j + 1] * w;
      v2 += fv[3 * j + 2] * w;
    }
    s.weight = weight;
    s.p = p;
    s.rho = rho;
    s.v = Vec3(v0, v1, v2);
  } else {
    for (size_t q = 0; q < count; ++q) {
      const std::uint32_t j = idx[q];
      Vec3 d = point - fluid.x[j];
      if (periodic) wrap_grid.wrap_displacement(d);
      const double volume = fluid.inv_rho ? fluid.m[j] * fluid.inv_rho[j] : fluid.m[j] / fluid.rho[j];
      const double w = volume * kernel.w(d.norm());
      s.weight += w;
      s.p += fluid.p[j] * w;
      s.rho += fluid.rho[j] * w;
      s.v += fluid.v[j] * w;
    }
  }
  return s;
}

inline ShepardSample normalised(ShepardSample s) {
  if (s.weight > 0) {
    s.p /= s.weight;
    s.rho /= s.weight;
    s.v /= s.weight;
  }
  return s;
}

template <class Kernel>
ShepardSample shepard_sample(const Kernel& kernel, const Vec3& point, const SphSource& fluid, const CellGrid& wrap_grid,
                             std::vector<std::uint32_t>* scratch = nullptr, int cell = -1) {
  return normalised(shepard_sums(kernel, point, fluid, wrap_grid, scratch, cell));
}

/// Several ranks: the unnormalised sums of the ghosts whose neighbourhood spans ranks:
/// `slot[a]` >= 0 places ghost a's sums at sums[kShepardWidth * slot[a]] (weight, p, rho, v);
/// -1 = finished here. `unread[a]`: neither this rank's fluid reads ghost a nor does its
/// fluid add to a's sum: set dry without one.
constexpr size_t kShepardWidth = 6;
struct DeferredGhosts {
  static constexpr std::uint32_t kNotHeld = ~std::uint32_t(0);
  std::vector<std::uint8_t> unread;
  std::vector<std::int32_t> slot;
  std::vector<std::uint32_t> ghosts;  ///< the ghost of each slot (kNotHeld: another rank's only)
  std::vector<double> sums;
  bool empty() const { return ghosts.empty(); }
};

inline void put_sums(const ShepardSample& s, double* out) {
  out[0] = s.weight;
  out[1] = s.p;
  out[2] = s.rho;
  out[3] = s.v[0];
  out[4] = s.v[1];
  out[5] = s.v[2];
}
inline ShepardSample get_sums(const double* in) {
  ShepardSample s;
  s.weight = in[0];
  s.p = in[1];
  s.rho = in[2];
  s.v = Vec3(in[3], in[4], in[5]);
  return s;
}

/// Whether a fluid particle lies within the kernel's support of `point` (stops at the first).
/// `cell` as for shepard_sample.
template <class Kernel>
bool fluid_within_support(const Kernel& kernel, const Vec3& point, const SphSource& fluid, const CellGrid& wrap_grid,
                          int cell = -1) {
  if (fluid.empty()) return false;
  const double support2 = kernel.support() * kernel.support();
  const std::uint32_t* order = fluid.grid->order().data();
  bool found = false;
  const int c = cell >= 0 ? cell : fluid.grid->cell_of(point);
  if (!fluid.grid->stencil_may_hold_particles_at(c)) return false;
  fluid.grid->for_each_stencil_range_at(c, [&](std::uint32_t b, std::uint32_t e) {
    for (std::uint32_t k = b; k < e && !found; ++k) {
      Vec3 d = point - fluid.x[order[k]];
      wrap_grid.wrap_displacement(d);
      found = d.squaredNorm() < support2;
    }
  });
  return found;
}

/// The cells of each ghost's detecting point and of the ghost itself in the grid that its
/// Shepard sums search. Both points and the grid's geometry are fixed for the run, so they are
/// looked up once (the lookup, three floors and clamps a point, was 4 % of a 2D fill's time).
struct GhostCells {
  std::vector<std::int32_t> detecting_point, ghost;
  void assign(const CellGrid& grid, const GhostParticles& g) {
    detecting_point.resize(g.size());
    ghost.resize(g.size());
    for (size_t a = 0; a < g.size(); ++a) {
      detecting_point[a] = grid.cell_of(g.detecting_point[a]);
      ghost[a] = grid.cell_of(g.x[a]);
    }
  }
  size_t memory_bytes() const { return (detecting_point.capacity() + ghost.capacity()) * sizeof(std::int32_t); }
};

/// A dry ghost: no fluid near its detecting point, or too little weight there.
inline void set_ghost_dry(GhostParticles& g, size_t a, const TaitEos& eos) {
  g.active[a] = 0;
  g.rho[a] = eos.rho0;
  g.p[a] = 0.0;
  g.v[a] = Vec3::Zero();
  g.m[a] = eos.rho0 * g.volume;
}

/// Ghost a's values from the normalised Shepard sample at its detecting point.
inline void assign_ghost(GhostParticles& g, size_t a, const ShepardSample& sample, const TaitEos& eos,
                         const GhostUpdateParameters& gp) {
  if (sample.weight < gp.min_weight) {
    set_ghost_dry(g, a, eos);
    return;
  }
  g.active[a] = 1;
  const Vec3& xa = g.detecting_point[a];
  g.v[a] = mirror_ghost_velocity(sample.v, g.normal[a], gp.wall);
  if (gp.pressure == GhostPressure::Hydrostatic) {
    // A wall pushes and never pulls: a tensile pressure copied into the ghosts would draw
    // fluid into the mold (the high-speed fill's jet then crushed particles against the bar).
    g.p[a] = std::max(0.0, sample.p + sample.rho * gp.gravity.dot(g.x[a] - xa));
    g.rho[a] = eos.density(g.p[a]);
  } else {
    g.p[a] = sample.p;
    g.rho[a] = sample.rho;
  }
  g.m[a] = g.rho[a] * g.volume;
}

/// Shepard values at the detecting points of ghosts [begin, end) from `fluid`.
/// A ghost takes part in the fluid's sums only where a fluid particle lies within its support,
/// so one with none there is set dry without its Shepard sum (gp.skip_unseen): the sum cannot
/// reach any fluid particle. That skips most of the deepest ghost layer (depth 2.5 dx, seen
/// only by fluid within 0.1 dx of the wall), whose detecting points, deep in the fluid, cost
/// the most.
/// `deferred` (several ranks): the ghosts with a slot get this rank's unnormalised sums in
/// deferred->sums (zero where it has no fluid near) and are finished by finish_deferred_ghosts
/// once the ranks' sums are added.
template <class Kernel>
void update_ghosts(const Kernel& kernel, GhostParticles& g, size_t begin, size_t end, const SphSource& fluid,
                   const CellGrid& wrap_grid, const TaitEos& eos, const GhostUpdateParameters& gp,
                   std::vector<std::uint32_t>* work = nullptr, const GhostCells* cells = nullptr,
                   DeferredGhosts* deferred = nullptr) {
  if (deferred) std::fill(deferred->sums.begin(), deferred->sums.end(), 0.0);
  auto slot_of = [&](size_t a) { return deferred ? deferred->slot[a] : -1; };
  // 1. No fluid near A' (one lookup; most ghosts early in a fill): dry. The others are listed,
  // so that the Shepard sums, which are all the cost, are shared out evenly: the wet ghosts sit
  // together in the ghosts' cell order, and chunks of the whole range gave one thread most of them.
  // The scan runs in parallel, each thread over its contiguous part, and the parts are joined
  // in order: the list is the serial scan's (as a serial pass it was a third of the phase's
  // time on two threads in 3D, docs/performance.md).
  std::vector<std::uint32_t> local;
  std::vector<std::uint32_t>& near = work ? *work : local;
  near.clear();
  // A cell list that does not match the ghosts (another grid, other ghosts) is not used.
  if (cells && cells->detecting_point.size() != g.size()) cells = nullptr;
  auto scan = [&](size_t from, size_t to, std::vector<std::uint32_t>& out) {
    for (size_t a = from; a < to; ++a) {
      const int c = cells ? cells->detecting_point[a] : fluid.grid->cell_of(g.detecting_point[a]);
      if (deferred && deferred->unread[a]) set_ghost_dry(g, a, eos);
      else if (fluid.grid->stencil_may_hold_particles_at(c)) out.push_back(static_cast<std::uint32_t>(a));
      else if (slot_of(a) < 0) set_ghost_dry(g, a, eos);
    }
  };
  constexpr size_t kParallelScan = 16384;
  if (end - begin < kParallelScan || omp_get_max_threads() == 1) {
    scan(begin, end, near);
  } else {
    std::vector<std::vector<std::uint32_t>*> parts(static_cast<size_t>(omp_get_max_threads()), nullptr);
    size_t team = 1;
#pragma omp parallel
    {
      thread_local std::vector<std::uint32_t> part;  // kept from step to step
      part.clear();
      const size_t t = static_cast<size_t>(omp_get_thread_num()), n = static_cast<size_t>(omp_get_num_threads());
      scan(begin + (end - begin) * t / n, begin + (end - begin) * (t + 1) / n, part);
      parts[t] = &part;
#pragma omp single
      team = n;
    }
    for (size_t t = 0; t < team; ++t) near.insert(near.end(), parts[t]->begin(), parts[t]->end());
  }
  // 2. Shepard sums for the listed ghosts, in small dynamic chunks.
  const size_t n_near = near.size();
#pragma omp parallel if (n_near > 64)
  {
  std::vector<std::uint32_t> within;  // per thread: shepard_sample's scratch
  within.reserve(256);
#pragma omp for schedule(dynamic, 16)
  for (size_t q = 0; q < n_near; ++q) {
    const size_t a = near[q];
    const int cell = cells ? cells->detecting_point[a] : -1;
    if (const int slot = slot_of(a); slot >= 0) {
      // Another rank's fluid may see this ghost where this rank's does not: no shortcut.
      put_sums(shepard_sums(kernel, g.detecting_point[a], fluid, wrap_grid, &within, cell),
               &deferred->sums[kShepardWidth * size_t(slot)]);
      continue;
    }
    // None within the ghost's own support: the same as a zero weight for every sum that reads it.
    const bool seen = !gp.skip_unseen || fluid_within_support(kernel, g.x[a], fluid, wrap_grid, cells ? cells->ghost[a] : -1);
    const ShepardSample sample =
        seen ? shepard_sample(kernel, g.detecting_point[a], fluid, wrap_grid, &within, cell) : ShepardSample{};
    assign_ghost(g, a, sample, eos, gp);
  }
  }
}

/// The deferred ghosts from the sums of every rank (after RankExchange::sum_in_place).
inline void finish_deferred_ghosts(GhostParticles& g, const DeferredGhosts& deferred, const TaitEos& eos,
                                   const GhostUpdateParameters& gp) {
  for (size_t k = 0; k < deferred.ghosts.size(); ++k)
    if (deferred.ghosts[k] != DeferredGhosts::kNotHeld)
      assign_ghost(g, deferred.ghosts[k], normalised(get_sums(&deferred.sums[kShepardWidth * k])), eos, gp);
}

}  // namespace ladle
