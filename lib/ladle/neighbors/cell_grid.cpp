// SPDX-License-Identifier: MIT
#include "ladle/neighbors/cell_grid.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ladle {

void CellGrid::configure(const Vec3& lo, const Vec3& hi, double cell_size, int dimension, int periodic_axis,
                         int reach) {
  // BallSpans holds the rows of a reach of at most 2 (every grid of the solver has 1 or 2).
  if (reach < 1 || reach > 2) throw std::invalid_argument("CellGrid: the stencil's reach must be 1 or 2");
  dimension_ = dimension;
  reach_ = reach;
  periodic_axis_ = periodic_axis;
  lo_ = lo;
  cell_size_ = cell_size;
  for (int a = 0; a < 3; ++a) {
    if (a >= dimension) {
      dims_[static_cast<size_t>(a)] = 1;
      continue;
    }
    double extent = hi[a] - lo[a];
    if (a == periodic_axis) {
      // The period must hold a whole number of cells, each at least the support.
      int n = std::max(1, int(std::floor(extent / cell_size)));
      if (n < 2 * reach + 1) throw std::invalid_argument("periodic length shorter than three kernel supports");
      dims_[static_cast<size_t>(a)] = n;
      period_ = extent;
    } else {
      dims_[static_cast<size_t>(a)] = std::max(1, int(std::ceil(extent / cell_size)));
    }
  }
  if (periodic_axis >= 0) cell_size_ = cell_size;  // other axes keep the support size
  inv_cell_ = 1.0 / cell_size_;
  start_.assign(static_cast<size_t>(n_cells()) + 1, 0);
}

void CellGrid::mark_stencils_with_particles() {
  // The stencil is a box of reach cells each way, so its marks are the occupied cells dilated
  // by reach along each axis in turn (separable; OR is idempotent, so a small periodic axis
  // that wraps onto itself needs no care): a few byte passes over the grid, which the
  // compiler vectorises, instead of (2 reach + 1)^(d-1) row fills per occupied cell.
  const int nx = dims_[0], r = reach_;
  near_particles_.resize(static_cast<size_t>(n_cells()));
  std::uint8_t* m = near_particles_.data();
  // 1. Along x, straight from the cell starts.
  mark_scratch_.assign(static_cast<size_t>(nx + 2 * r), 0);
  std::uint8_t* line = mark_scratch_.data();
  const size_t w = size_t(nx), reach = size_t(r);
  for (size_t row = 0; row < size_t(n_cells()); row += w) {
    const std::uint32_t* st = start_.data() + row;
    for (size_t i = 0; i < w; ++i) line[reach + i] = st[i] != st[i + 1];
    for (size_t d = 0; d < reach; ++d) {
      line[d] = periodic_axis_ == 0 ? line[w + d] : 0;                  // left of x = 0
      line[reach + w + d] = periodic_axis_ == 0 ? line[reach + d] : 0;  // right of the last cell
    }
    std::uint8_t* out = m + row;
    std::copy_n(line, w, out);
    for (size_t d = 1; d <= 2 * reach; ++d)
      for (size_t i = 0; i < w; ++i) out[i] |= line[i + d];
  }
  // 2. Along y (blocks of one row) and z (blocks of one plane), in place: the blocks within
  // reach below the current one were overwritten already, so their old values are kept in a
  // ring of r blocks, and the first r blocks once more for a periodic wrap at the far end.
  for (int axis = 1; axis < dimension_; ++axis) {
    const size_t S = axis == 1 ? size_t(nx) : size_t(nx) * size_t(dims_[1]);
    const int L = dims_[axis];
    const int outer = axis == 1 ? dims_[2] : 1;
    const bool periodic = periodic_axis_ == axis;
    mark_scratch_.assign((2 * size_t(r) + 1) * S, 0);
    std::uint8_t* head = mark_scratch_.data();
    std::uint8_t* ring = head + size_t(r) * S;
    std::uint8_t* cur = ring + size_t(r) * S;
    for (int o = 0; o < outer; ++o) {
      std::uint8_t* base = m + size_t(o) * S * size_t(L);
      for (int l = 0; l < std::min(r, L); ++l) std::copy_n(base + size_t(l) * S, S, head + size_t(l) * S);
      for (int l = 0; l < L; ++l) {
        std::fill_n(cur, S, std::uint8_t{0});
        for (int dl = -r; dl <= r; ++dl) {
          int src = l + dl;
          if (src < 0 || src >= L) {
            if (!periodic) continue;
            src = (src + L) % L;
          }
          const std::uint8_t* old = src >= l ? base + size_t(src) * S
                                    : src >= l - r ? ring + size_t(src % r) * S
                                                   : head + size_t(src) * S;
          for (size_t c = 0; c < S; ++c) cur[c] |= old[c];
        }
        std::copy_n(base + size_t(l) * S, S, ring + size_t(l % r) * S);
        std::copy_n(cur, S, base + size_t(l) * S);
      }
    }
  }
}

