// SPDX-License-Identifier: MIT
#pragma once
/// Cell-linked list (section 2.5 of the seed paper): square/cubic cells of the kernel's support
/// size (2h for Eq. (3)), filled by a counting sort. Neighbours of a point are searched in the
/// 3^d cells around it, visited in memory order. Only cells that hold particles cost anything:
/// the fluid grid holds fluid only, so the cost follows the fluid, not the mold's size.
///
/// A periodic axis wraps cells and displacements (minimum image).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "ladle/core/types.hpp"

namespace ladle {

class CellGrid {
 public:
  /// Cells of size `cell_size` covering [lo, hi] (run coordinates); `dimension` 2 or 3.
  /// `periodic_axis` (-1 none) wraps with period hi - lo along that axis.
  /// `reach` is the stencil's half width in cells: 1 for cells of the search radius, 2 for
  /// half-size cells (fewer candidates per real neighbour).
  void configure(const Vec3& lo, const Vec3& hi, double cell_size, int dimension, int periodic_axis = -1,
                 int reach = 1);

  /// Counting sort of `positions` into cells. Afterwards `order()` lists particle indices
  /// cell by cell; `cell_begin(c)`..`cell_end(c)` index into it. Points outside the box are
  /// clamped into the border cells (they still find their neighbours).
  void build(const std::vector<Vec3>& positions);

  // Inline, forced: called per target and source in every neighbour loop (8 % of a 2D fill's
  // time as an out-of-line call; GCC stopped inlining it into the rate loop once the solver
  // had one more caller, and the 2D benchmark's rates took 15 % longer).
  [[gnu::always_inline]] int cell_of(const Vec3& p) const {
    const auto c = coords_of(p);
    return cell_index(c[0], c[1], c[2]);
  }
  [[gnu::always_inline]] std::array<int, 3> coords_of(const Vec3& p) const {
    std::array<int, 3> c{0, 0, 0};
    for (int a = 0; a < dimension_; ++a) {
      const size_t ua = static_cast<size_t>(a);
      const double s = a == periodic_axis_ ? (p[a] - lo_[a]) * (dims_[ua] / period_) : (p[a] - lo_[a]) * inv_cell_;
      const int i = int(std::floor(s));
      c[ua] = i < 0 ? 0 : (i >= dims_[ua] ? dims_[ua] - 1 : i);
    }
    return c;
  }
  int cell_index(int i, int j, int k) const { return (k * dims_[1] + j) * dims_[0] + i; }
  int cell_index(const std::array<int, 3>& c) const { return cell_index(c[0], c[1], c[2]); }
  /// The inverse of cell_index.
  std::array<int, 3> coords_of_cell(int cell) const {
    const int nxy = dims_[0] * dims_[1];
    return {cell % dims_[0], (cell % nxy) / dims_[0], cell / nxy};
  }
  /// Whether `o` divides space into the same cells (its coords_of agrees for every point; the
  /// reach may differ): a loop over several such grids computes a point's cell once.
  bool same_cells(const CellGrid& o) const {
    return dimension_ == o.dimension_ && dims_ == o.dims_ && lo_ == o.lo_ && inv_cell_ == o.inv_cell_ &&
           periodic_axis_ == o.periodic_axis_ && period_ == o.period_;
  }
  const std::array<int, 3>& dims() const { return dims_; }
  int n_cells() const { return dims_[0] * dims_[1] * dims_[2]; }
  std::uint32_t cell_begin(int c) const { return start_[static_cast<size_t>(c)]; }
  std::uint32_t cell_end(int c) const { return start_[static_cast<size_t>(c) + 1]; }
  const std::vector<std::uint32_t>& order() const { return order_; }
  /// After the particles were reordered by `order()`, the order is the identity and the cell
  /// starts stay valid: this records that without a second sort.
  void set_identity_order() {
    for (size_t k = 0; k < order_.size(); ++k) order_[k] = static_cast<std::uint32_t>(k);
  }
  int reach() const { return reach_; }
  /// Bytes held (capacities of the cell starts, the order and the per-particle cells).
  size_t memory_bytes() const {
    return (start_.capacity() + order_.capacity()) * sizeof(std::uint32_t) +
           cell_of_particle_.capacity() * sizeof(int) + near_particles_.capacity() +
           mark_scratch_.capacity();
  }
  double cell_size() const { return cell_size_; }
  /// The lower and upper corner of cell `cell` (a periodic axis's cells fill its period; in 2D
  /// the z extent is that of the configured box).
  void cell_box(int cell, Vec3& lower, Vec3& upper) const {
    const std::array<int, 3> c = coords_of_cell(cell);
    lower = upper = lo_;
    for (int a = 0; a < dimension_; ++a) {
      const double size = a == periodic_axis_ ? period_ / dims_[static_cast<size_t>(a)] : cell_size_;
      lower[a] = lo_[a] + c[static_cast<size_t>(a)] * size;
      upper[a] = lower[a] + size;
    }
  }
  int periodic_axis() const { return periodic_axis_; }
  double period() const { return period_; }

