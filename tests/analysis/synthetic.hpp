// SPDX-License-Identifier: MIT
#pragma once
/// Synthetic inputs for the analysis tests: masks, wet patterns, lattice particles.
#include <cstdint>
#include <vector>

#include "ladle/analysis/occupancy.hpp"
#include "ladle/io/case_config.hpp"

namespace ladle::test {

/// Sets wet = value on cells [i0, i1] x [j0, j1] (inclusive) of a 2D mask.
inline void paint(const analysis::CavityMask& m, std::vector<std::uint8_t>& wet, int i0, int i1, int j0, int j1,
                  std::uint8_t value) {
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) wet[size_t(m.index(i, j, 0))] = value;
}

/// Particles on a dx lattice filling [lo, hi) of a 2D box, at rest, density rho.
inline analysis::Particles lattice_2d(const Vec3& lo, const Vec3& hi, Real dx, Real rho) {
  analysis::Particles p;
  for (double y = lo.y() + 0.5 * dx; y < hi.y(); y += dx)
    for (double x = lo.x() + 0.5 * dx; x < hi.x(); x += dx) p.add(Vec3(x, y, 0), rho * dx * dx, rho);
  return p;
}

/// A 2D case of a 40 mm x 40 mm box, dx = 1 mm, vent along the top, one gate in the floor.
inline CaseConfig box_case_2d(const std::filesystem::path& output) {
  CaseConfig c;
  c.name = "box";
  c.case_file = "box.toml";
  c.dimension = 2;
  c.output_dir = output;
  c.slice = SlicePlane{2, 0.005};
  c.dx = 1e-3;
  c.h_ratio = 1.3;
  c.density = 1000;
  c.critical_gate_velocity = 0.5;
  Vent v;
  v.name = "top";
  v.min = Vec3(0.0, 0.0395, 0.0);
  v.max = Vec3(0.040, 0.041, 0.010);
  c.vents.push_back(v);
  Gate g;
  g.name = "floor";
  g.centre = Vec3(0.020, 0.0, 0.005);
  g.normal = Vec3(0, 1, 0);
  g.width = 0.010;
  g.length = 0.010;
  g.width_direction = Vec3(1, 0, 0);
  c.gates.push_back(g);
  return c;
}

}  // namespace ladle::test