void CellGrid::build(const std::vector<Vec3>& positions) {
  near_particles_.clear();
  const size_t n = positions.size();
  const size_t nc = static_cast<size_t>(n_cells());
  // An empty set again (the inlet grid of a run without gates, every step): the starts are
  // still all zero, and clearing them would cost a pass over every cell of the mold's box.
  if (n == 0 && order_.empty() && start_.size() == nc + 1 && start_[nc] == 0) return;
  cell_of_particle_.resize(n);
  start_.resize(nc + 1);
  order_.resize(n);
  // A stable counting sort, in parallel for large sets: each thread owns a contiguous range of
  // cells and sorts the particles that fall in it. Every thread reads all the particles' cells
  // (a sequential pass) but writes only its own cells' starts and its own slots of the order,
  // so the result is the serial sort's whatever the thread count. The cell ranges follow the
  // particles' cells at equal steps through the index range: the fluid was sorted by the last
  // step, so its threads get about equal numbers of particles.
  // The cell starts serve as the insertion cursors (no second per-cell array: 4 bytes a cell
  // per grid, and a solver has four grids over the whole mold); after the scatter start_[c]
  // holds the end of cell c, and a shift within each range puts the starts back.
  const int* cells = cell_of_particle_.data();
#pragma omp parallel if (n > kParallelStream)
  {
    const int team = omp_get_num_threads(), thread = omp_get_thread_num();
#pragma omp for schedule(static)
    for (size_t i = 0; i < n; ++i) cell_of_particle_[i] = cell_of(positions[i]);
#pragma omp single
    {
      range_first_cell_.assign(size_t(team) + 1, 0);
      range_total_.assign(size_t(team) + 1, 0);
      range_first_cell_[size_t(team)] = nc;
      size_t lowest = 0;  // ranges must not go backwards where the particles are unsorted
      for (int t = 1; t < team; ++t) {
        const size_t sample = n * size_t(t) / size_t(team);
        lowest = std::max(lowest, sample < n ? size_t(cells[sample]) : nc);
        range_first_cell_[size_t(t)] = lowest;
      }
    }  // barrier
    const size_t c0 = range_first_cell_[size_t(thread)], c1 = range_first_cell_[size_t(thread) + 1];
    const auto in_range = [&](int c) { return size_t(c) >= c0 && size_t(c) < c1; };
    // Counts of cell c in start_[c + 1], then prefix sums local to the range.
    for (size_t c = c0; c < c1; ++c) start_[c + 1] = 0;
    for (size_t i = 0; i < n; ++i)
      if (in_range(cells[i])) ++start_[static_cast<size_t>(cells[i]) + 1];
    for (size_t c = c0 + 1; c < c1; ++c) start_[c + 1] += start_[c];
    range_total_[size_t(thread) + 1] = c1 > c0 ? start_[c1] : 0;
#pragma omp barrier
    std::uint32_t offset = 0;
    for (int t = 0; t < thread; ++t) offset += range_total_[size_t(t) + 1];
    // Each thread writes the starts (c0, c1]; start_[c0], the range's first cursor, is the end
    // of the last non-empty range before it (the same value, offset), or start_[0].
    for (size_t c = c0; c < c1; ++c) start_[c + 1] += offset;
    if (thread == 0) start_[0] = 0;
#pragma omp barrier
    for (size_t i = 0; i < n; ++i)
      if (in_range(cells[i])) order_[start_[static_cast<size_t>(cells[i])]++] = static_cast<std::uint32_t>(i);
    for (size_t c = c1; c-- > c0 + 1;) start_[c] = start_[c - 1];
    if (c1 > c0) start_[c0] = offset;
  }
  // start_[nc] = n: the last range always holds cells (its first cell is some particle's, < nc).
}

}  // namespace ladle
