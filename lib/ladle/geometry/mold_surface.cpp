// SPDX-License-Identifier: MIT
/// ladle-mesh steps 2-4 with CGAL: check and repair the mold surface (closed, manifold,
/// degenerate faces, self-intersections, outward orientation), slice it for 2D runs
/// (Polygon_mesh_slicer) and answer 3D point queries (AABB tree, Side_of_triangle_mesh).
// Boost.Graph inside Polygon_mesh_slicer trips GCC 12's -Wmaybe-uninitialized after inlining
// (a false positive in a system header that the usual system-header silence does not reach).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <algorithm>
#include <map>
#include <numeric>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_slicer.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include "ladle/core/error.hpp"
#include "ladle/geometry/mold_surface.hpp"

namespace ladle::geometry {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
using SideOf = CGAL::Side_of_triangle_mesh<Mesh, Kernel, CGAL::Default, Tree>;

Point to_point(const Vec3& v) { return Point(v.x(), v.y(), v.z()); }
Vec3 to_vec(const Point& p) { return Vec3(p.x(), p.y(), p.z()); }

Mesh to_mesh(const TriangleSurface& s) {
  Mesh m;
  std::vector<Mesh::Vertex_index> vs;
  vs.reserve(s.vertices.size());
  for (const Vec3& v : s.vertices) vs.push_back(m.add_vertex(to_point(v)));
  for (const auto& t : s.triangles) m.add_face(vs[t[0]], vs[t[1]], vs[t[2]]);
  return m;
}

TriangleSurface from_mesh(Mesh m) {
  m.collect_garbage();
  TriangleSurface s;
  for (auto v : m.vertices()) s.vertices.push_back(to_vec(m.point(v)));
  for (auto f : m.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m)) t[std::min(k++, 2)] = int(v.idx());
    s.triangles.push_back(t);
  }
  return s;
}

int find_root(std::vector<int>& parent, int v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

}  // namespace

