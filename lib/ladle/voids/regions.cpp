// SPDX-License-Identifier: MIT
#include "ladle/voids/regions.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace ladle {

bool near_box(const Vec3& x, const Box& box, Real tol, int dimension) {
  for (int a = 0; a < dimension; ++a)
    if (x[a] + tol < box.min[a] || x[a] - tol > box.max[a]) return false;
  return true;
}

std::vector<std::uint8_t> open_cells(const CavityMask& mask, const std::vector<Box>& vents) {
  std::vector<std::uint8_t> open(size_t(mask.n_cells()), 0);
  for (Index c = 0; c < mask.n_cells(); ++c) {
    if (!mask.inside[size_t(c)]) continue;
    const auto [i, j, k] = mask.ijk(c);
    bool o = mask.on_border(i, j, k);
    for (const Box& b : vents) o = o || near_vent(mask, c, b);
    open[size_t(c)] = o;
  }
  return open;
}

std::vector<int> label_components(const CavityMask& mask, const std::vector<std::uint8_t>& select, int* count) {
  // Union-find in one pass over the cells in index order, each selected cell joined to its
  // selected neighbours of lower index, a set's root always its lowest cell; then the roots
  // numbered in index order. That is the order in which a flood fill seeded at each unlabelled
  // cell in index order numbers them, at less than half its cost (0.80 to 0.35 ms a detection on the
  // seed fill's 121 264 cells, 2026-12-25).
  const Index n = mask.n_cells();
  // Labels and parents are int (half the memory of Index); cavity_mask_from_grid refuses more.
  if (n > Index(std::numeric_limits<int>::max()))
    throw std::length_error("label_components: " + std::to_string(n) + " cells, more than an int label counts");
  std::vector<int> label(size_t(n), -1);
  std::vector<int> parent(size_t(n), -1);
  const int nx = mask.cells[0], ny = mask.cells[1];
  const Index sy = nx, sz = Index(nx) * ny;
  auto find = [&](int x) {
    while (parent[size_t(x)] != x) {
      parent[size_t(x)] = parent[size_t(parent[size_t(x)])];  // path halving
      x = parent[size_t(x)];
    }
    return x;
  };
  Index c = 0;
  for (int k = 0; k < mask.cells[2]; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i, ++c) {
        if (!select[size_t(c)]) continue;
        int root = -1;
        auto join = [&](Index q) {
          if (!select[size_t(q)]) return;
          const int r = find(int(q));
          if (root < 0) root = r;
          else if (r != root) {
            const int lo = std::min(r, root), hi = std::max(r, root);
            parent[size_t(hi)] = lo;
            root = lo;
          }
        };
        if (i > 0) join(c - 1);
        if (j > 0) join(c - sy);
        if (k > 0) join(c - sz);
        parent[size_t(c)] = root < 0 ? int(c) : root;
      }
  // A cell's parent is of lower index, so in index order its parent's root is known already.
  int next = 0;
  for (Index q = 0; q < n; ++q) {
    const int p = parent[size_t(q)];
    if (p < 0) continue;
    if (p == int(q)) {
      label[size_t(q)] = next++;
      continue;
    }
    parent[size_t(q)] = parent[size_t(p)];
    label[size_t(q)] = label[size_t(parent[size_t(q)])];
  }
  if (count) *count = next;
  return label;
}

std::vector<Region> measure_regions(const CavityMask& mask, const std::vector<int>& label, int count) {
  std::vector<Region> r(static_cast<size_t>(count));
  const Real half = 0.5 * mask.spacing;
  for (auto& g : r) {
    g.bbox_min = Vec3::Constant(1e300);
    g.bbox_max = Vec3::Constant(-1e300);
  }
  for (Index c = 0; c < mask.n_cells(); ++c) {
    const int l = label[size_t(c)];
    if (l < 0) continue;
    Region& g = r[size_t(l)];
    const Vec3 x = mask.centre(c);
    ++g.cells;
    g.centroid += x;
    g.bbox_min = g.bbox_min.cwiseMin(x - Vec3::Constant(half));
    g.bbox_max = g.bbox_max.cwiseMax(x + Vec3::Constant(half));
  }
  for (auto& g : r) {
    if (g.cells > 0) g.centroid /= Real(g.cells);
    g.volume = Real(g.cells) * mask.cell_volume();
    if (mask.dimension == 2) g.bbox_min.z() = g.bbox_max.z() = 0.0;
  }
  return r;
}

std::vector<std::uint8_t> dry_cells(const CavityMask& mask, const std::vector<std::uint8_t>& wet) {
  std::vector<std::uint8_t> dry(wet.size());
#pragma omp parallel for schedule(static) if (wet.size() > kParallelStream)
  for (size_t c = 0; c < wet.size(); ++c) dry[c] = mask.inside[c] && !wet[c];
  return dry;
}