  /// Applies the minimum-image convention to a displacement along the periodic axis.
  void wrap_displacement(Vec3& d) const {
    if (periodic_axis_ < 0) return;
    double& x = d[periodic_axis_];
    if (x > 0.5 * period_) x -= period_;
    else if (x < -0.5 * period_) x += period_;
  }
  /// Wraps a position into the periodic box.
  void wrap_position(Vec3& p) const {
    if (periodic_axis_ < 0) return;
    double& x = p[periodic_axis_];
    const double lo = lo_[periodic_axis_];
    while (x < lo) x += period_;
    while (x >= lo + period_) x -= period_;
  }

  /// After build(): marks each cell whose stencil holds a particle, so that a query far from
  /// every particle (most of a mold's ghosts early in a fill) is skipped with one lookup. Costs
  /// the occupied cells times the stencil, and a clear of the cell flags.
  void mark_stencils_with_particles();
  /// Whether the stencil of `p` may hold a particle: exact after mark_stencils_with_particles(),
  /// always true before it (build() forgets the marks).
  bool stencil_may_hold_particles(const Vec3& p) const { return stencil_may_hold_particles_at(cell_of(p)); }
  bool stencil_may_hold_particles_at(int cell) const {
    return near_particles_.empty() || near_particles_[static_cast<size_t>(cell)] != 0;
  }

  /// Calls f(cell) for each cell in the (2 reach + 1)^d stencil around `p`, in memory order.
  template <class F>
  void for_each_stencil_cell(const Vec3& p, F&& f) const {
    for_each_stencil_cell_around(coords_of(p), f);
  }

  /// The same around the cell with coordinates `c`.
  template <class F>
  void for_each_stencil_cell_around(const std::array<int, 3>& c, F&& f) const {
    for_each_stencil_row(c, [&](int row) {
      for (int di = -reach_; di <= reach_; ++di) {
        int i = c[0] + di;
        if (!wrap(i, 0)) continue;
        f(row + i);
      }
    });
  }

  /// Calls f(row) for each stencil row around the cell with coordinates `c` (the y and z
  /// offsets, wrapped or clipped), in memory order; row = the index of the row's cell at x = 0.
  template <class F>
  void for_each_stencil_row(const std::array<int, 3>& c, F&& f) const {
    const int r = reach_;
    const int kz0 = dimension_ == 3 ? -r : 0, kz1 = dimension_ == 3 ? r : 0;
    for (int dk = kz0; dk <= kz1; ++dk) {
      int k = c[2] + dk;
      if (!wrap(k, 2)) continue;
      for (int dj = -r; dj <= r; ++dj) {
        int j = c[1] + dj;
        if (!wrap(j, 1)) continue;
        f(cell_index(0, j, k));
      }
    }
  }

  /// Calls f(begin, end) for the slots [begin, end) of `order()` that hold the stencil's
  /// particles, in the order for_each_stencil_cell visits them. The cells of a stencil row are
  /// adjacent in memory, so a row is one range read from two cell starts (not one lookup per
  /// cell: 10 instead of 25 in 2D, 50 instead of 125 in 3D); rows that meet in memory come as
  /// one range, empty ones not at all. Where the order is the identity, the slots are the
  /// particle indices.
  template <class F>
  void for_each_stencil_range(const Vec3& p, F&& f) const {
    for_each_stencil_range_of(coords_of(p), f);
  }
  /// The same around the cell `cell` (for points whose cell is known: a ghost's detecting
  /// point, fixed for the run, is looked up once, not every step).
  template <class F>
  void for_each_stencil_range_at(int cell, F&& f) const {
    for_each_stencil_range_of(coords_of_cell(cell), f);
  }
  template <class F>
  void for_each_stencil_range_of(const std::array<int, 3>& c, F&& f) const {
    const RowSpan x = row_span(c[0]);
    RangeMerger<F> emit{f};
    auto cells = [&](int row, int lo, int hi) {
      emit(start_[static_cast<size_t>(row + lo)], start_[static_cast<size_t>(row + hi + 1)]);
    };
    for_each_stencil_row(c, [&](int row) {
      if (x.seam() && x.seam_first) cells(row, x.wrap_lo, x.wrap_hi);
      cells(row, x.i0, x.i1);
      if (x.seam() && !x.seam_first) cells(row, x.wrap_lo, x.wrap_hi);
    });
    emit.finish();
  }

