// SPDX-License-Identifier: MIT
#include "ladle/voids/cavity_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <omp.h>

#include "ladle/core/error.hpp"
#include "ladle/kernels/cubic_spline.hpp"

namespace ladle {

Vec3 CavityMask::centre(Index c) const {
  auto [i, j, k] = ijk(c);
  return centre(i, j, k);
}

Index CavityMask::cavity_cells() const {
  Index n = 0;
  for (auto v : inside) n += v ? 1 : 0;
  return n;
}

bool CavityMask::on_border(int i, int j, int k) const {
  if (i == 0 || j == 0 || i == cells[0] - 1 || j == cells[1] - 1) return true;
  return dimension == 3 && (k == 0 || k == cells[2] - 1);
}

CavityMask cavity_mask_from_grid(const ImageGrid& grid, int dimension, const std::string& file) {
  const PointField* f = grid.find("cavity");
  if (!f) throw InputError(file, "cell field 'cavity'", "is missing (not a cavity.vti from ladle-mesh?)");
  if (f->components != 1 || Index(f->values.size()) != grid.n_cells())
    throw InputError(file, "cell field 'cavity'", "has the wrong size");
  if (dimension == 2 && grid.cells[2] != 1)
    throw InputError(file, "", "the case is 2D but the cavity grid has " + std::to_string(grid.cells[2]) + " cells along z");
  if (grid.n_cells() > Index(std::numeric_limits<int>::max()))
    throw InputError(file, "cavity grid", std::to_string(grid.n_cells()) +
                     " cells, more than the void labels count (2^31 - 1): mesh with a larger dx");
  CavityMask m;
  m.origin = grid.origin;
  m.spacing = grid.spacing;
  m.cells = grid.cells;
  m.dimension = dimension;
  m.inside.resize(f->values.size());
  for (size_t c = 0; c < f->values.size(); ++c) m.inside[c] = f->values[c] > 0.5 ? 1 : 0;
  if (const PointField* d = grid.find("signed_distance"); d && d->components == 1 && d->values.size() == f->values.size())
    m.distance.assign(d->values.begin(), d->values.end());
  if (m.cavity_cells() == 0) throw InputError(file, "cell field 'cavity'", "has no cavity cell");
  return m;
}

CavityMask box_cavity(const Vec3& lo, const Vec3& hi, Real spacing, int dimension) {
  CavityMask m;
  m.dimension = dimension;
  m.spacing = spacing;
  m.origin = lo;
  for (int a = 0; a < 3; ++a) m.cells[a] = std::max(1, int(std::lround((hi[a] - lo[a]) / spacing)));
  if (dimension == 2) {
    m.cells[2] = 1;
    m.origin.z() = -0.5 * spacing;
  }
  m.inside.assign(size_t(m.n_cells()), 1);
  return m;
}

std::vector<float> colour_field(const CavityMask& mask, std::span<const Vec3> x, std::span<const Real> volume, Real h) {
  std::vector<float> colour(size_t(mask.n_cells()), 0.0f);
  const int d = mask.dimension;
  const size_t np = x.size();
  if (np == 0) return colour;
  // Cell list over the points, bins of size 2h (the kernel support).
  const Real bin = 2.0 * h;
  Vec3 lo = x[0], hi = lo;
  for (const Vec3& p : x) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  std::array<Index, 3> nb = {1, 1, 1};
  for (int a = 0; a < d; ++a) nb[a] = std::max<Index>(1, Index(std::floor((hi[a] - lo[a]) / bin)) + 1);
  auto bin_of = [&](const Vec3& p, int a) { return floor_index((p[a] - lo[a]) / bin); };
  const Index nbins = nb[0] * nb[1] * nb[2];
  std::vector<Index> start(size_t(nbins + 1), 0);
  std::vector<Index> bin_index(np);
  for (size_t n = 0; n < np; ++n) {
    Index b = 0;
    for (int a = d - 1; a >= 0; --a) b = b * nb[a] + std::clamp<Index>(bin_of(x[n], a), 0, nb[a] - 1);
    bin_index[n] = b;
    ++start[size_t(b + 1)];
  }
  for (Index b = 0; b < nbins; ++b) start[size_t(b + 1)] += start[size_t(b)];
  // The points and volumes copied in bin order: the cells read them contiguously.
  std::vector<Vec3> xs(np);
  std::vector<Real> vs(np);
  {
    std::vector<Index> fillp(start.begin(), start.end() - 1);
    for (size_t n = 0; n < np; ++n) {
      const size_t s = size_t(fillp[size_t(bin_index[n])]++);
      xs[s] = x[n];
      vs[s] = volume[n];
    }
  }
  // Each point adds its kernel to the cells within 2h. Summed per cell in the points' bin order,
  // which is the order in which a cell gathering from the 3^d bins around it would meet them,
  // so the sums do not depend on the thread count. A thread owns a slab of cells along the last
  // axis and takes the points that reach it. (A point reaches about (4h/spacing)^d cells; a
  // gather over the bins tests (6h/dx)^d points per cell, several times as many pairs.)
  const Real support2 = bin * bin;
  const CubicSpline kernel(h, d);
  const Index ncell = mask.n_cells();
  std::vector<double> sum(size_t(ncell), 0.0);
  const int slab_axis = d - 1;
  const Real inv = 1.0 / mask.spacing;
  // Cells [first, last] along axis a whose centres may lie within 2h of coordinate u (one cell
  // of margin; the distance test decides).
  auto cell_range = [&](Real u, int a) {
    const Real t = (u - mask.origin[a]) * inv - 0.5;
    const Index first = std::max<Index>(0, floor_index(t - bin * inv) - 1);
    const Index last = std::min<Index>(mask.cells[a] - 1, floor_index(t + bin * inv) + 1);
    return std::pair<Index, Index>{first, last};
  };
#pragma omp parallel
  {
    const int team = omp_get_num_threads(), thread = omp_get_thread_num();
    std::vector<Real> cavity;  // a row's cavity flags
    // The slabs hold equal shares of the points (the points are in bin order, the last axis
    // slowest), not of the cells: a mold fills from the bottom, and equal slabs of cells left
    // one thread all the metal.
    // (Within a bin the coordinate is not sorted: the running maximum keeps the slabs apart.)
    Index slab0 = 0, slab1 = -1;
    for (int t = 1; t <= team; ++t) {
      Index end = mask.cells[slab_axis];
      if (t < team) {
        const Real u = (xs[np * size_t(t) / size_t(team)][slab_axis] - mask.origin[slab_axis]) * inv;
        end = std::clamp<Index>(floor_index(u), slab1 + 1, mask.cells[slab_axis]);
      }
      if (t - 1 == thread) slab0 = slab1 + 1;
      slab1 = std::max(slab1, end - 1);
      if (t - 1 == thread) break;
    }
    for (size_t s = 0; s < np; ++s) {
      const Vec3& p = xs[s];
      auto [k0, k1] = d == 3 ? cell_range(p.z(), 2) : std::pair<Index, Index>{0, 0};
      auto [j0, j1] = cell_range(p.y(), 1);
      Index& t0 = d == 3 ? k0 : j0;
      Index& t1 = d == 3 ? k1 : j1;
      t0 = std::max(t0, slab0);
      t1 = std::min(t1, slab1);
      if (t0 > t1) continue;
      const auto [i0, i1] = cell_range(p.x(), 0);
      const Real t = (p.x() - mask.origin.x()) * inv - 0.5;  // p along x, in cells
      for (Index k = k0; k <= k1; ++k)
        for (Index j = j0; j <= j1; ++j) {
          // The row's cells within 2h: its chord, one cell of margin (the distance test decides).
          const Vec3 row = mask.centre(0, int(j), int(k)) - p;
          // r^2 summed as Eigen's squaredNorm sums it, (x^2 + y^2) + z^2, so that the colour is
          // the same to the bit as a per-cell distance.
          const Real y2 = row.y() * row.y(), z2 = d == 3 ? row.z() * row.z() : 0.0;
          const Real across2 = y2 + z2;
          if (across2 >= support2) continue;
          const Real half = std::sqrt(support2 - across2) * inv;
          const Index first = std::max(i0, floor_index(t - half) - 1), last = std::min(i1, floor_index(t + half) + 1);
          // No branch in the row (a cell outside the cavity or the support adds an exact +0, so
          // the sums are those of a test per cell): the loop vectorises.
          // (The cavity flags as doubles first: a byte load in the loop would make GCC take
          // 16 cells a pass, more than a row holds.)
          const Index c0 = mask.index(0, int(j), int(k)) + first;
          const int span = int(last - first) + 1;
          if (span <= 0) continue;
          if (Index(cavity.size()) < span) cavity.resize(size_t(span));
          for (int i = 0; i < span; ++i) cavity[size_t(i)] = mask.inside[size_t(c0 + i)] != 0 ? 1.0 : 0.0;
          const Real* in_cavity = cavity.data();
          double* row_sum = sum.data() + c0;
          const Real vol = vs[s];
          const Real ox = mask.origin.x(), spacing = mask.spacing, px = p.x(), i0r = Real(first);
#pragma omp simd
          for (int i = 0; i < span; ++i) {
            const Real rx = ox + spacing * ((i0r + Real(i)) + 0.5) - px;
            const Real r2 = (rx * rx + y2) + z2;
            const Real w = kernel.w_selected(std::sqrt(r2));
            row_sum[i] += vol * w * (in_cavity[i] * Real(r2 < support2));
          }
        }
    }
  }
#pragma omp parallel for schedule(static) if (ncell > Index(kParallelStream))
  for (Index c = 0; c < ncell; ++c) colour[size_t(c)] = float(sum[size_t(c)]);
  return colour;
}

std::vector<float> reference_colour(const CavityMask& mask, Real h) {
  const Index n = mask.n_cells();
  std::vector<float> ref(static_cast<size_t>(n), 0.0f);
  const int d = mask.dimension;
  const int reach = int(std::ceil(2.0 * h / mask.spacing));
  const Real far = 2.0 * h + mask.spacing;
  const Real vol = mask.cell_volume();
  const bool have_distance = Index(mask.distance.size()) == n;
  const CubicSpline kernel(h, d);
  // Kernel weights of the cell offsets inside the support, computed once.
  struct Offset {
    int di, dj, dk;
    double w;
  };
  std::vector<Offset> stencil;
  const int kr = d == 3 ? reach : 0;
  for (int dk = -kr; dk <= kr; ++dk)
    for (int dj = -reach; dj <= reach; ++dj)
      for (int di = -reach; di <= reach; ++di) {
        const double w = vol * kernel.w(mask.spacing * std::sqrt(Real(di * di + dj * dj + dk * dk)));
        if (w > 0) stencil.push_back({di, dj, dk, w});
      }
#pragma omp parallel for schedule(dynamic, 256)
  for (Index c = 0; c < n; ++c) {
    if (!mask.inside[size_t(c)]) continue;
    if (have_distance && mask.distance[size_t(c)] > far) {
      ref[size_t(c)] = 1.0f;
      continue;
    }
    auto [i, j, k] = mask.ijk(c);
    double sum = 0;
    for (const auto& st : stencil) {
      const int a = i + st.di, b = j + st.dj, e = k + st.dk;
      if (a < 0 || b < 0 || e < 0 || a >= mask.cells[0] || b >= mask.cells[1] || e >= mask.cells[2]) continue;
      if (mask.inside[size_t(mask.index(a, b, e))]) sum += st.w;
    }
    ref[size_t(c)] = float(sum);
  }
  return ref;
}

std::vector<std::uint8_t> wet_cells(const CavityMask& mask, const std::vector<float>& colour, Real threshold,
                                    const std::vector<float>* reference) {
  std::vector<std::uint8_t> wet(colour.size(), 0);
#pragma omp parallel for schedule(static) if (colour.size() > kParallelStream)
  for (size_t c = 0; c < colour.size(); ++c) {
    if (!mask.inside[c]) continue;
    Real v = colour[c];
    // Only ever raise the colour near walls (reference < 1); the bulk keeps the plain criterion.
    if (reference && (*reference)[c] > 0.05f && (*reference)[c] < 1.0f) v /= (*reference)[c];
    wet[c] = v > threshold ? 1 : 0;
  }
  return wet;
}

}  // namespace ladle
