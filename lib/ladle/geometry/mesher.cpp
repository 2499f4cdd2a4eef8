// SPDX-License-Identifier: MIT
/// ladle-mesh as a library call (mesher.hpp): import, check and repair, slice in 2D, then the
/// seed paper's particle set: inner-node fluid lattice (section 2.3, "adjoining particles dx/2
/// from the boundary"), Type I and Type II boundary particles (section 2.3, Figs. 1 and 2),
/// inlet layers behind each gate (section 2.4), and the cavity mask for the post-processor.
#include "ladle/geometry/mesher.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "ladle/core/atomic_file.hpp"
#include "ladle/core/error.hpp"
#include "ladle/core/hash.hpp"
#include "ladle/geometry/boundary_sampling.hpp"
#include "ladle/geometry/mold_surface.hpp"
#include "ladle/particles/particle_kind.hpp"

namespace ladle {
namespace {

using namespace geometry;

std::string fnv1a_of_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t h = fnv1a64(nullptr, 0);
  char buf[65536];
  while (in) {
    in.read(buf, sizeof buf);
    h = fnv1a64(buf, static_cast<size_t>(in.gcount()), h);
  }
  char out[24];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

std::string format_length(Real metres, const MoldUnits& units) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g %s", metres / units.metres_per_unit, units.name.c_str());
  return buf;
}

/// Drops collinear interior points so a straight wall is one segment (the slicer splits walls
/// wherever a triangle edge crosses the plane).
std::vector<Vec3> merge_collinear(const std::vector<Vec3>& o) {
  std::vector<Vec3> pts = o;
  bool changed = true;
  while (changed && pts.size() > 3) {
    changed = false;
    for (size_t k = 0; k < pts.size() && pts.size() > 3; ++k) {
      const Vec3& a = pts[(k + pts.size() - 1) % pts.size()];
      const Vec3& b = pts[k];
      const Vec3& c = pts[(k + 1) % pts.size()];
      Vec3 ab = b - a, bc = c - b;
      if (ab.norm() == 0 || (std::abs(ab.cross(bc).z()) <= 1e-9 * ab.norm() * bc.norm() && ab.dot(bc) >= 0)) {
        pts.erase(pts.begin() + long(k));
        changed = true;
        --k;
      }
    }
  }
  return pts;
}

/// A gate patch in run coordinates: a rectangle (two axes) or disc in 3D, a segment in 2D.
struct GatePatch {
  Vec3 centre, normal;
  std::vector<std::pair<Vec3, Real>> axes;  ///< direction, half extent
  Real radius = 0;                          ///< > 0 for a disc (3D circle)
  bool contains(const Vec3& p, Real plane_tolerance, Real edge_margin) const {
    Vec3 d = p - centre;
    if (std::abs(d.dot(normal)) > plane_tolerance) return false;
    if (radius > 0) return (d - d.dot(normal) * normal).norm() < radius - edge_margin;
    for (const auto& [a, half] : axes)
      if (std::abs(d.dot(a)) >= half - edge_margin) return false;
    return true;
  }
};

GatePatch gate_patch(const CaseConfig& config, const Gate& gate, const std::string& place) {
  GatePatch p;
  if (config.dimension == 3) {
    p.centre = gate.centre;
    p.normal = gate.normal;
    if (gate.shape == GateShape::Circle) {
      p.radius = 0.5 * gate.width;
      p.axes = {{gate.width_direction, p.radius}, {gate.normal.cross(gate.width_direction), p.radius}};
    } else {
      p.axes = {{gate.width_direction, 0.5 * gate.width}, {gate.normal.cross(gate.width_direction), 0.5 * gate.length}};
    }
    return p;
  }
  p.centre = config.to_run(gate.centre);
  p.normal = config.to_run(gate.normal, true);
  if (p.normal.norm() < 1e-6)
    throw InputError(config.case_file.string(), place, "normal is perpendicular to the slice plane");
  p.normal.normalize();
  Vec3 t(-p.normal.y(), p.normal.x(), 0.0);
  // The in-plane tangent as a 3D direction: the gate's outline cut by the slice plane.
  Vec3 t3 = config.slice->lift(t) - config.slice->lift(Vec3::Zero());
  Real half = 0.5 * gate.width;
  if (gate.shape == GateShape::Rectangle) {
    Vec3 l = gate.normal.cross(gate.width_direction);
    half = 1e300;
    if (std::abs(t3.dot(gate.width_direction)) > 1e-9) half = std::min(half, 0.5 * gate.width / std::abs(t3.dot(gate.width_direction)));
    if (std::abs(t3.dot(l)) > 1e-9) half = std::min(half, 0.5 * gate.length / std::abs(t3.dot(l)));
  }
  p.axes = {{t, half}};
  return p;
}

/// Physical memory in bytes (sysconf), 0 when unknown.
double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? double(pages) * double(page) : 0.0;
}