  /// As for_each_stencil_range_of, but clipped to the cells that meet the ball of `radius`
  /// around `p` (whose cell is `c`): rows whose slab lies farther than `radius` from p are
  /// skipped, and each row keeps only the x cells within the ball's chord at the row's nearest
  /// distance. Every particle within `radius` of p is still visited, in the same order; with
  /// half-size cells and a 5^3 stencil the candidates per real neighbour fall from 3.6 to about
  /// 2.4 (issue 18). The border cells, which hold the clamped points outside the box, extend
  /// to infinity. A periodic grid takes the whole stencil.
  template <class F>
  void for_each_ball_range_of(const std::array<int, 3>& c, const Vec3& p, double radius, F&& f) const {
    if (periodic_axis_ >= 0) return for_each_stencil_range_of(c, f);
    BallSpans spans;
    ball_spans(c, p, radius, spans);
    for_each_span_range(spans, f);
  }
  /// The cells of a stencil row that meet a ball: [first, last], cell indices.
  struct CellSpan {
    int first, last;
  };
  /// At most one span per stencil row: (2 reach + 1)^2 rows in 3D, reach <= 2.
  struct BallSpans {
    std::array<CellSpan, 25> span;
    int count = 0;
  };
  /// The spans of for_each_ball_range_of (no periodic axis), computed once for every grid with
  /// the same cells (same_cells), whose ranges for_each_span_range then reads.
  /// A cell is kept when its slab distance from p, less a thousandth of a cell of margin
  /// against rounding, is within the ball: squared distances compared, so a target costs no
  /// square root or floor per row (ball_spans was a sixth of the 3D rate loop's time with a
  /// chord per row, issue 18). The margin never clips a cell that might hold a neighbour; a
  /// cell kept in excess only adds candidates, which the caller's distance test drops.
  void ball_spans(const std::array<int, 3>& c, const Vec3& p, double radius, BallSpans& out) const {
    const int R = reach_;  // a run-time reach: as a template constant the 3D step ran 6 % slower
    const RowSpan x = row_span(c[0]);
    const double r2 = radius * radius;
    const double margin = 1e-3 * cell_size_;
    // The distance from p to cell i's slab along `axis`; the border cells reach to infinity.
    auto reduced2 = [&](int i, int axis) {
      const size_t ua = static_cast<size_t>(axis);
      const double lower = lo_[axis] + i * cell_size_, upper = lower + cell_size_;
      const double below = i == 0 ? 0.0 : lower - p[axis], above = i == dims_[ua] - 1 ? 0.0 : p[axis] - upper;
      const double d = std::max(0.0, std::max(below, above) - margin);
      return d * d;
    };
    constexpr double kOutside = std::numeric_limits<double>::infinity();
    std::array<double, 5> ex2, ey2, ez2;  // by offset + R
    for (int m = -R; m <= R; ++m) {
      const size_t q = static_cast<size_t>(m + R);
      const int i = c[0] + m, j = c[1] + m, k = c[2] + m;
      ex2[q] = i >= x.i0 && i <= x.i1 ? reduced2(i, 0) : kOutside;
      ey2[q] = j >= 0 && j < dims_[1] ? reduced2(j, 1) : kOutside;
      ez2[q] = dimension_ != 3 ? (m == 0 ? 0.0 : kOutside) : k >= 0 && k < dims_[2] ? reduced2(k, 2) : kOutside;
    }
    int count = 0;
    for (int dk = -R; dk <= R; ++dk) {
      const double dz2 = ez2[static_cast<size_t>(dk + R)];
      if (dz2 > r2) continue;
      int row = cell_index(0, c[1] - R, c[2] + dk);
      for (int dj = -R; dj <= R; ++dj, row += dims_[0]) {
        const double rest = r2 - dz2 - ey2[static_cast<size_t>(dj + R)];
        if (rest < 0.0) continue;
        // The distances grow away from p's cell, so the kept cells are one run around it.
        int i0 = c[0], i1 = c[0];
        for (int m = 1; m <= R; ++m) {
          i0 -= ex2[static_cast<size_t>(R - m)] <= rest;
          i1 += ex2[static_cast<size_t>(R + m)] <= rest;
        }
        out.span[static_cast<size_t>(count++)] = CellSpan{row + i0, row + i1};
      }
    }
    out.count = count;
  }

