// SPDX-License-Identifier: MIT
/// Seed paper section 2.3: Type I wall particles at dx/2 on the surface and Type II ghosts at
/// dx inside the mold, with detecting points by the projective method of Fig. 2. The nearest
/// surface point c of a ghost A is either inside a face/segment (then A' = 2c - A is the
/// mirror image across it: Fig. 2a, line symmetry) or a vertex/edge (then A' = 2c - A is the
/// point reflection through it: Fig. 2b, central symmetry), so one formula covers both.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "ladle/geometry/boundary_sampling.hpp"

namespace ladle::geometry {
namespace {

struct CellHash {
  size_t operator()(const std::array<long, 3>& k) const {
    return size_t(k[0] * 73856093L) ^ size_t(k[1] * 19349663L) ^ size_t(k[2] * 83492791L);
  }
};
using CellMap = std::unordered_map<std::array<long, 3>, std::vector<int>, CellHash>;

std::array<long, 3> cell_of(const Vec3& p, Real cell) {
  return {long(std::floor(p.x() / cell)), long(std::floor(p.y() / cell)), long(std::floor(p.z() / cell))};
}

/// An in-plane frame that depends only on the plane's direction (sign removed), so that every
/// triangle of one plane lays the same lattice.
void plane_frame(Vec3 n, Vec3& u, Vec3& v) {
  int lead = 0;
  for (int a = 0; a < 3; ++a)
    if (std::abs(n[a]) > 1e-12) {
      lead = a;
      break;
    }
  if (n[lead] < 0) n = -n;
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(n[a]) < std::abs(n[axis]) - 1e-12) axis = a;
  Vec3 e = Vec3::Unit(axis);
  u = (e - e.dot(n) * n).normalized();
  v = n.cross(u);
}

}  // namespace

std::vector<WallSample> sample_segments(const std::vector<Segment2>& segments, Real dx) {
  std::vector<WallSample> out;
  for (const Segment2& s : segments) {
    Real len = (s.b - s.a).norm();
    if (len <= 0) continue;
    int n = std::max(1, int(std::lround(len / (0.5 * dx))));
    for (int k = 0; k < n; ++k) out.push_back({s.a + (s.b - s.a) * ((k + 0.5) / n), s.inward, len / n});
  }
  return out;
}

std::vector<WallSample> sample_triangles(const TriangleSurface& surface, Real dx) {
  const Real step = 0.5 * dx;
  const Real tol = 1e-9 * dx;
  struct Candidate {
    Vec3 p;
    int triangle;
  };
  std::vector<Candidate> candidates;
  std::vector<Vec3> inward(surface.triangles.size());
  std::vector<Real> area(surface.triangles.size());
  for (size_t t = 0; t < surface.triangles.size(); ++t) {
    const Vec3& p0 = surface.vertices[surface.triangles[t][0]];
    const Vec3& p1 = surface.vertices[surface.triangles[t][1]];
    const Vec3& p2 = surface.vertices[surface.triangles[t][2]];
    Vec3 cr = (p1 - p0).cross(p2 - p0);
    area[t] = 0.5 * cr.norm();
    if (area[t] <= 0) continue;
    Vec3 n = cr.normalized();
    inward[t] = -n;
    Vec3 u, v;
    plane_frame(n, u, v);
    Real depth = n.dot(p0);
    Vec3 n_frame = u.cross(v);  // the canonical plane normal, maybe -n
    Real s[3] = {u.dot(p0), u.dot(p1), u.dot(p2)}, q[3] = {v.dot(p0), v.dot(p1), v.dot(p2)};
    // Orientation of the projected triangle in the (u, v) frame.
    Real orient = ((s[1] - s[0]) * (q[2] - q[0]) - (q[1] - q[0]) * (s[2] - s[0])) > 0 ? 1.0 : -1.0;
    long i0 = long(std::ceil(*std::min_element(s, s + 3) / step - 0.5 - 1e-9));
    long i1 = long(std::floor(*std::max_element(s, s + 3) / step - 0.5 + 1e-9));
    long j0 = long(std::ceil(*std::min_element(q, q + 3) / step - 0.5 - 1e-9));
    long j1 = long(std::floor(*std::max_element(q, q + 3) / step - 0.5 + 1e-9));
    for (long i = i0; i <= i1; ++i)
      for (long j = j0; j <= j1; ++j) {
        Real ps = (i + 0.5) * step, pq = (j + 0.5) * step;
        bool in = true;
        for (int e = 0; e < 3 && in; ++e) {
          int f = (e + 1) % 3;
          Real es = s[f] - s[e], eq = q[f] - q[e];
          Real w = orient * (es * (pq - q[e]) - eq * (ps - s[e])) / std::hypot(es, eq);
          in = w >= -tol;  // closed rule; points on shared edges come twice and are thinned below
        }
        if (!in) continue;
        Vec3 p = ps * u + pq * v + (depth * n.dot(n_frame)) * n_frame;
        candidates.push_back({p, int(t)});
      }
  }

  // Thinning: a candidate closer than dx/4 to one already kept is a duplicate.
  const Real min_gap = 0.25 * dx;
  CellMap kept_cells;
  std::vector<Candidate> kept;
  for (const Candidate& c : candidates) {
    auto key = cell_of(c.p, min_gap);
    bool close = false;
    for (long a = -1; a <= 1 && !close; ++a)
      for (long b = -1; b <= 1 && !close; ++b)
        for (long d = -1; d <= 1 && !close; ++d) {
          auto it = kept_cells.find({key[0] + a, key[1] + b, key[2] + d});
          if (it == kept_cells.end()) continue;
          for (int k : it->second)
            if ((kept[k].p - c.p).norm() < min_gap) {
              close = true;
              break;
            }
        }
    if (close) continue;
    kept_cells[key].push_back(int(kept.size()));
    kept.push_back(c);
  }

  std::vector<int> per_triangle(surface.triangles.size(), 0);
  for (const Candidate& c : kept) ++per_triangle[c.triangle];
  std::vector<WallSample> out;
  out.reserve(kept.size());
  for (const Candidate& c : kept) out.push_back({c.p, inward[c.triangle], area[c.triangle] / per_triangle[c.triangle]});
  if (out.empty()) return out;

  // A triangle too small to hold a lattice point gives its area to the nearest kept point,
  // so the measures still add up to the surface area.
  const Real cell = step;
  CellMap grid;
  for (size_t k = 0; k < out.size(); ++k) grid[cell_of(out[k].position, cell)].push_back(int(k));
  for (size_t t = 0; t < surface.triangles.size(); ++t) {
    if (per_triangle[t] > 0 || area[t] <= 0) continue;
    Vec3 centre = (surface.vertices[surface.triangles[t][0]] + surface.vertices[surface.triangles[t][1]] +
                   surface.vertices[surface.triangles[t][2]]) / 3.0;
    auto key = cell_of(centre, cell);
    int best = -1;
    Real best_d = 1e300;
    for (long r = 0; best < 0 || best_d > (r - 1) * cell; ++r) {
      for (long a = -r; a <= r; ++a)
        for (long b = -r; b <= r; ++b)
          for (long d = -r; d <= r; ++d) {
            if (std::max({std::abs(a), std::abs(b), std::abs(d)}) != r) continue;
            auto it = grid.find({key[0] + a, key[1] + b, key[2] + d});
            if (it == grid.end()) continue;
            for (int k : it->second) {
              Real dist = (out[k].position - centre).norm();
              if (dist < best_d) {
                best_d = dist;
                best = k;
              }
            }
          }
      if (r > 100000) break;
    }
    if (best >= 0) out[best].measure += area[t];
  }
  return out;
}

