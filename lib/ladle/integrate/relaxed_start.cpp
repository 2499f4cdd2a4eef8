// SPDX-License-Identifier: MIT
#include "ladle/integrate/relaxed_start.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "ladle/kernels/cubic_spline.hpp"
#include "ladle/kernels/wendland_c2.hpp"
#include "ladle/neighbors/cell_grid.hpp"
#include "ladle/physics/particle_shifting.hpp"

namespace ladle {
namespace {

constexpr double kShiftD = 0.2;        ///< D / h^2 of the shift (stable well below 0.5 here)
constexpr double kMaxStep = 0.1;       ///< largest shift of one sweep, in dx
constexpr double kMaxDisplacement = 0.5;  ///< from the lattice site, in dx
constexpr double kJitter = 0.2;        ///< the start's offset per axis, at most, in dx
constexpr int kMaxSweeps = 300;
constexpr double kConverged = 1e-4;    ///< stop when no particle moves more than this (in dx)

/// Integer coordinates of a lattice site, packed (21 bits an axis, offset so that they are >= 0).
std::uint64_t site_key(const std::array<long, 3>& c) {
  constexpr long kOffset = 1L << 20;
  return (std::uint64_t(c[0] + kOffset) << 42) | (std::uint64_t(c[1] + kOffset) << 21) | std::uint64_t(c[2] + kOffset);
}

/// A uniform number in [-1, 1] from a site and an axis (splitmix64: the same on every machine).
double hashed_unit(std::uint64_t key, int axis) {
  std::uint64_t z = key * 3 + std::uint64_t(axis) + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return double(z >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

struct Lattice {
  Vec3 origin;
  double dx;
  int dimension;
  std::array<long, 3> coords(const Vec3& x) const {
    std::array<long, 3> c{0, 0, 0};
    for (int a = 0; a < dimension; ++a) c[size_t(a)] = std::lround((x[a] - origin[a]) / dx);
    return c;
  }
  Vec3 position(const std::array<long, 3>& c) const {
    Vec3 x = origin;
    for (int a = 0; a < dimension; ++a) x[a] += double(c[size_t(a)]) * dx;
    return x;
  }
  bool on_site(const Vec3& x) const { return (x - position(coords(x))).norm() < 1e-3 * dx; }
};

/// The fixed points of the sums: the ghosts, and the empty lattice sites within the support
/// of a fluid particle that are neither fluid nor ghost (the cavity beyond a free surface).
std::vector<Vec3> fixed_points(const Domain& dm, const Lattice& lattice, double support) {
  std::unordered_set<std::uint64_t> taken;
  for (const Vec3& x : dm.fluid.x) taken.insert(site_key(lattice.coords(x)));
  for (const Vec3& x : dm.ghosts.x)
    if (lattice.on_site(x)) taken.insert(site_key(lattice.coords(x)));
  std::vector<Vec3> fixed = dm.ghosts.x;
  const long reach = long(std::ceil(support / lattice.dx));
  const long kz = lattice.dimension == 3 ? reach : 0;
  for (const Vec3& x : dm.fluid.x) {
    const auto c = lattice.coords(x);
    for (long k = -kz; k <= kz; ++k)
      for (long j = -reach; j <= reach; ++j)
        for (long i = -reach; i <= reach; ++i) {
          const std::array<long, 3> s{c[0] + i, c[1] + j, c[2] + k};
          if (double(i * i + j * j + k * k) * lattice.dx * lattice.dx >= support * support) continue;
          if (taken.insert(site_key(s)).second) fixed.push_back(lattice.position(s));
        }
  }
  return fixed;
}

template <class Kernel>
RelaxedStart relax(Domain& dm, const WallGuard& guard, const Kernel& kernel) {
  const SolverSettings& s = dm.settings;
  RelaxedStart report;
  const Lattice lattice{dm.fluid.x.front(), s.dx, s.dimension};
  const std::vector<Vec3> fixed = fixed_points(dm, lattice, kernel.support());
  const double top = dm.fluid_top();
  std::vector<Vec3>& x = dm.fluid.x;
  const size_t n = x.size();
  std::vector<Vec3> site = x;
  const double min_inside = s.lj_r0;
  for (size_t i = 0; i < n; ++i) {
    const std::uint64_t key = site_key(lattice.coords(site[i]));
    Vec3 to = x[i];
    for (int a = 0; a < s.dimension; ++a) to[a] += kJitter * s.dx * hashed_unit(key, a);
    if (guard.signed_distance(to) >= min_inside) x[i] = to;
  }
  Vec3 lo = dm.lo, hi = dm.hi;
  CellGrid fluid_grid, fixed_grid;
  fluid_grid.configure(lo, hi, kernel.support(), s.dimension);
  fixed_grid.configure(lo, hi, kernel.support(), s.dimension);
  fixed_grid.build(fixed);
  const double volume = dm.particle_volume(), d = kShiftD * s.h * s.h;
  std::vector<Vec3> shift(n);
  std::vector<double> residual(n);
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    fluid_grid.build(x);
#pragma omp parallel for schedule(static)
    for (size_t i = 0; i < n; ++i) {
      // grad C over the fluid (but i) and the fixed points (physics/particle_shifting.hpp).
      const ShiftSource sources[2] = {{&fluid_grid, x.data(), nullptr, volume, fluid_grid.order().data()},
                                      {&fixed_grid, fixed.data(), nullptr, volume, fixed_grid.order().data()}};
      Vec3 g;
      Real divergence;
      colour_gradient(kernel, x[i], i, sources, g, divergence);
      residual[i] = g.norm() * s.h;
      Vec3 dr = -d * g;
      if (dr.norm() > kMaxStep * s.dx) dr *= kMaxStep * s.dx / dr.norm();
      Vec3 to = x[i] + dr;
      const Vec3 from_site = to - site[i];
      if (from_site.norm() > kMaxDisplacement * s.dx) to = site[i] + from_site * (kMaxDisplacement * s.dx / from_site.norm());
      shift[i] = guard.signed_distance(to) >= min_inside ? Vec3(to - x[i]) : Vec3::Zero();
    }
    const double r = *std::max_element(residual.begin(), residual.end());
    if (sweep == 0) report.residual_jittered = r;
    report.residual = r;
    double largest = 0;
    for (size_t i = 0; i < n; ++i) {
      x[i] += shift[i];
      largest = std::max(largest, shift[i].norm());
    }
    report.sweeps = sweep + 1;
    if (largest < kConverged * s.dx) break;
  }
  double moved = 0;
  for (size_t i = 0; i < n; ++i) moved += (x[i] - site[i]).norm();
  report.mean_displacement = moved / double(n) / s.dx;
  report.particles = n;
  report.fixed = fixed.size();
  dm.set_fluid_hydrostatic(top);
  return report;
}

}  // namespace

RelaxedStart relax_fluid_blocks(Domain& dm, const WallGuard& guard) {
  const auto t0 = std::chrono::steady_clock::now();
  const SolverSettings& s = dm.settings;
  if (dm.fluid.size() == 0 || s.periodic_axis >= 0 || s.initial_packing != InitialPacking::Relaxed) return {};
  RelaxedStart report = s.kernel == KernelChoice::WendlandC2 ? relax(dm, guard, WendlandC2(s.h, s.dimension))
                                                             : relax(dm, guard, CubicSpline(s.h, s.dimension));
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace ladle