/// Refuses, before anything proportional to the particle count is allocated, a dx that does not
/// fit the mold: no particle across it (often a mold in metres read as millimetres), or more
/// particles than the machine's memory holds (often the other way round, or dx in the wrong unit).
/// `run_lo`/`run_hi`: the boundary's bounding box in run coordinates; `mold_lo`/`mold_hi`: the
/// mold's, in CAD coordinates (what the message shows).
void check_size_for_dx(const CaseConfig& config, const MoldUnits& units, const Vec3& run_lo, const Vec3& run_hi,
                       const Vec3& mold_lo, const Vec3& mold_hi) {
  const int dim = config.dimension;
  const Real dx = config.dx;
  const Real support = 2.0 * config.h();
  auto extents = [&](const Vec3& lo, const Vec3& hi, int n) {
    std::string out;
    char buf[48];
    for (int a = 0; a < n; ++a) {
      std::snprintf(buf, sizeof buf, "%.3g", (hi[a] - lo[a]) / units.metres_per_unit);
      out += (a ? " x " : "") + std::string(buf);
    }
    return out + " " + units.name;
  };
  const Vec3 mold_extent = mold_hi - mold_lo;
  const Real mold_size = mold_extent.maxCoeff();
  const std::string hint = (mold_size > 10.0 || mold_size < 1e-3)
                               ? ": are its coordinates in another unit than [mold] units = \"" + units.name + "\"?"
                               : "";
  const std::string place = "particles.dx";
  const std::string file = config.case_file.string();
  Real min_run = 1e300, max_run = 0;
  for (int a = 0; a < dim; ++a) {
    min_run = std::min(min_run, run_hi[a] - run_lo[a]);
    max_run = std::max(max_run, run_hi[a] - run_lo[a]);
  }
  if (max_run < dx)
    throw InputError(file, place, "the mold is " + extents(mold_lo, mold_hi, 3) + ", smaller than dx = " +
                                      format_length(dx, units) + hint);
  if (min_run < dx)
    throw InputError(file, place, "dx = " + format_length(dx, units) + " is larger than the mold across (" +
                                      (dim == 2 ? extents(run_lo, run_hi, 2) + " in the slice plane" : extents(mold_lo, mold_hi, 3)) +
                                      "): not one particle fits");
  // The lattice spans the bounding box plus the ghost layers; the cavity mask has 2^d cells per
  // lattice node. Per node: position, kind, normal, detecting point, measure, gate, layer (the
  // particle arrays) and the mask's two fields.
  double nodes = 1.0;
  for (int a = 0; a < dim; ++a) nodes *= std::floor((run_hi[a] - run_lo[a] + 2 * support + 2 * dx) / dx) + 1.0;
  const double bytes_per_node = 200.0 + std::pow(2.0, dim) * 16.0;
  const double need = nodes * bytes_per_node, have = physical_memory_bytes();
  if (have > 0 && need > have) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "about %.2g particles needing about %.2g %s, more than the %.3g GB of memory", nodes,
                  need >= 1e12 ? need / 1e12 : need / 1e9, need >= 1e12 ? "TB" : "GB", have / 1e9);
    throw InputError(file, place, "the mold is " + extents(mold_lo, mold_hi, 3) + " and dx = " + format_length(dx, units) +
                                      ": " + buf + hint);
  }
}

