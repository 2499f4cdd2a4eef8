// SPDX-License-Identifier: MIT
#pragma once
/// Test support: the composite-boundary particles of an axis-aligned box cavity, built
/// directly (no CAD), as an independent reference for the solver's validation tests.
/// Ghost detecting points follow Fig. 2 of the seed paper for a box: mirror across the
/// nearest face, point symmetry through the nearest edge or corner.
#include <algorithm>
#include <cmath>

#include "ladle/io/point_cloud.hpp"
#include "ladle/particles/particle_kind.hpp"

namespace ladle::test {

struct BoxCase {
  int dimension = 2;
  Vec3 lo = Vec3::Zero(), hi = Vec3(1, 1, 0);  ///< cavity box (z ignored in 2D)
  double dx = 0.01;
  double support = 0.026;                       ///< 2h: ghost layers reach this far
  Vec3 fluid_lo = Vec3::Zero(), fluid_hi = Vec3::Zero();
  int periodic_axis = -1;                       ///< no walls across this axis, lattice spans it
  bool type1_walls = true;
};

/// A 2D tank [0, hi] of spacing dx holding water in [fluid_lo, fluid_hi], with ghost layers
/// for h = 1.3 dx.
inline BoxCase tank_2d(double dx, const Vec3& hi, const Vec3& fluid_lo, const Vec3& fluid_hi) {
  BoxCase box;
  box.dimension = 2;
  box.dx = dx;
  box.hi = hi;
  box.fluid_lo = fluid_lo;
  box.fluid_hi = fluid_hi;
  box.support = 2.6 * dx;
  return box;
}

inline PointCloud make_box_particles(const BoxCase& b) {
  PointCloud c;
  std::vector<double> kind, normal, detect, measure, gate, layer;
  auto add = [&](const Vec3& x, ParticleKind k, const Vec3& n, const Vec3& dp, double meas) {
    c.points.push_back(x);
    kind.push_back(double(k));
    for (int a = 0; a < 3; ++a) {
      normal.push_back(n[a]);
      detect.push_back(dp[a]);
    }
    measure.push_back(meas);
    gate.push_back(-1);
    layer.push_back(-1);
  };
  const int d = b.dimension;
  const double vol = std::pow(b.dx, d);
  int n[3] = {1, 1, 1}, pad[3] = {0, 0, 0};
  for (int a = 0; a < d; ++a) {
    n[a] = int(std::lround((b.hi[a] - b.lo[a]) / b.dx));
    pad[a] = a == b.periodic_axis ? 0 : int(std::ceil(b.support / b.dx)) + 1;
  }
  for (int k = -pad[2]; k < n[2] + pad[2]; ++k)
    for (int j = -pad[1]; j < n[1] + pad[1]; ++j)
      for (int i = -pad[0]; i < n[0] + pad[0]; ++i) {
        int idx[3] = {i, j, k};
        Vec3 x = Vec3::Zero();
        for (int a = 0; a < d; ++a) x[a] = b.lo[a] + (idx[a] + 0.5) * b.dx;
        // Closest point of the box to x (x itself when inside).
        Vec3 cp = x;
        bool inside = true;
        for (int a = 0; a < d; ++a) {
          if (a == b.periodic_axis) continue;
          if (x[a] < b.lo[a]) { cp[a] = b.lo[a]; inside = false; }
          if (x[a] > b.hi[a]) { cp[a] = b.hi[a]; inside = false; }
        }
        if (inside) {
          bool in_fluid = true;
          for (int a = 0; a < d; ++a) in_fluid = in_fluid && x[a] > b.fluid_lo[a] && x[a] < b.fluid_hi[a];
          if (in_fluid) add(x, ParticleKind::Fluid, Vec3::Zero(), x, vol);
          continue;
        }
        const double dist = (x - cp).norm();
        if (dist >= b.support) continue;
        const Vec3 dp = 2.0 * cp - x;
        add(x, ParticleKind::Ghost, (dp - x).normalized(), dp, vol);
      }
  if (b.type1_walls) {
    // Type I on each wall face at dx/2 spacing (2D: along the four sides).
    const double s = 0.5 * b.dx;
    for (int a = 0; a < d; ++a) {
      if (a == b.periodic_axis) continue;
      for (int side = 0; side < 2; ++side) {
        const double pos = side ? b.hi[a] : b.lo[a];
        Vec3 nrm = Vec3::Zero();
        nrm[a] = side ? -1.0 : 1.0;
        int t1 = (a + 1) % d, t2 = d == 3 ? (a + 2) % d : -1;
        int m1 = int(std::lround((b.hi[t1] - b.lo[t1]) / s));
        int m2 = t2 >= 0 ? int(std::lround((b.hi[t2] - b.lo[t2]) / s)) : 1;
        for (int q = 0; q < m2; ++q)
          for (int p = 0; p < m1; ++p) {
            Vec3 x = Vec3::Zero();
            x[a] = pos;
            x[t1] = b.lo[t1] + (p + 0.5) * s;
            if (t2 >= 0) x[t2] = b.lo[t2] + (q + 0.5) * s;
            add(x, ParticleKind::Wall, nrm, x, d == 3 ? s * s : s);
          }
      }
    }
  }
  c.add_field("kind", 1, true).values = kind;
  c.add_field("normal", 3).values = normal;
  c.add_field("detecting_point", 3).values = detect;
  c.add_field("measure", 1).values = measure;
  c.add_field("gate_id", 1, true).values = gate;
  c.add_field("layer", 1, true).values = layer;
  return c;
}

/// Signed-distance image of the box (positive inside) for the solver's leak test.
inline ImageGrid make_box_cavity(const BoxCase& b) {
  ImageGrid g;
  g.spacing = 0.5 * b.dx;
  const double margin = 3 * b.dx + b.support;
  for (int a = 0; a < 3; ++a) {
    if (a >= b.dimension) {
      g.cells[size_t(a)] = 1;
      g.origin[a] = 0;
      continue;
    }
    g.origin[a] = b.lo[a] - margin;
    g.cells[size_t(a)] = int(std::ceil((b.hi[a] - b.lo[a] + 2 * margin) / g.spacing));
  }
  auto& cav = g.add_field("cavity", 1, true);
  auto& sdf = g.add_field("signed_distance", 1);
  cav.values.resize(size_t(g.n_cells()));
  sdf.values.resize(size_t(g.n_cells()));
  for (int k = 0; k < g.cells[2]; ++k)
    for (int j = 0; j < g.cells[1]; ++j)
      for (int i = 0; i < g.cells[0]; ++i) {
        Vec3 x = g.centre(i, j, k);
        double inside_d = 1e300, outside2 = 0;
        for (int a = 0; a < b.dimension; ++a) {
          if (a == b.periodic_axis) continue;
          inside_d = std::min({inside_d, x[a] - b.lo[a], b.hi[a] - x[a]});
          double o = std::max({0.0, b.lo[a] - x[a], x[a] - b.hi[a]});
          outside2 += o * o;
        }
        double s = inside_d > 0 ? inside_d : -std::sqrt(outside2);
        size_t idx = size_t(g.index(i, j, k));
        sdf.values[idx] = s;
        cav.values[idx] = s > 0 ? 1 : 0;
      }
  return g;
}

}  // namespace ladle::test
