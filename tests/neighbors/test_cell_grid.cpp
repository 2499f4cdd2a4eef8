// SPDX-License-Identifier: MIT
// The cell-linked list finds exactly the pairs a brute-force search finds, in 2D, 3D and with
// a periodic axis.
#include <gtest/gtest.h>
#include <omp.h>

#include <random>
#include <set>

#include "ladle/neighbors/cell_grid.hpp"

using namespace ladle;

namespace {
void compare_with_brute_force(int dim, int periodic_axis) {
  std::mt19937 rng(42 + dim + periodic_axis);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double radius = 0.08;
  std::vector<Vec3> x(1500);
  for (auto& p : x) p = Vec3(u(rng), u(rng), dim == 3 ? u(rng) : 0.0);
  CellGrid grid;
  grid.configure(Vec3(0, 0, dim == 3 ? 0 : -radius), Vec3(1, 1, dim == 3 ? 1 : radius), radius, dim, periodic_axis);
  grid.build(x);
  size_t total = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    std::set<uint32_t> found, expected;
    grid.for_each_candidate(x[i], [&](uint32_t j) {
      Vec3 d = x[i] - x[j];
      grid.wrap_displacement(d);
      if (d.norm() < radius) found.insert(j);
    });
    for (size_t j = 0; j < x.size(); ++j) {
      Vec3 d = x[i] - x[j];
      if (periodic_axis >= 0) {
        double& c = d[periodic_axis];
        c -= std::round(c);
      }
      if (d.norm() < radius) expected.insert(uint32_t(j));
    }
    ASSERT_EQ(found, expected) << "particle " << i;
    total += found.size();
  }
  EXPECT_GT(total, x.size() * 2);
}
}  // namespace

TEST(CellGrid, MatchesBruteForce2D) { compare_with_brute_force(2, -1); }
TEST(CellGrid, MatchesBruteForce3D) { compare_with_brute_force(3, -1); }
TEST(CellGrid, MatchesBruteForcePeriodic) { compare_with_brute_force(2, 0); }

TEST(CellGrid, CountingSortIsCellOrdered) {
  CellGrid grid;
  grid.configure(Vec3(0, 0, -1), Vec3(4, 4, 1), 1.0, 2);
  std::vector<Vec3> x{{3.5, 3.5, 0}, {0.5, 0.5, 0}, {1.5, 0.5, 0}, {0.2, 0.1, 0}};
  grid.build(x);
  EXPECT_EQ(grid.order(), (std::vector<uint32_t>{1, 3, 2, 0}));
  EXPECT_EQ(grid.cell_end(0) - grid.cell_begin(0), 2u);
}

// Above kParallelStream points the counting sort runs on the thread count's cell ranges; it
// must give the serial sort's order and starts (stable: a cell's particles by index) for
// unsorted points, for points sorted by cell (the fluid after a step) and with empty cells.
TEST(CellGrid, ParallelCountingSortIsTheSerialOne) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const size_t n = kParallelStream + 12345;
  std::vector<Vec3> x(n);
  // Points in the left 60 % of the box only, so that many cells (and a whole range) are empty.
  for (auto& p : x) p = Vec3(0.6 * u(rng), u(rng), 0.0);
  auto sort_with = [&](int threads, const std::vector<Vec3>& points) {
    CellGrid grid;
    grid.configure(Vec3(0, 0, -0.01), Vec3(1, 1, 0.01), 0.01, 2);
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    grid.build(points);
    grid.build(points);  // again on the same grid: no state left from the first build
    omp_set_num_threads(saved);
    std::vector<std::uint32_t> starts;
    for (int c = 0; c <= grid.n_cells(); ++c) starts.push_back(c < grid.n_cells() ? grid.cell_begin(c) : grid.cell_end(c - 1));
    return std::make_pair(grid.order(), starts);
  };
  for (int pass = 0; pass < 2; ++pass) {
    const auto one = sort_with(1, x);
    for (int threads : {2, 3}) {
      const auto many = sort_with(threads, x);
      EXPECT_EQ(many.first, one.first) << threads << " threads, pass " << pass;
      EXPECT_EQ(many.second, one.second) << threads << " threads, pass " << pass;
    }
    // The order is stable and by cell.
    CellGrid grid;
    grid.configure(Vec3(0, 0, -0.01), Vec3(1, 1, 0.01), 0.01, 2);
    for (int c = 0; c < grid.n_cells(); ++c)
      for (std::uint32_t k = one.second[size_t(c)]; k < one.second[size_t(c) + 1]; ++k) {
        ASSERT_EQ(grid.cell_of(x[one.first[k]]), c);
        if (k > one.second[size_t(c)]) {
          ASSERT_LT(one.first[k - 1], one.first[k]);
        }
      }
    // Second pass: the points in cell order, as the fluid is after a step's permute.
    std::vector<Vec3> sorted(n);
    for (size_t k = 0; k < n; ++k) sorted[k] = x[one.first[k]];
    x.swap(sorted);
  }
}

// A unit box of 0.1 cells holding `count` random points.
struct RandomGrid {
  std::vector<Vec3> x;
  CellGrid grid;
  RandomGrid(int dim, int reach, int periodic_axis, size_t count, unsigned seed) : x(count) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (auto& p : x) p = Vec3(u(rng), u(rng), dim == 3 ? u(rng) : 0.0);
    const double cell = 0.1;
    grid.configure(Vec3(0, 0, dim == 3 ? 0 : -cell), Vec3(1, 1, dim == 3 ? 1 : cell), cell, dim, periodic_axis, reach);
    grid.build(x);
  }
};

