// SPDX-License-Identifier: MIT
#pragma once
/// Internal to ladle_geometry: the mold surface as plain arrays, and the steps that turn a CAD
/// file into the closed, outward-oriented surface that bounds the cavity (ladle-mesh steps 1-4).
/// The CGAL and assimp types live in the .cpp files only.
#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>  // cross products
#include <nlohmann/json.hpp>

#include "ladle/core/types.hpp"
#include "ladle/io/case_config.hpp"

namespace ladle::geometry {

/// A welded triangle surface in metres. After check_and_repair: closed, manifold, free of
/// self-intersections, every face's normal pointing out of the cavity (into the mold).
struct TriangleSurface {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// How to say a position to the user: in the mold file's own units.
struct MoldUnits {
  Real metres_per_unit = 1e-3;
  std::string name = "mm";
  std::string where(const Vec3& p_metres) const;  ///< "(x, y, z) mm"
};

/// Reads STL (ASCII or binary, whatever the header says) or OBJ, or anything assimp reads,
/// scales by `metres_per_unit` and welds coincident vertices. InputError names file and place.
TriangleSurface import_mold(const std::filesystem::path& file, Real metres_per_unit);
/// The same from the file's bytes; `ext` is the lower-case extension (".stl", ".obj"), `file`
/// names the input in messages (the fuzz target of tests/fuzz calls this).
TriangleSurface import_mold_bytes(const std::string& bytes, const std::string& ext, const std::string& file,
                                  Real metres_per_unit);

/// Checks and repairs, each recorded in `steps` as {"step", "outcome", "detail"}:
/// closed, manifold, degenerate faces, self-intersections, outward orientation.
/// Refusals throw InputError naming `file`.
void check_and_repair(TriangleSurface& surface, const std::string& file, const MoldUnits& units,
                      nlohmann::json& steps, std::vector<std::string>& warnings, std::FILE* log);

/// Enclosed volume (m3) and area (m2) of a checked surface.
Real enclosed_volume(const TriangleSurface& surface);
Real surface_area(const TriangleSurface& surface);

/// Cuts the surface with the slice plane: closed outlines in 3D coordinates (each listed once,
/// first point not repeated). InputError when the plane misses the mold or an outline is open.
std::vector<std::vector<Vec3>> slice_outlines(const TriangleSurface& surface, const SlicePlane& plane,
                                              const std::string& file, const MoldUnits& units);

/// Point queries on the cavity boundary, shared by the 2D (polylines) and 3D (triangles) code,
/// so the lattice, ghost and mask code is written once. Thread-safe after construction.
class SurfaceQuery {
 public:
  virtual ~SurfaceQuery() = default;
  /// True when p lies strictly in the cavity (the fluid side).
  virtual bool inside(const Vec3& p) const = 0;
  /// The nearest point of the boundary to p.
  virtual Vec3 closest_point(const Vec3& p) const = 0;
  /// The same, with a point of the boundary near the answer (a neighbour's closest point) to
  /// start the search from; the answer does not depend on it, the time does.
  virtual Vec3 closest_point(const Vec3& p, const Vec3& /*hint*/) const { return closest_point(p); }
  /// inside() of the n points start + k step x (k = 0 .. n-1) on one line along +x, into
  /// `out` (0 or 1). The 3D query answers a row with one ray instead of n.
  virtual void inside_row(const Vec3& start, Real step, int n, unsigned char* out) const {
    for (int k = 0; k < n; ++k) out[k] = inside(start + Vec3(k * step, 0, 0)) ? 1 : 0;
  }
};

/// 3D: CGAL AABB tree for the closest point, Side_of_triangle_mesh for inside.
std::unique_ptr<SurfaceQuery> make_triangle_query(const TriangleSurface& surface);

/// A 2D boundary segment in run coordinates (z = 0) with its unit normal into the cavity.
struct Segment2 {
  Vec3 a, b;
  Vec3 inward = Vec3::Zero();
};

/// 2D: closed outlines in run coordinates; crossing number for inside, a uniform bucket grid
/// of segments for the closest point. `cell` is the bucket size (about dx).
std::unique_ptr<SurfaceQuery> make_polyline_query(const std::vector<std::vector<Vec3>>& outlines, Real cell);

}  // namespace ladle::geometry