void check_and_repair(TriangleSurface& s, const std::string& file, const MoldUnits& units, nlohmann::json& steps,
                      std::vector<std::string>& warnings, std::FILE* log) {
  auto record = [&](const std::string& step, const std::string& outcome, const std::string& detail) {
    steps.push_back({{"step", step}, {"outcome", outcome}, {"detail", detail}});
    if (log) std::fprintf(log, "  %-18s %-8s %s\n", step.c_str(), outcome.c_str(), detail.c_str());
  };
  auto warn = [&](const std::string& w) { warnings.push_back(w); };

  // Faces whose corners welded onto each other have no area and no edges worth keeping.
  size_t before = s.triangles.size();
  std::erase_if(s.triangles, [](const auto& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; });
  size_t collapsed = before - s.triangles.size();
  if (s.triangles.size() < 4) {
    // Nothing can enclose a volume (a stray coordinate far away makes the weld tolerance,
    // relative to the mold's size, swallow the real mold: found by fuzzing).
    std::string msg = "mold encloses no volume: " + std::to_string(s.triangles.size()) + " of " +
                      std::to_string(before) + " triangles keep a nonzero area after welding coincident corners";
    record("degenerate", "refused", msg);
    throw InputError(file, "", msg);
  }

  // Closed and manifold, decided on the welded soup: every undirected edge in exactly 2 faces.
  std::map<std::pair<int, int>, int> edge_faces, directed_uses;
  for (const auto& t : s.triangles)
    for (int k = 0; k < 3; ++k) {
      int a = t[k], b = t[(k + 1) % 3];
      ++edge_faces[{std::min(a, b), std::max(a, b)}];
      ++directed_uses[{a, b}];
    }
  std::vector<std::pair<int, int>> border, non_manifold;
  for (const auto& [e, n] : edge_faces) {
    if (n == 1) border.push_back(e);
    if (n > 2) non_manifold.push_back(e);
  }
  if (!non_manifold.empty()) {
    Vec3 at = 0.5 * (s.vertices[non_manifold[0].first] + s.vertices[non_manifold[0].second]);
    std::string msg = "mold has " + std::to_string(non_manifold.size()) +
                      " non-manifold edges (shared by more than two triangles), the first near " + units.where(at);
    record("manifold", "refused", msg);
    throw InputError(file, "", msg);
  }
  record("manifold", "ok", "every edge is shared by at most two triangles");
  if (!border.empty()) {
    // One hole = one connected loop of border edges; the largest is the longest border.
    std::vector<int> parent(s.vertices.size());
    std::iota(parent.begin(), parent.end(), 0);
    for (auto [a, b] : border) parent[find_root(parent, a)] = find_root(parent, b);
    std::map<int, std::pair<Vec3, Real>> loops;  // root -> (sum of edge midpoints * length, length)
    for (auto [a, b] : border) {
      Real len = (s.vertices[a] - s.vertices[b]).norm();
      auto& [sum, total] = loops.try_emplace(find_root(parent, a), Vec3::Zero(), 0.0).first->second;
      sum += 0.5 * (s.vertices[a] + s.vertices[b]) * len;
      total += len;
    }
    auto largest = std::max_element(loops.begin(), loops.end(),
                                    [](const auto& x, const auto& y) { return x.second.second < y.second.second; });
    Vec3 at = largest->second.first / std::max(largest->second.second, 1e-300);
    std::string msg = "mold is not closed: it has " + std::to_string(loops.size()) +
                      (loops.size() == 1 ? " hole" : " holes") + ", the largest near " + units.where(at) + " (" +
                      std::to_string(border.size()) + " border edges)";
    record("closed", "refused", msg);
    throw InputError(file, "", msg);
  }
  record("closed", "ok", "no border edges");

  std::vector<Point> points;
  for (const Vec3& v : s.vertices) points.push_back(to_point(v));
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& t : s.triangles) polygons.push_back({size_t(t[0]), size_t(t[1]), size_t(t[2])});
  bool consistent = std::all_of(directed_uses.begin(), directed_uses.end(), [](const auto& e) { return e.second == 1; });
  if (!consistent) {
    PMP::orient_polygon_soup(points, polygons);
    record("consistent", "repaired", "neighbouring faces disagreed on orientation; made consistent");
    warn("inconsistent face orientation repaired");
  } else {
    record("consistent", "ok", "neighbouring faces agree on orientation");
  }
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);

  // Degenerate faces break the self-intersection predicates' preconditions: remove them first.
  // CGAL repairs a cap (three collinear corners) by flipping an edge, which keeps the face
  // count: count the degenerate faces before the repair rather than the faces it removes.
  size_t faces_before = mesh.number_of_faces();
  size_t degenerate = 0;
  for (auto f : mesh.faces())
    if (PMP::is_degenerate_triangle_face(f, mesh)) ++degenerate;
  if (degenerate > 0) PMP::remove_degenerate_faces(mesh);
  mesh.collect_garbage();
  size_t removed = collapsed + std::max(degenerate, faces_before - mesh.number_of_faces());
  if (removed > 0) {
    const std::string what = std::to_string(removed) + (removed == 1 ? " degenerate (zero-area) face" : " degenerate (zero-area) faces");
    record("degenerate", "repaired", what + " removed or flipped away");
    warn(what + " repaired");
  } else {
    record("degenerate", "ok", "no zero-area faces");
  }
  if (!CGAL::is_closed(mesh)) {
    std::string msg = "mold is not closed after removing degenerate faces";
    record("closed", "refused", msg);
    throw InputError(file, "", msg);
  }

  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> crossing;
  PMP::self_intersections(faces(mesh), mesh, std::back_inserter(crossing));
  if (!crossing.empty()) {
    Vec3 at = Vec3::Zero();
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(crossing[0].first), mesh)) at += to_vec(mesh.point(v)) / 3.0;
    std::string msg = "mold surface intersects itself (" + std::to_string(crossing.size()) +
                      " pairs of triangles), the first near " + units.where(at);
    record("self_intersection", "refused", msg);
    throw InputError(file, "", msg);
  }
  record("self_intersection", "ok", "no two triangles cross");

  if (!PMP::is_outward_oriented(mesh)) {
    PMP::reverse_face_orientations(mesh);
    record("orientation", "repaired", "normals pointed into the cavity; all faces reversed");
    warn("inverted orientation repaired");
  } else {
    record("orientation", "ok", "normals point out of the cavity");
  }
  // Nested shells (an obstacle inside the cavity) must face the other way from the outer one.
  Mesh nested = mesh;
  PMP::orient_to_bound_a_volume(nested);
  size_t flipped = 0;
  for (auto f : mesh.faces()) {
    auto h0 = mesh.halfedge(f);
    auto a = mesh.source(h0), b = mesh.target(h0);
    auto hn = nested.halfedge(a, b);  // same vertex indices in the copy
    if (hn == Mesh::null_halfedge() || nested.is_border(hn) || nested.face(hn) != f) ++flipped;
  }
  if (flipped > 0) {
    mesh = std::move(nested);
    record("shell_nesting", "repaired", std::to_string(flipped) + " faces of nested shells reoriented");
    warn("orientation of " + std::to_string(flipped) + " faces in nested shells repaired");
  } else {
    record("shell_nesting", "ok", "every shell bounds the cavity from the right side");
  }
  s = from_mesh(std::move(mesh));
}

Real enclosed_volume(const TriangleSurface& s) {
  // Divergence theorem on the oriented triangles (exact for any closed surface, nested shells too).
  Real v = 0;
  for (const auto& t : s.triangles) v += s.vertices[t[0]].dot(s.vertices[t[1]].cross(s.vertices[t[2]])) / 6.0;
  return v;
}