// The row ranges that the rate loops and the ghost update walk visit the same slots, in the
// same order, as the cell-by-cell stencil (so sums keep their order), at both reaches, with
// and without a periodic axis (x, whose rows split at the seam, and y).
TEST(CellGrid, StencilRangesVisitTheStencilsSlotsInOrder) {
  for (int dim : {2, 3})
    for (int reach : {1, 2})
      for (int periodic_axis : {-1, 0, 1}) {
        RandomGrid rg(dim, reach, periodic_axis, 800, unsigned(7 + dim + 3 * reach + periodic_axis));
        const CellGrid& grid = rg.grid;
        // Query points across the whole box, the seams and corners included.
        for (double qx = 0.01; qx < 1.0; qx += 0.07)
          for (double qy = 0.02; qy < 1.0; qy += 0.09) {
            const Vec3 q(qx, qy, dim == 3 ? 0.5 * qx + 0.3 * qy : 0.0);
            std::vector<uint32_t> by_cell, by_range;
            grid.for_each_stencil_cell(q, [&](int c) {
              for (uint32_t s = grid.cell_begin(c); s < grid.cell_end(c); ++s) by_cell.push_back(s);
            });
            uint32_t last_end = 0;
            bool first = true;
            grid.for_each_stencil_range(q, [&](uint32_t b, uint32_t e) {
              EXPECT_LT(b, e);
              if (!first) {
                EXPECT_NE(b, last_end) << "adjacent ranges should come merged";
              }
              first = false;
              last_end = e;
              for (uint32_t s = b; s < e; ++s) by_range.push_back(s);
            });
            ASSERT_EQ(by_range, by_cell) << "dim " << dim << " reach " << reach << " periodic " << periodic_axis
                                         << " at (" << qx << ", " << qy << ")";
          }
      }
}

// The ball-clipped ranges (issue 18) keep every particle of the stencil within the radius, in
// the stencil's order, and drop only particles beyond it: at both reaches (radius = reach
// cells), with points inside and outside the box (a point outside is clamped into a border
// cell; so are some particles here), and with fewer candidates than the whole stencil.
TEST(CellGrid, BallRangesKeepEveryNeighbourInOrder) {
  for (int dim : {2, 3})
    for (int reach : {1, 2}) {
      RandomGrid rg(dim, reach, -1, 900, unsigned(31 + dim + reach));
      // Particles outside the box, clamped into the border cells.
      rg.x[0] = Vec3(-0.05, 0.5, dim == 3 ? 0.5 : 0.0);
      rg.x[1] = Vec3(0.5, 1.04, dim == 3 ? -0.03 : 0.0);
      rg.x[2] = Vec3(1.02, -0.01, dim == 3 ? 1.05 : 0.0);
      rg.grid.build(rg.x);
      const CellGrid& grid = rg.grid;
      const double radius = reach * grid.cell_size();
      size_t stencil_total = 0, ball_total = 0;
      for (double qx = -0.04; qx < 1.05; qx += 0.061)
        for (double qy = -0.03; qy < 1.05; qy += 0.083) {
          const Vec3 q(qx, qy, dim == 3 ? 1.1 * qx - 0.05 : 0.0);
          std::vector<uint32_t> near_in_stencil, ball;
          grid.for_each_stencil_range(q, [&](uint32_t b, uint32_t e) {
            stencil_total += e - b;
            for (uint32_t s = b; s < e; ++s)
              if ((rg.x[grid.order()[s]] - q).norm() < radius) near_in_stencil.push_back(s);
          });
          grid.for_each_ball_range_of(grid.coords_of(q), q, radius, [&](uint32_t b, uint32_t e) {
            ball_total += e - b;
            for (uint32_t s = b; s < e; ++s)
              if ((rg.x[grid.order()[s]] - q).norm() < radius) ball.push_back(s);
          });
          ASSERT_EQ(ball, near_in_stencil) << "dim " << dim << " reach " << reach << " at (" << qx << ", " << qy << ")";
        }
      EXPECT_LT(double(ball_total), 0.9 * double(stencil_total)) << "dim " << dim << " reach " << reach;
    }
}

// The stencil marks the ghost update uses to skip dry ghosts are exact: a query's stencil is
// marked if and only if it holds a particle (2D and 3D, both reaches, periodic x, y and z).
TEST(CellGrid, StencilMarksAreExact) {
  for (int dim : {2, 3})
    for (int reach : {1, 2})
      for (int periodic_axis : {-1, 0, 1, 2}) {
        if (periodic_axis >= dim) continue;
        // A sparse cloud: most stencils empty.
        RandomGrid rg(dim, reach, periodic_axis, 12, unsigned(11 + dim + 3 * reach + periodic_axis));
        CellGrid& grid = rg.grid;
        grid.mark_stencils_with_particles();
        size_t marked = 0, queries = 0;
        for (double qx = 0.01; qx < 1.0; qx += 0.05)
          for (double qy = 0.02; qy < 1.0; qy += 0.05) {
            const Vec3 q(qx, qy, dim == 3 ? 0.5 * qx + 0.3 * qy : 0.0);
            bool holds = false;
            grid.for_each_stencil_cell(q, [&](int c) { holds = holds || grid.cell_end(c) > grid.cell_begin(c); });
            ASSERT_EQ(grid.stencil_may_hold_particles(q), holds)
                << "dim " << dim << " reach " << reach << " periodic " << periodic_axis << " at (" << qx << ", "
                << qy << ")";
            marked += holds;
            ++queries;
          }
        EXPECT_GT(marked, 0u);
        EXPECT_LT(marked, queries);
      }
}
