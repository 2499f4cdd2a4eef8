// SPDX-License-Identifier: MIT
#include "ladle/voids/regions.hpp"

#include <algorithm>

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
  const Index n = mask.n_cells();
  std::vector<int> label(size_t(n), -1);
  struct Cell {
    int i, j, k;
  };
  std::vector<Cell> stack;
  int next = 0;
  const int nx = mask.cells[0], ny = mask.cells[1], nz = mask.cells[2];
  for (int k0 = 0; k0 < nz; ++k0)
    for (int j0 = 0; j0 < ny; ++j0)
      for (int i0 = 0; i0 < nx; ++i0) {
        const Index seed = mask.index(i0, j0, k0);
        if (!select[size_t(seed)] || label[size_t(seed)] >= 0) continue;
        const int id = next++;
        label[size_t(seed)] = id;
        stack.push_back({i0, j0, k0});
        while (!stack.empty()) {
          const auto [i, j, k] = stack.back();
          stack.pop_back();
          auto visit = [&](int a, int b, int e) {
            if (a < 0 || b < 0 || e < 0 || a >= nx || b >= ny || e >= nz) return;
            const Index m = mask.index(a, b, e);
            if (select[size_t(m)] && label[size_t(m)] < 0) {
              label[size_t(m)] = id;
              stack.push_back({a, b, e});
            }
          };
          visit(i - 1, j, k), visit(i + 1, j, k), visit(i, j - 1, k), visit(i, j + 1, k);
          if (nz > 1) visit(i, j, k - 1), visit(i, j, k + 1);
        }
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