/// A bounding box grown one point at a time; empty (lo above hi) until the first point.
struct Bounds {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  void add(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
};

/// The cavity's boundary in run coordinates: outlines in 2D, the surface itself in 3D.
struct RunBoundary {
  std::unique_ptr<SurfaceQuery> query;
  std::vector<WallSample> walls;  ///< Type I particles
  Real cavity_measure = 0;        ///< volume (3D, m3) or area (2D, m2)
  Real boundary_measure = 0;      ///< surface area (3D, m2) or perimeter (2D, m)
  Bounds box;
};

/// Import, then check and repair; each step's outcome goes to `steps` and `log`.
TriangleSurface import_checked_mold(const CaseConfig& config, const MoldUnits& units, nlohmann::json& steps,
                                    std::vector<std::string>& warnings, std::FILE* log) {
  TriangleSurface surface = import_mold(config.mold_file, config.mold_unit_scale);
  steps.push_back({{"step", "import"}, {"outcome", "ok"},
                   {"detail", std::to_string(surface.triangles.size()) + " triangles, " +
                                  std::to_string(surface.vertices.size()) + " vertices after welding"}});
  if (log) std::fprintf(log, "  %-18s %-8s %zu triangles, %zu vertices\n", "import", "ok", surface.triangles.size(), surface.vertices.size());
  check_and_repair(surface, config.mold_file.string(), units, steps, warnings, log);
  return surface;
}

/// 2D: the mold's outlines in the slice plane, in run coordinates, straight walls merged.
std::vector<std::vector<Vec3>> run_outlines(const CaseConfig& config, const TriangleSurface& surface,
                                            const MoldUnits& units) {
  auto outlines3 = slice_outlines(surface, *config.slice, config.mold_file.string(), units);
  std::vector<std::vector<Vec3>> outlines;
  for (const auto& o : outlines3) {
    std::vector<Vec3> run;
    for (const Vec3& p : o) run.push_back(config.slice->project(p));
    outlines.push_back(merge_collinear(run));
  }
  return outlines;
}

/// 2D: the outlines' segments, each turned so the cavity is on its left; adds their area,
/// length and extent to `boundary` (whose query must already be set).
std::vector<Segment2> cavity_segments(const std::vector<std::vector<Vec3>>& outlines, Real dx, RunBoundary& boundary) {
  std::vector<Segment2> segments;
  for (const auto& o : outlines)
    for (size_t k = 0; k < o.size(); ++k) {
      Segment2 s{o[k], o[(k + 1) % o.size()]};
      Vec3 d = s.b - s.a;
      Vec3 left = Vec3(-d.y(), d.x(), 0).normalized();
      // The side the cavity is on: probe a hair off the segment's midpoint.
      Vec3 mid = 0.5 * (s.a + s.b);
      s.inward = boundary.query->inside(mid + 1e-6 * dx * left) ? left : Vec3(-left);
      if (s.inward.dot(left) < 0) std::swap(s.a, s.b);  // cavity on the left: Green's theorem below
      boundary.cavity_measure += 0.5 * (s.a.x() * s.b.y() - s.b.x() * s.a.y());
      boundary.boundary_measure += d.norm();
      segments.push_back(s);
      boundary.box.add(s.a);
      boundary.box.add(s.b);
    }
  return segments;
}

/// 2D: slice the mold and sample its outlines. `mold`: the mold's box in CAD coordinates.
RunBoundary sliced_boundary(const CaseConfig& config, const TriangleSurface& surface, const MoldUnits& units,
                            const Bounds& mold, nlohmann::json& steps, std::FILE* log) {
  const Real dx = config.dx;
  const auto outlines = run_outlines(config, surface, units);
  Bounds run;
  for (const auto& o : outlines)
    for (const Vec3& p : o) run.add(p);
  check_size_for_dx(config, units, run.lo, run.hi, mold.lo, mold.hi);  // before the bucket grid
  RunBoundary boundary;
  boundary.query = make_polyline_query(outlines, dx);
  const std::vector<Segment2> segments = cavity_segments(outlines, dx, boundary);
  boundary.walls = sample_segments(segments, dx);
  steps.push_back({{"step", "slice"}, {"outcome", "ok"},
                   {"detail", std::to_string(outlines.size()) + " closed outlines, " + std::to_string(segments.size()) + " segments"}});
  if (log) std::fprintf(log, "  %-18s %-8s %zu closed outlines, %zu segments\n", "slice", "ok", outlines.size(), segments.size());
  return boundary;
}

/// 3D: the checked surface is the boundary; sample its triangles.
RunBoundary surface_boundary(const CaseConfig& config, const TriangleSurface& surface, const MoldUnits& units,
                             const Bounds& mold) {
  check_size_for_dx(config, units, mold.lo, mold.hi, mold.lo, mold.hi);  // before any sampling
  RunBoundary boundary;
  boundary.query = make_triangle_query(surface);
  boundary.cavity_measure = enclosed_volume(surface);
  boundary.boundary_measure = surface_area(surface);
  for (const Vec3& v : surface.vertices) boundary.box.add(v);
  boundary.walls = sample_triangles(surface, config.dx);
  return boundary;
}

/// One gate's patch, refused unless it is on the surface, pointing into the cavity.
GatePatch checked_gate_patch(const CaseConfig& config, const MoldUnits& units, const SurfaceQuery& query,
                             const Gate& gate, const Bounds& mold) {
  const Real dx = config.dx;
  std::string place = "gate '" + gate.name + "'";
  // A gate wider than the whole mold is a unit slip, and its inlet layers would be (width/dx)^2.
  const Real mold_diagonal = (mold.hi - mold.lo).norm();
  if (std::max(gate.width, gate.length) > mold_diagonal)
    throw InputError(config.case_file.string(), place,
                     (gate.shape == GateShape::Circle ? "diameter " + format_length(gate.width, units)
                                                      : format_length(gate.width, units) + " x " + format_length(gate.length, units)) +
                         " is larger than the mold (its bounding box's diagonal is " + format_length(mold_diagonal, units) + ")");
  GatePatch p = gate_patch(config, gate, place);
  Real off = (query.closest_point(p.centre) - p.centre).norm();
  if (off > 0.5 * dx)
    throw InputError(config.case_file.string(), place,
                     "centre is " + format_length(off, units) + " off the mold surface (allowed: dx/2 = " +
                         format_length(0.5 * dx, units) + ")");
  if (!query.inside(p.centre + 0.5 * dx * p.normal))
    throw InputError(config.case_file.string(), place, "normal points out of the cavity (it must point into it)");
  return p;
}

/// Gates: on the surface, pointing into the cavity.
std::vector<GatePatch> checked_gate_patches(const CaseConfig& config, const MoldUnits& units, const SurfaceQuery& query,
                                            const Bounds& mold) {
  std::vector<GatePatch> patches;
  for (const Gate& gate : config.gates) patches.push_back(checked_gate_patch(config, units, query, gate, mold));
  return patches;
}

bool on_any_gate(const std::vector<GatePatch>& patches, const Vec3& x, Real tol, Real dx) {
  for (const auto& p : patches)
    if (p.contains(x, tol, 1e-6 * dx)) return true;
  return false;
}

/// The inner-node lattice: origin dx/2 inside the bounding box's corner.
Lattice inner_node_lattice(const Bounds& box, Real dx, Real support, int dim) {
  Lattice lattice;
  lattice.dx = dx;
  lattice.dimension = dim;
  lattice.origin = box.lo + Vec3::Constant(0.5 * dx);
  if (dim == 2) lattice.origin.z() = 0;
  for (int a = 0; a < 3; ++a) {
    if (a == 2 && dim == 2) continue;
    lattice.lo[a] = long(std::floor((box.lo[a] - support - dx - lattice.origin[a]) / dx));
    lattice.hi[a] = long(std::ceil((box.hi[a] + support + dx - lattice.origin[a]) / dx));
  }
  return lattice;
}

/// Whether a run-coordinate point lies in one of the case's initial fluid blocks.
bool in_fluid_block(const CaseConfig& config, const Vec3& p) {
  for (const auto& b : config.fluid_blocks) {
    Vec3 bl = config.to_run(b.min), bh = config.to_run(b.max);
    bool in = true;
    for (int a = 0; a < config.dimension; ++a) in = in && p[a] >= std::min(bl[a], bh[a]) && p[a] <= std::max(bl[a], bh[a]);
    if (in) return true;
  }
  return false;
}

struct GateClearance {
  size_t walls_removed = 0, ghosts_removed = 0;
};

/// Nothing may block the inflow: no wall particles on the gate, no ghosts behind it.
GateClearance clear_gates(const std::vector<GatePatch>& patches, Real dx, std::vector<WallSample>& walls,
                          std::vector<Ghost>& ghosts) {
  size_t walls_before = walls.size(), ghosts_before = ghosts.size();
  std::erase_if(walls, [&](const WallSample& w) { return on_any_gate(patches, w.position, dx, dx); });
  std::erase_if(ghosts, [&](const Ghost& g) { return on_any_gate(patches, g.surface_point, dx, dx); });
  return {walls_before - walls.size(), ghosts_before - ghosts.size()};
}

/// The point fields of particles.vtp (mesher.hpp), filled one particle at a time.
struct ParticleColumns {
  explicit ParticleColumns(PointCloud& c) : cloud(c) {}

