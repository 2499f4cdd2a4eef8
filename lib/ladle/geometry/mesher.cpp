// SPDX-License-Identifier: MIT
/// ladle-mesh as a library call (mesher.hpp): import, check and repair, slice in 2D, then the
/// seed paper's particle set: inner-node fluid lattice (section 2.3, "adjoining particles dx/2
/// from the boundary"), Type I and Type II boundary particles (section 2.3, Figs. 1 and 2),
/// inlet layers behind each gate (section 2.4), and the cavity mask for the post-processor.
#include "ladle/geometry/mesher.hpp"

#include <unistd.h>

#include <algorithm>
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

}  // namespace

MeshResult build_mesh(const CaseConfig& config, std::FILE* log) {
  MeshResult result;
  const std::string file = config.mold_file.string();
  const MoldUnits units{config.mold_unit_scale, config.mold_units};
  const int dim = config.dimension;
  const Real dx = config.dx;
  const Real support = 2.0 * config.h();
  nlohmann::json steps = nlohmann::json::array();
  auto& warnings = result.warnings;
  if (log) std::fprintf(log, "ladle-mesh: %s (%dD, dx = %s)\n", file.c_str(), dim, format_length(dx, units).c_str());

  TriangleSurface surface = import_mold(config.mold_file, config.mold_unit_scale);
  steps.push_back({{"step", "import"}, {"outcome", "ok"},
                   {"detail", std::to_string(surface.triangles.size()) + " triangles, " +
                                  std::to_string(surface.vertices.size()) + " vertices after welding"}});
  if (log) std::fprintf(log, "  %-18s %-8s %zu triangles, %zu vertices\n", "import", "ok", surface.triangles.size(), surface.vertices.size());
  check_and_repair(surface, file, units, steps, warnings, log);
  Vec3 mold_lo = Vec3::Constant(1e300), mold_hi = Vec3::Constant(-1e300);
  for (const Vec3& v : surface.vertices) {
    mold_lo = mold_lo.cwiseMin(v);
    mold_hi = mold_hi.cwiseMax(v);
  }

  // Run-coordinate boundary: outlines in 2D, the surface itself in 3D.
  std::unique_ptr<SurfaceQuery> query;
  std::vector<Segment2> segments;
  std::vector<WallSample> walls;
  Real cavity_measure = 0, boundary_measure = 0;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  if (dim == 2) {
    auto outlines3 = slice_outlines(surface, *config.slice, file, units);
    std::vector<std::vector<Vec3>> outlines;
    for (const auto& o : outlines3) {
      std::vector<Vec3> run;
      for (const Vec3& p : o) run.push_back(config.slice->project(p));
      outlines.push_back(merge_collinear(run));
    }
    Vec3 run_lo = Vec3::Constant(1e300), run_hi = Vec3::Constant(-1e300);
    for (const auto& o : outlines)
      for (const Vec3& p : o) {
        run_lo = run_lo.cwiseMin(p);
        run_hi = run_hi.cwiseMax(p);
      }
    check_size_for_dx(config, units, run_lo, run_hi, mold_lo, mold_hi);  // before the bucket grid
    query = make_polyline_query(outlines, dx);
    for (const auto& o : outlines)
      for (size_t k = 0; k < o.size(); ++k) {
        Segment2 s{o[k], o[(k + 1) % o.size()]};
        Vec3 d = s.b - s.a;
        Vec3 left = Vec3(-d.y(), d.x(), 0).normalized();
        // The side the cavity is on: probe a hair off the segment's midpoint.
        Vec3 mid = 0.5 * (s.a + s.b);
        s.inward = query->inside(mid + 1e-6 * dx * left) ? left : Vec3(-left);
        if (s.inward.dot(left) < 0) std::swap(s.a, s.b);  // cavity on the left: Green's theorem below
        cavity_measure += 0.5 * (s.a.x() * s.b.y() - s.b.x() * s.a.y());
        boundary_measure += d.norm();
        segments.push_back(s);
        lo = lo.cwiseMin(s.a).cwiseMin(s.b);
        hi = hi.cwiseMax(s.a).cwiseMax(s.b);
      }
    walls = sample_segments(segments, dx);
    steps.push_back({{"step", "slice"}, {"outcome", "ok"},
                     {"detail", std::to_string(outlines.size()) + " closed outlines, " + std::to_string(segments.size()) + " segments"}});
    if (log) std::fprintf(log, "  %-18s %-8s %zu closed outlines, %zu segments\n", "slice", "ok", outlines.size(), segments.size());
  } else {
    check_size_for_dx(config, units, mold_lo, mold_hi, mold_lo, mold_hi);  // before any sampling
    query = make_triangle_query(surface);
    cavity_measure = enclosed_volume(surface);
    boundary_measure = surface_area(surface);
    for (const Vec3& v : surface.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    walls = sample_triangles(surface, dx);
  }

  // Gates: on the surface, pointing into the cavity.
  std::vector<GatePatch> patches;
  for (size_t g = 0; g < config.gates.size(); ++g) {
    const Gate& gate = config.gates[g];
    std::string place = "gate '" + gate.name + "'";
    // A gate wider than the whole mold is a unit slip, and its inlet layers would be (width/dx)^2.
    const Real mold_diagonal = (mold_hi - mold_lo).norm();
    if (std::max(gate.width, gate.length) > mold_diagonal)
      throw InputError(config.case_file.string(), place,
                       (gate.shape == GateShape::Circle ? "diameter " + format_length(gate.width, units)
                                                        : format_length(gate.width, units) + " x " + format_length(gate.length, units)) +
                           " is larger than the mold (its bounding box's diagonal is " + format_length(mold_diagonal, units) + ")");
    GatePatch p = gate_patch(config, gate, place);
    Real off = (query->closest_point(p.centre) - p.centre).norm();
    if (off > 0.5 * dx)
      throw InputError(config.case_file.string(), place,
                       "centre is " + format_length(off, units) + " off the mold surface (allowed: dx/2 = " +
                           format_length(0.5 * dx, units) + ")");
    if (!query->inside(p.centre + 0.5 * dx * p.normal))
      throw InputError(config.case_file.string(), place, "normal points out of the cavity (it must point into it)");
    patches.push_back(p);
  }
  auto in_any_patch = [&](const Vec3& x, Real tol) {
    for (const auto& p : patches)
      if (p.contains(x, tol, 1e-6 * dx)) return true;
    return false;
  };

  // The inner-node lattice: origin dx/2 inside the bounding box's corner.
  Lattice lattice;
  lattice.dx = dx;
  lattice.dimension = dim;
  lattice.origin = lo + Vec3::Constant(0.5 * dx);
  if (dim == 2) lattice.origin.z() = 0;
  for (int a = 0; a < 3; ++a) {
    if (a == 2 && dim == 2) continue;
    lattice.lo[a] = long(std::floor((lo[a] - support - dx - lattice.origin[a]) / dx));
    lattice.hi[a] = long(std::ceil((hi[a] + support + dx - lattice.origin[a]) / dx));
  }
  std::vector<FluidBlock> blocks = config.fluid_blocks;
  auto in_block = [&](const Vec3& p) {
    for (const auto& b : blocks) {
      Vec3 bl = config.to_run(b.min), bh = config.to_run(b.max);
      bool in = true;
      for (int a = 0; a < dim; ++a) in = in && p[a] >= std::min(bl[a], bh[a]) && p[a] <= std::max(bl[a], bh[a]);
      if (in) return true;
    }
    return false;
  };
  std::vector<Ghost> ghosts;
  std::vector<Vec3> fluid;
  GhostCounts counts;
  classify_lattice(*query, lattice, support, in_block, ghosts, fluid, counts);

  // Nothing may block the inflow: no wall particles on the gate, no ghosts behind it.
  size_t walls_before = walls.size(), ghosts_before = ghosts.size();
  std::erase_if(walls, [&](const WallSample& w) { return in_any_patch(w.position, dx); });
  std::erase_if(ghosts, [&](const Ghost& g) { return in_any_patch(g.surface_point, dx); });
  size_t walls_removed = walls_before - walls.size(), ghosts_removed = ghosts_before - ghosts.size();

  // Particles.
  PointCloud& pc = result.particles;
  std::vector<int> kind, gate_id, layer;
  std::vector<Vec3> normal, detecting;
  std::vector<Real> measure;
  const Real cell_measure = std::pow(dx, dim);
  auto add = [&](const Vec3& p, ParticleKind k, const Vec3& n, const Vec3& det, Real m, int g, int l) {
    pc.points.push_back(p);
    kind.push_back(int(k));
    normal.push_back(n);
    detecting.push_back(det);
    measure.push_back(m);
    gate_id.push_back(g);
    layer.push_back(l);
  };
  for (const Vec3& p : fluid) add(p, ParticleKind::Fluid, Vec3::Zero(), p, cell_measure, -1, -1);
  for (const auto& w : walls) add(w.position, ParticleKind::Wall, w.normal, w.position, w.measure, -1, -1);
  for (const auto& g : ghosts) add(g.position, ParticleKind::Ghost, g.normal, g.detecting_point, cell_measure, -1, -1);
  size_t inlet_count = 0;
  for (size_t gi = 0; gi < patches.size(); ++gi) {
    const GatePatch& p = patches[gi];
    // The patch's own lattice at dx, centred on the gate, 4 layers behind its plane.
    std::vector<Vec3> lateral{Vec3::Zero()};
    for (const auto& [axis, half] : p.axes) {
      long n = std::max(1L, std::lround(2 * half / dx));
      std::vector<Vec3> next;
      for (const Vec3& base : lateral)
        for (long k = 0; k < n; ++k) next.push_back(base + ((k + 0.5) * dx - 0.5 * n * dx) * axis);
      lateral = next;
    }
    for (int k = 0; k < 4; ++k)
      for (const Vec3& off : lateral) {
        if (p.radius > 0 && off.norm() > p.radius) continue;
        Vec3 pos = p.centre + off - (k + 0.5) * dx * p.normal;
        add(pos, ParticleKind::Inlet, p.normal, pos, cell_measure, int(gi), k);
        ++inlet_count;
      }
  }
  auto put_int = [&](const std::string& name, const std::vector<int>& v) {
    auto& f = pc.add_field(name, 1, true);
    f.values.assign(v.begin(), v.end());
  };
  auto put_vec = [&](const std::string& name, const std::vector<Vec3>& v) {
    auto& f = pc.add_field(name, 3);
    for (const Vec3& x : v) f.values.insert(f.values.end(), {x.x(), x.y(), x.z()});
  };
  put_int("kind", kind);
  put_vec("normal", normal);
  put_vec("detecting_point", detecting);
  pc.add_field("measure", 1).values = measure;
  put_int("gate_id", gate_id);
  put_int("layer", layer);
  auto num = [](Real v) {
    std::ostringstream o;
    o.precision(17);
    o << v;
    return o.str();
  };
  pc.metadata["dimension"] = std::to_string(dim);
  pc.metadata["dx"] = num(dx);
  pc.metadata["h"] = num(config.h());
  pc.metadata["lattice_origin"] = num(lattice.origin.x()) + " " + num(lattice.origin.y()) + " " + num(lattice.origin.z());

  // Cavity mask at dx/2 over the bounding box plus 3 dx.
  ImageGrid& grid = result.cavity;
  grid.spacing = 0.5 * dx;
  grid.origin = lo - Vec3::Constant(3 * dx);
  for (int a = 0; a < 3; ++a) grid.cells[a] = int(std::ceil((hi[a] - lo[a] + 6 * dx) / grid.spacing - 1e-9));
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
  const long ncells = long(grid.n_cells());
#pragma omp parallel for schedule(dynamic, 1024)
  for (long c = 0; c < ncells; ++c) {
    int i = int(c % grid.cells[0]), j = int((c / grid.cells[0]) % grid.cells[1]), k = int(c / (long(grid.cells[0]) * grid.cells[1]));
    Vec3 p = grid.centre(i, j, k);
    bool in = query->inside(p);
    Real d = (query->closest_point(p) - p).norm();
    mask.values[size_t(c)] = in ? 1 : 0;
    sdf.values[size_t(c)] = in ? d : -d;
  }
  grid.metadata["dimension"] = std::to_string(dim);
  grid.metadata["dx"] = num(dx);

  // Passages narrower than 3 dx hold too few fluid particles across to resolve the flow:
  // count the wall particles whose inward ray leaves the cavity within 3 dx.
  long narrow = 0;
  const long nwalls = long(walls.size());
#pragma omp parallel for reduction(+ : narrow) schedule(dynamic, 256)
  for (long w = 0; w < nwalls; ++w)
    for (int k = 1; k <= 6; ++k)
      if (!query->inside(walls[size_t(w)].position + (0.5 * k) * dx * walls[size_t(w)].normal)) {
        ++narrow;
        break;
      }
  if (narrow > 0)
    warnings.push_back(std::to_string(narrow) + " wall particles face a passage narrower than 3 dx (" +
                       format_length(3 * dx, units) + ")");

  // Report.
  if (counts.mirrored_outside > 0)
    warnings.push_back(std::to_string(counts.mirrored_outside) + " detecting points fell outside the cavity: " +
                       std::to_string(counts.pulled_back) + " pulled back to dx/2 from the wall, " +
                       std::to_string(counts.dropped) + " ghosts dropped");
  if (counts.thin_wall > 0)
    warnings.push_back(std::to_string(counts.thin_wall) +
                       " ghosts sit in a mold wall thinner than the ghost layers (2h = " + format_length(support, units) +
                       "): the cavity lies behind them too");
  nlohmann::json& r = result.report;
  r["format_version"] = kFormatVersion;
  r["input_file"] = file;
  r["input_fnv1a64"] = fnv1a_of_file(config.mold_file);
  r["dimension"] = dim;
  r["dx"] = dx;
  r["h"] = config.h();
  r["steps"] = steps;
  if (dim == 3) {
    r["cavity_volume_m3"] = cavity_measure;
    r["surface_area_m2"] = boundary_measure;
  } else {
    r["cavity_area_m2"] = cavity_measure;
    r["perimeter_m"] = boundary_measure;
  }
  r["bounding_box_min"] = {lo.x(), lo.y(), lo.z()};
  r["bounding_box_max"] = {hi.x(), hi.y(), hi.z()};
  r["particles"] = {{"fluid", fluid.size()}, {"wall", walls.size()}, {"ghost", ghosts.size()}, {"inlet", inlet_count}};
  r["gates"] = {{"wall_particles_removed", walls_removed}, {"ghosts_removed", ghosts_removed}};
  r["detecting_points"] = {{"outside_cavity", counts.mirrored_outside},
                           {"pulled_back_to_half_dx", counts.pulled_back},
                           {"ghosts_dropped", counts.dropped},
                           {"thin_wall_ghosts", counts.thin_wall}};
  r["narrow_passage_wall_particles"] = narrow;
  r["warnings"] = warnings;
  if (log) {
    std::fprintf(log, "  %-18s %-8s %zu fluid, %zu wall (Type I), %zu ghost (Type II), %zu inlet\n", "particles", "ok",
                 fluid.size(), walls.size(), ghosts.size(), inlet_count);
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
