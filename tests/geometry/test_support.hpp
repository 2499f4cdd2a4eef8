// SPDX-License-Identifier: MIT
#pragma once
/// Small molds written by the tests themselves, and a CaseConfig for them.
#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ladle/io/case_config.hpp"

namespace ladle::test {

using Triangle = std::array<Vec3, 3>;

inline std::filesystem::path temp_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("ladle_geometry_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// The 12 triangles of the box [lo, hi], normals outward (or inward when `inverted`).
inline std::vector<Triangle> box_triangles(const Vec3& lo, const Vec3& hi, bool inverted = false) {
  std::vector<Triangle> out;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      int u = (axis + 1) % 3, v = (axis + 2) % 3;  // (u, v, axis) is right-handed
      auto corner = [&](int du, int dv) {
        Vec3 p;
        p[axis] = side ? hi[axis] : lo[axis];
        p[u] = du ? hi[u] : lo[u];
        p[v] = dv ? hi[v] : lo[v];
        return p;
      };
      Vec3 a = corner(0, 0), b = corner(1, 0), c = corner(1, 1), d = corner(0, 1);
      bool flip = (side == 0) != inverted;  // counter-clockwise about +axis on the high side
      if (!flip) {
        out.push_back({a, b, c});
        out.push_back({a, c, d});
      } else {
        out.push_back({a, c, b});
        out.push_back({a, d, c});
      }
    }
  return out;
}

inline void write_ascii_stl(const std::filesystem::path& path, const std::vector<Triangle>& tris) {
  std::ofstream f(path);
  f.precision(17);
  f << "solid test\n";
  for (const auto& t : tris) {
    f << " facet normal 0 0 0\n  outer loop\n";
    for (const auto& p : t) f << "   vertex " << p.x() << " " << p.y() << " " << p.z() << "\n";
    f << "  endloop\n endfacet\n";
  }
  f << "endsolid test\n";
}

/// A case for `mold` (in mm) with spacing dx (mm); 3D unless a slice plane z = slice_z is given.
inline CaseConfig make_case(const std::filesystem::path& mold, Real dx_mm, int dimension = 3, Real slice_z_mm = 0) {
  CaseConfig c;
  c.case_file = "test.toml";
  c.name = "test";
  c.dimension = dimension;
  c.mold_file = mold;
  c.mold_unit_scale = 1e-3;
  c.mold_units = "mm";
  c.dx = dx_mm * 1e-3;
  c.h_ratio = 1.3;
  c.output_dir = mold.parent_path() / "out";
  if (dimension == 2) c.slice = SlicePlane{2, slice_z_mm * 1e-3};
  return c;
}

}  // namespace ladle::test