  PointCloud& cloud;  ///< receives the positions as they are added, the fields at the end
  std::vector<int> kind, gate_id, layer;
  std::vector<Vec3> normal, detecting;
  std::vector<Real> measure;

  void add(const Vec3& p, ParticleKind k, const Vec3& n, const Vec3& det, Real m, int g, int l) {
    cloud.points.push_back(p);
    kind.push_back(int(k));
    normal.push_back(n);
    detecting.push_back(det);
    measure.push_back(m);
    gate_id.push_back(g);
    layer.push_back(l);
  }

  /// Moves the columns into the cloud's fields, in the contract's order.
  void write_fields() {
    auto put_int = [&](const std::string& name, const std::vector<int>& v) {
      auto& f = cloud.add_field(name, 1, true);
      f.values.assign(v.begin(), v.end());
    };
    auto put_vec = [&](const std::string& name, const std::vector<Vec3>& v) {
      auto& f = cloud.add_field(name, 3);
      for (const Vec3& x : v) f.values.insert(f.values.end(), {x.x(), x.y(), x.z()});
    };
    put_int("kind", kind);
    put_vec("normal", normal);
    put_vec("detecting_point", detecting);
    cloud.add_field("measure", 1).values = measure;
    put_int("gate_id", gate_id);
    put_int("layer", layer);
  }
};

/// Offsets in a gate's plane of its inlet particles: the patch's own lattice at dx, centred on
/// the gate.
std::vector<Vec3> gate_lattice_offsets(const GatePatch& p, Real dx) {
  std::vector<Vec3> lateral{Vec3::Zero()};
  for (const auto& [axis, half] : p.axes) {
    long n = std::max(1L, std::lround(2 * half / dx));
    std::vector<Vec3> next;
    for (const Vec3& base : lateral)
      for (long k = 0; k < n; ++k) next.push_back(base + ((k + 0.5) * dx - 0.5 * n * dx) * axis);
    lateral = next;
  }
  return lateral;
}

/// Adds the inlet particles of gate `gate_index`, 4 layers behind its plane; returns how many.
size_t add_inlet_layers(ParticleColumns& columns, const GatePatch& p, int gate_index, Real dx, Real cell_measure) {
  const std::vector<Vec3> lateral = gate_lattice_offsets(p, dx);
  size_t count = 0;
  for (int k = 0; k < 4; ++k)
    for (const Vec3& off : lateral) {
      if (p.radius > 0 && off.norm() > p.radius) continue;
      Vec3 pos = p.centre + off - (k + 0.5) * dx * p.normal;
      columns.add(pos, ParticleKind::Inlet, p.normal, pos, cell_measure, gate_index, k);
      ++count;
    }
  return count;
}

/// A number with all 17 significant digits, for metadata read back by the solver.
std::string full_precision(Real v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

struct ParticleTally {
  size_t fluid = 0, wall = 0, ghost = 0, inlet = 0;
};

/// The particle set in `cloud`: fluid, then Type I, Type II and inlet particles.
ParticleTally assemble_particles(const CaseConfig& config, const Lattice& lattice, const std::vector<Vec3>& fluid,
                                 const std::vector<WallSample>& walls, const std::vector<Ghost>& ghosts,
                                 const std::vector<GatePatch>& patches, PointCloud& cloud) {
  const Real dx = config.dx;
  const Real cell_measure = std::pow(dx, config.dimension);
  ParticleColumns columns(cloud);
  for (const Vec3& p : fluid) columns.add(p, ParticleKind::Fluid, Vec3::Zero(), p, cell_measure, -1, -1);
  for (const auto& w : walls) columns.add(w.position, ParticleKind::Wall, w.normal, w.position, w.measure, -1, -1);
  for (const auto& g : ghosts) columns.add(g.position, ParticleKind::Ghost, g.normal, g.detecting_point, cell_measure, -1, -1);
  size_t inlet_count = 0;
  for (size_t gi = 0; gi < patches.size(); ++gi) inlet_count += add_inlet_layers(columns, patches[gi], int(gi), dx, cell_measure);
  columns.write_fields();
  cloud.metadata["dimension"] = std::to_string(config.dimension);
  cloud.metadata["dx"] = full_precision(dx);
  cloud.metadata["h"] = full_precision(config.h());
  cloud.metadata["lattice_origin"] = full_precision(lattice.origin.x()) + " " + full_precision(lattice.origin.y()) + " " +
                                     full_precision(lattice.origin.z());
  return {fluid.size(), walls.size(), ghosts.size(), inlet_count};
}

/// Cavity mask at dx/2 over the bounding box plus 3 dx.
void build_cavity_mask(const SurfaceQuery& query, const Bounds& box, Real dx, int dim, ImageGrid& grid) {
  grid.spacing = 0.5 * dx;
  grid.origin = box.lo - Vec3::Constant(3 * dx);
  for (int a = 0; a < 3; ++a) grid.cells[a] = int(std::ceil((box.hi[a] - box.lo[a] + 6 * dx) / grid.spacing - 1e-9));
  if (dim == 2) {
    grid.origin.z() = 0;
    grid.cells[2] = 1;
  }
  grid.add_field("cavity", 1, true);
  grid.add_field("signed_distance", 1);
  auto& mask = grid.fields[0];  // references taken after both fields exist (the vector may move)
  auto& sdf = grid.fields[1];
  mask.values.assign(size_t(grid.n_cells()), 0);
  sdf.values.assign(size_t(grid.n_cells()), 0);
  // One row along x at a time, in order: the row's crossings answer inside(), and each cell's
  // closest point starts the next one's search. The rows are independent, so the answer does
  // not depend on the thread count.
  const int nx = grid.cells[0];
  const long nrows = long(grid.cells[1]) * grid.cells[2];
#pragma omp parallel for schedule(dynamic, 4)
  for (long row = 0; row < nrows; ++row) {
    const int j = int(row % grid.cells[1]), k = int(row / grid.cells[1]);
    const size_t first = size_t(row) * size_t(nx);
    std::vector<unsigned char> row_inside(static_cast<size_t>(nx));
    query.inside_row(grid.centre(0, j, k), grid.spacing, nx, row_inside.data());
    Vec3 hint;
    for (int i = 0; i < nx; ++i) {
      const Vec3 p = grid.centre(i, j, k);
      hint = i == 0 ? query.closest_point(p) : query.closest_point(p, hint);
      const Real d = (hint - p).norm();
      mask.values[first + size_t(i)] = row_inside[size_t(i)];
      sdf.values[first + size_t(i)] = row_inside[size_t(i)] ? d : -d;
    }
  }
  grid.metadata["dimension"] = std::to_string(dim);
  grid.metadata["dx"] = full_precision(dx);
}

/// Passages narrower than 3 dx hold too few fluid particles across to resolve the flow:
/// count the wall particles whose inward ray leaves the cavity within 3 dx.
long count_narrow_passage_walls(const SurfaceQuery& query, const std::vector<WallSample>& walls, Real dx) {
  long narrow = 0;
  const long nwalls = long(walls.size());
#pragma omp parallel for reduction(+ : narrow) schedule(dynamic, 256)
  for (long w = 0; w < nwalls; ++w)
    for (int k = 1; k <= 6; ++k)
      if (!query.inside(walls[size_t(w)].position + (0.5 * k) * dx * walls[size_t(w)].normal)) {
        ++narrow;
        break;
      }
  return narrow;
}

void add_sampling_warnings(long narrow, const GhostCounts& counts, const MoldUnits& units, Real dx, Real support,
                           std::vector<std::string>& warnings) {
  if (narrow > 0)
    warnings.push_back(std::to_string(narrow) + " wall particles face a passage narrower than 3 dx (" +
                       format_length(3 * dx, units) + ")");
  if (counts.mirrored_outside > 0)
    warnings.push_back(std::to_string(counts.mirrored_outside) + " detecting points fell outside the cavity: " +
                       std::to_string(counts.pulled_back) + " pulled back to dx/2 from the wall, " +
                       std::to_string(counts.dropped) + " ghosts dropped");
  if (counts.thin_wall > 0)
    warnings.push_back(std::to_string(counts.thin_wall) +
                       " ghosts sit in a mold wall thinner than the ghost layers (2h = " + format_length(support, units) +
                       "): the cavity lies behind them too");
}

/// Wall time of the mesher's steps, for the log's last line (where a large mold's time goes).
class StepClock {
 public:
  /// Ends the step running since the last call (or construction) and names it.
  void lap(const char* name) {
    const auto now = std::chrono::steady_clock::now();
    laps_.emplace_back(name, std::chrono::duration<double>(now - last_).count());
    last_ = now;
  }
  void print(std::FILE* log) const {
    if (!log) return;
    std::fprintf(log, "  %-18s", "time");
    for (size_t k = 0; k < laps_.size(); ++k) std::fprintf(log, "%s%s %.2f s", k ? ", " : " ", laps_[k].first, laps_[k].second);
    std::fprintf(log, "\n");
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  std::vector<std::pair<const char*, double>> laps_;
};

/// What the mesher found and made, apart from the steps' outcomes and the warnings.
struct MeshTally {
  Real cavity_measure = 0, boundary_measure = 0;
  Bounds box;
  ParticleTally particles;
  GateClearance gates;
  GhostCounts detecting;
  long narrow = 0;
};

/// The content of mesh_report.json.
void write_mesh_report(const CaseConfig& config, const nlohmann::json& steps, const MeshTally& t,
                       const std::vector<std::string>& warnings, nlohmann::json& r) {
  r["format_version"] = kFormatVersion;
  r["input_file"] = config.mold_file.string();
  r["input_fnv1a64"] = fnv1a_of_file(config.mold_file);
  r["dimension"] = config.dimension;
  r["dx"] = config.dx;
  r["h"] = config.h();
  r["steps"] = steps;
  if (config.dimension == 3) {
    r["cavity_volume_m3"] = t.cavity_measure;
    r["surface_area_m2"] = t.boundary_measure;
  } else {
    r["cavity_area_m2"] = t.cavity_measure;
    r["perimeter_m"] = t.boundary_measure;
  }
  r["bounding_box_min"] = {t.box.lo.x(), t.box.lo.y(), t.box.lo.z()};
  r["bounding_box_max"] = {t.box.hi.x(), t.box.hi.y(), t.box.hi.z()};
  r["particles"] = {{"fluid", t.particles.fluid}, {"wall", t.particles.wall}, {"ghost", t.particles.ghost},
                    {"inlet", t.particles.inlet}};
  r["gates"] = {{"wall_particles_removed", t.gates.walls_removed}, {"ghosts_removed", t.gates.ghosts_removed}};
  r["detecting_points"] = {{"outside_cavity", t.detecting.mirrored_outside},
                           {"pulled_back_to_half_dx", t.detecting.pulled_back},
                           {"ghosts_dropped", t.detecting.dropped},
                           {"thin_wall_ghosts", t.detecting.thin_wall}};
  r["narrow_passage_wall_particles"] = t.narrow;
  r["warnings"] = warnings;
}

}  // namespace

MeshResult build_mesh(const CaseConfig& config, std::FILE* log) {
  MeshResult result;
  const MoldUnits units{config.mold_unit_scale, config.mold_units};
  const int dim = config.dimension;
  const Real dx = config.dx;
  const Real support = 2.0 * config.h();
  nlohmann::json steps = nlohmann::json::array();
  const std::string file = config.mold_file.string();
  if (log) std::fprintf(log, "ladle-mesh: %s (%dD, dx = %s)\n", file.c_str(), dim, format_length(dx, units).c_str());

  StepClock clock;
  const TriangleSurface surface = import_checked_mold(config, units, steps, result.warnings, log);
  clock.lap("import and checks");
  Bounds mold;
  for (const Vec3& v : surface.vertices) mold.add(v);
  RunBoundary boundary = dim == 2 ? sliced_boundary(config, surface, units, mold, steps, log)
                                  : surface_boundary(config, surface, units, mold);
  const SurfaceQuery& query = *boundary.query;
  const std::vector<GatePatch> patches = checked_gate_patches(config, units, query, mold);
  clock.lap("wall sampling");

  const Lattice lattice = inner_node_lattice(boundary.box, dx, support, dim);
  std::vector<Ghost> ghosts;
  std::vector<Vec3> fluid;
  MeshTally tally;
  classify_lattice(query, lattice, support, [&](const Vec3& p) { return in_fluid_block(config, p); }, ghosts, fluid,
                   tally.detecting);
  tally.gates = clear_gates(patches, dx, boundary.walls, ghosts);
  tally.particles = assemble_particles(config, lattice, fluid, boundary.walls, ghosts, patches, result.particles);
  clock.lap("lattice and ghosts");
  build_cavity_mask(query, boundary.box, dx, dim, result.cavity);
  clock.lap("cavity mask");
  tally.narrow = count_narrow_passage_walls(query, boundary.walls, dx);
  add_sampling_warnings(tally.narrow, tally.detecting, units, dx, support, result.warnings);
  clock.lap("passages");

  tally.cavity_measure = boundary.cavity_measure;
  tally.boundary_measure = boundary.boundary_measure;
  tally.box = boundary.box;
  write_mesh_report(config, steps, tally, result.warnings, result.report);
  if (log) {
    std::fprintf(log, "  %-18s %-8s %zu fluid, %zu wall (Type I), %zu ghost (Type II), %zu inlet\n", "particles", "ok",
                 tally.particles.fluid, tally.particles.wall, tally.particles.ghost, tally.particles.inlet);
    clock.print(log);
  }
  return result;
}

void write_mesh(const CaseConfig& config, const MeshResult& result) {
  const auto dir = config.mesh_dir();
  ensure_writable_directory(dir, config.case_file.string());
  // Each file is written atomically; should a later one fail, the earlier ones go too, so the
  // folder never holds a mesh made of two different runs.
  try {
    write_vtp(dir / "particles.vtp", result.particles);
    write_vti(dir / "cavity.vti", result.cavity);
    write_text_atomically(dir / "mesh_report.json", result.report.dump(2) + "\n");
  } catch (...) {
    std::error_code ec;
    for (const char* name : {"particles.vtp", "cavity.vti", "mesh_report.json"}) std::filesystem::remove(dir / name, ec);
    throw;
  }
}

}  // namespace ladle