namespace {

/// Along each axis in turn: out = 1 where the window of +-radius cells holds `need` set cells
/// or more (need = 2 radius + 1: erosion; 1: dilation). Cells past the grid's edge are unset.
/// Along x each line is a running count; along y and z a whole x row moves at once, with a
/// running count per x (contiguous rows: a strided walk down each column cost 5 times as much).
std::vector<std::uint8_t> box_filter(const CavityMask& m, std::vector<std::uint8_t> mark, int radius, bool erode) {
  std::vector<std::uint8_t> out(mark.size());
  const int nx = m.cells[0], ny = m.cells[1], nz = m.cells[2];
  const int need = erode ? 2 * radius + 1 : 1;
  const bool parallel = mark.size() > kParallelStream;
  // Along x: one line per (j, k).
#pragma omp parallel for schedule(static) if (parallel)
  for (Index line = 0; line < Index(ny) * nz; ++line) {
    const std::uint8_t* in = mark.data() + line * nx;
    std::uint8_t* o = out.data() + line * nx;
    int count = 0;
    for (int t = 0; t < std::min(radius, nx); ++t) count += in[t];
    for (int t = 0; t < nx; ++t) {
      if (t + radius < nx) count += in[t + radius];
      if (t - radius - 1 >= 0) count -= in[t - radius - 1];
      o[t] = count >= need;
    }
  }
  mark.swap(out);
  // Along y (a = 1) and z (a = 2): planes of rows, each row of nx cells a running count.
  for (int a = 1; a < m.dimension; ++a) {
    const int len = m.cells[a];
    const Index stride = a == 1 ? Index(nx) : Index(nx) * ny;
    // The planes: for y, one per k (rows j = 0..ny-1 at stride nx); for z, one per j.
    const int planes = a == 1 ? nz : ny;
    const Index plane_step = a == 1 ? Index(nx) * ny : Index(nx);
#pragma omp parallel if (parallel)
    {
      std::vector<int> count(static_cast<size_t>(nx), 0);
#pragma omp for schedule(static)
      for (int q = 0; q < planes; ++q) {
        const std::uint8_t* in = mark.data() + q * plane_step;
        std::uint8_t* o = out.data() + q * plane_step;
        std::fill(count.begin(), count.end(), 0);
        for (int t = 0; t < std::min(radius, len); ++t)
          for (int i = 0; i < nx; ++i) count[size_t(i)] += in[t * stride + i];
        for (int t = 0; t < len; ++t) {
          if (t + radius < len)
            for (int i = 0; i < nx; ++i) count[size_t(i)] += in[(t + radius) * stride + i];
          if (t - radius - 1 >= 0)
            for (int i = 0; i < nx; ++i) count[size_t(i)] -= in[(t - radius - 1) * stride + i];
          for (int i = 0; i < nx; ++i) o[t * stride + i] = count[size_t(i)] >= need;
        }
      }
    }
    mark.swap(out);
  }
  return mark;
}

}  // namespace

std::vector<std::uint8_t> dilate_cells(const CavityMask& mask, const std::vector<std::uint8_t>& mark, int radius) {
  return radius <= 0 ? mark : box_filter(mask, mark, radius, false);
}

std::vector<std::uint8_t> open_dry_cells(const CavityMask& mask, const std::vector<std::uint8_t>& dry, int radius) {
  if (radius <= 0) return dry;
  std::vector<std::uint8_t> opened = box_filter(mask, box_filter(mask, dry, radius, true), radius, false);
#pragma omp parallel for schedule(static) if (opened.size() > kParallelStream)
  for (size_t c = 0; c < opened.size(); ++c) opened[c] = opened[c] && dry[c];
  return opened;
}

DryLabels label_dry_regions(const CavityMask& mask, const std::vector<std::uint8_t>& dry, int radius) {
  DryLabels out;
  out.core = open_dry_cells(mask, dry, radius);
  out.label = label_components(mask, out.core, &out.cores);
  std::vector<Index> front;
  for (Index c = 0; c < mask.n_cells(); ++c)
    if (out.label[size_t(c)] >= 0) front.push_back(c);
  const int nx = mask.cells[0], ny = mask.cells[1], nz = mask.cells[2];
  std::vector<Index> next;
  while (!front.empty()) {
    next.clear();
    for (Index c : front) {
      const auto [i, j, k] = mask.ijk(c);
      auto visit = [&](int a, int b, int e) {
        if (a < 0 || b < 0 || e < 0 || a >= nx || b >= ny || e >= nz) return;
        const Index m = mask.index(a, b, e);
        if (!dry[size_t(m)] || out.label[size_t(m)] >= 0) return;
        out.label[size_t(m)] = out.label[size_t(c)];
        next.push_back(m);
      };
      visit(i - 1, j, k), visit(i + 1, j, k), visit(i, j - 1, k), visit(i, j + 1, k);
      if (nz > 1) visit(i, j, k - 1), visit(i, j, k + 1);
    }
    std::sort(next.begin(), next.end());
    front.swap(next);
  }
  // The rest: dry cells with no core within reach, regions of their own.
  std::vector<std::uint8_t> rest(dry.size(), 0);
  for (size_t c = 0; c < dry.size(); ++c) rest[c] = dry[c] && out.label[c] < 0;
  int more = 0;
  const std::vector<int> extra = label_components(mask, rest, &more);
  for (size_t c = 0; c < dry.size(); ++c)
    if (extra[c] >= 0) out.label[c] = out.cores + extra[c];
  out.count = out.cores + more;
  return out;
}

}  // namespace ladle