void classify_lattice(const SurfaceQuery& query, const Lattice& lattice, Real support,
                      const std::function<bool(const Vec3&)>& want_fluid, std::vector<Ghost>& ghosts,
                      std::vector<Vec3>& fluid, GhostCounts& counts) {
  const long nx = lattice.hi[0] - lattice.lo[0] + 1, ny = lattice.hi[1] - lattice.lo[1] + 1,
             nz = lattice.hi[2] - lattice.lo[2] + 1;
  const long total = nx * ny * nz;
  // 0 nothing, 1 fluid, 2 ghost, 3 ghost pulled back, 4 ghost dropped; bit 8: thin wall.
  std::vector<unsigned char> state(static_cast<size_t>(total), 0);
  std::vector<Ghost> slot(static_cast<size_t>(total));
#pragma omp parallel for schedule(dynamic, 256)
  for (long idx = 0; idx < total; ++idx) {
    long i = lattice.lo[0] + idx % nx, j = lattice.lo[1] + (idx / nx) % ny, k = lattice.lo[2] + idx / (nx * ny);
    Vec3 a = lattice.point(i, j, k);
    Vec3 c = query.closest_point(a);
    Real d = (c - a).norm();
    bool fluid_wanted = want_fluid(a);
    if (d >= support && !fluid_wanted) continue;
    if (query.inside(a)) {
      if (fluid_wanted) state[idx] = 1;
      continue;
    }
    if (d >= support || d <= 1e-12 * lattice.dx) continue;  // far from the wall, or on it
    Ghost g;
    g.position = a;
    g.surface_point = c;
    g.normal = (c - a) / d;
    g.detecting_point = 2.0 * c - a;
    unsigned char s = 2;
    if (!query.inside(g.detecting_point)) {
      Vec3 near = c + 0.5 * lattice.dx * g.normal;
      if (query.inside(near)) {
        g.detecting_point = near;
        s = 3;
      } else {
        s = 4;
      }
    }
    // A mold wall thinner than the ghost layers: going on away from the wall, still within
    // the kernel support, we come out into (another part of) the cavity.
    for (Real t = 0.5 * lattice.dx; t <= support - d; t += 0.5 * lattice.dx)
      if (query.inside(a - t * g.normal)) {
        s |= 8;
        break;
      }
    state[idx] = s;
    slot[idx] = g;
  }
  for (long idx = 0; idx < total; ++idx) {
    unsigned char s = state[idx];
    if (s == 0) continue;
    if (s == 1) {
      long i = lattice.lo[0] + idx % nx, j = lattice.lo[1] + (idx / nx) % ny, k = lattice.lo[2] + idx / (nx * ny);
      fluid.push_back(lattice.point(i, j, k));
      continue;
    }
    if (s & 8) ++counts.thin_wall;
    s &= 7;
    if (s >= 3) ++counts.mirrored_outside;
    if (s == 3) ++counts.pulled_back;
    if (s == 4) {
      ++counts.dropped;
      continue;
    }
    ghosts.push_back(slot[idx]);
  }
}

}  // namespace ladle::geometry