  /// Calls f(begin, end) for the slots of the spans' cells, merged as for_each_stencil_range_of.
  template <class F>
  void for_each_span_range(const BallSpans& spans, F&& f) const {
    RangeMerger<F> emit{f};
    for (int q = 0; q < spans.count; ++q) {
      const CellSpan& cs = spans.span[static_cast<size_t>(q)];
      emit(start_[static_cast<size_t>(cs.first)], start_[static_cast<size_t>(cs.last + 1)]);
    }
    emit.finish();
  }
  /// Calls f(j) for every particle j in the stencil of `p` (candidates: test the distance).
  template <class F>
  void for_each_candidate(const Vec3& p, F&& f) const {
    for_each_stencil_cell(p, [&](int cell) {
      for (std::uint32_t s = start_[static_cast<size_t>(cell)], e = start_[static_cast<size_t>(cell) + 1]; s < e; ++s)
        f(order_[s]);
    });
  }

 private:
  /// Passes the ranges [b, e) of a stencil walk on to f, skipping empty ones and joining those
  /// that meet in memory; finish() passes the last.
  template <class F>
  struct RangeMerger {
    F& f;
    std::uint32_t b = 0, e = 0;
    void operator()(std::uint32_t rb, std::uint32_t re) {
      if (rb == re) return;
      if (rb == e) {
        e = re;
        return;
      }
      if (e > b) f(b, e);
      b = rb;
      e = re;
    }
    void finish() {
      if (e > b) f(b, e);
    }
  };
  /// The x cells of a stencil row around x cell i: [i0, i1], clamped to the grid, and where a
  /// periodic x wraps, a second interval [wrap_lo, wrap_hi] across the seam, which the stencil
  /// visits first when it lies left of x = 0.
  struct RowSpan {
    int i0, i1;
    int wrap_lo = 1, wrap_hi = 0;  // empty unless seam()
    bool seam_first = false;
    bool seam() const { return wrap_lo <= wrap_hi; }
  };
  RowSpan row_span(int i) const {
    RowSpan x{i - reach_, i + reach_};
    if (periodic_axis_ == 0 && x.i0 < 0) {
      x = RowSpan{0, x.i1, x.i0 + dims_[0], dims_[0] - 1, true};
    } else if (periodic_axis_ == 0 && x.i1 >= dims_[0]) {
      x = RowSpan{x.i0, dims_[0] - 1, 0, x.i1 - dims_[0], false};
    } else {
      x.i0 = x.i0 < 0 ? 0 : x.i0;
      x.i1 = x.i1 >= dims_[0] ? dims_[0] - 1 : x.i1;
    }
    return x;
  }

  bool wrap(int& i, int axis) const {
    if (i >= 0 && i < dims_[static_cast<size_t>(axis)]) return true;
    if (axis != periodic_axis_) return false;
    // With fewer than 3 cells the stencil would visit a cell twice; configure() prevents it.
    i = (i + dims_[static_cast<size_t>(axis)]) % dims_[static_cast<size_t>(axis)];
    return true;
  }

  Vec3 lo_ = Vec3::Zero();
  double cell_size_ = 1.0;
  double inv_cell_ = 1.0;
  int dimension_ = 3;
  int periodic_axis_ = -1;
  int reach_ = 1;
  double period_ = 0.0;
  std::array<int, 3> dims_ = {1, 1, 1};
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> order_;
  std::vector<int> cell_of_particle_;
  std::vector<std::uint8_t> near_particles_;  ///< per cell: its stencil holds a particle (empty: unknown)
  std::vector<std::uint8_t> mark_scratch_;    ///< mark_stencils_with_particles' line and ring buffers
  std::vector<size_t> range_first_cell_;      ///< build(): each thread's first cell (and the end)
  std::vector<std::uint32_t> range_total_;    ///< build(): particles in each thread's cells
};

}  // namespace ladle