Real surface_area(const TriangleSurface& s) {
  Real a = 0;
  for (const auto& t : s.triangles)
    a += 0.5 * (s.vertices[t[1]] - s.vertices[t[0]]).cross(s.vertices[t[2]] - s.vertices[t[0]]).norm();
  return a;
}

std::vector<std::vector<Vec3>> slice_outlines(const TriangleSurface& s, const SlicePlane& plane, const std::string& file,
                                              const MoldUnits& units) {
  Mesh mesh = to_mesh(s);
  CGAL::Polygon_mesh_slicer<Mesh, Kernel> slicer(mesh);
  std::vector<std::vector<Point>> polylines;
  Real n[3] = {0, 0, 0};
  n[plane.normal_axis] = 1;
  slicer(Kernel::Plane_3(n[0], n[1], n[2], -plane.offset), std::back_inserter(polylines));
  const char* axis = plane.normal_axis == 0 ? "x" : plane.normal_axis == 1 ? "y" : "z";
  char where[96];
  std::snprintf(where, sizeof where, "slice %s = %.6g %s", axis, plane.offset / units.metres_per_unit, units.name.c_str());
  if (polylines.empty()) throw InputError(file, where, "the slice plane does not cut the mold");
  std::vector<std::vector<Vec3>> outlines;
  for (const auto& pl : polylines) {
    if (pl.size() < 4 || pl.front() != pl.back())
      throw InputError(file, where, "the cut gives an open outline near " + units.where(to_vec(pl.front())) +
                                        " (the plane touches a face or an edge; move it slightly)");
    std::vector<Vec3> o;
    for (size_t k = 0; k + 1 < pl.size(); ++k) o.push_back(to_vec(pl[k]));
    outlines.push_back(std::move(o));
  }
  return outlines;
}

namespace {

class TriangleQuery final : public SurfaceQuery {
 public:
  explicit TriangleQuery(const TriangleSurface& s) : mesh_(to_mesh(s)), tree_(faces(mesh_).first, faces(mesh_).second, mesh_), side_(tree_) {
    tree_.build();
    tree_.accelerate_distance_queries();
  }
  bool inside(const Vec3& p) const override { return side_(to_point(p)) == CGAL::ON_BOUNDED_SIDE; }
  Vec3 closest_point(const Vec3& p) const override { return to_vec(tree_.closest_point(to_point(p))); }
  Vec3 closest_point(const Vec3& p, const Vec3& hint) const override {
    return to_vec(tree_.closest_point(to_point(p), to_point(hint)));
  }

  /// Crossing number along the row: one segment from outside the surface's box through the
  /// row, its crossings sorted, and each point inside when an odd number lie before it. A row
  /// that grazes an edge or a vertex (two crossings at one place), runs in a face's plane, or
  /// passes through the surface at a point falls back to the point-by-point test, which is
  /// exact there.
  void inside_row(const Vec3& start, Real step, int n, unsigned char* out) const override {
    if (n <= 0) return;
    const auto box = tree_.bbox();
    const Real end_x = start.x() + (n - 1) * step;
    const Real from_x = std::min(start.x(), box.xmin()) - step;
    const Real to_x = std::max(end_x, box.xmax()) + step;
    std::vector<Real> crossings;
    bool degenerate = false;
    if (start.y() >= box.ymin() && start.y() <= box.ymax() && start.z() >= box.zmin() && start.z() <= box.zmax()) {
      const Kernel::Segment_3 ray(Point(from_x, start.y(), start.z()), Point(to_x, start.y(), start.z()));
      std::vector<Tree::Intersection_and_primitive_id<Kernel::Segment_3>::Type> hits;
      tree_.all_intersections(ray, std::back_inserter(hits));
      for (const auto& hit : hits) {
        if (const Point* q = boost::get<Point>(&hit.first)) crossings.push_back(q->x());
        else degenerate = true;  // the row lies in a face's plane
      }
    }
    std::sort(crossings.begin(), crossings.end());
    const Real tolerance = 1e-7 * step;
    for (size_t k = 1; k < crossings.size() && !degenerate; ++k) degenerate = crossings[k] - crossings[k - 1] <= tolerance;
    size_t before = 0;
    for (int k = 0; k < n && !degenerate; ++k) {
      const Real x = start.x() + k * step;
      while (before < crossings.size() && crossings[before] < x - tolerance) ++before;
      if (before < crossings.size() && crossings[before] <= x + tolerance) degenerate = true;  // on the surface
      out[k] = before % 2 == 1 ? 1 : 0;
    }
    if (degenerate) SurfaceQuery::inside_row(start, step, n, out);
  }

 private:
  Mesh mesh_;
  Tree tree_;
  SideOf side_;
};

}  // namespace

std::unique_ptr<SurfaceQuery> make_triangle_query(const TriangleSurface& surface) {
  return std::make_unique<TriangleQuery>(surface);
}

}  // namespace ladle::geometry
