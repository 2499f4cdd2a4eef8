// SPDX-License-Identifier: MIT
// The cell-linked list finds exactly the pairs a brute-force search finds, in 2D, 3D and with
// a periodic axis.
#include <gtest/gtest.h>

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
