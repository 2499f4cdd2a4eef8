// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "ladle/analysis/occupancy.hpp"
#include "ladle/core/error.hpp"
#include "ladle/voids/cavity_grid.hpp"
#include "synthetic.hpp"

using namespace ladle;
using namespace ladle::analysis;

TEST(CubicSpline, IntegratesToOneIn2DAnd3D) {
  const double h = 1.3, s = 0.05;
  double i2 = 0, i3 = 0;
  for (double x = -2.6; x <= 2.6; x += s)
    for (double y = -2.6; y <= 2.6; y += s) {
      i2 += s * s * cubic_spline(std::hypot(x, y), h, 2);
      for (double z = -2.6; z <= 2.6; z += 2 * s)
        i3 += s * s * 2 * s * cubic_spline(std::sqrt(x * x + y * y + z * z), h, 3);
    }
  EXPECT_NEAR(i2, 1.0, 2e-3);
  EXPECT_NEAR(i3, 1.0, 1e-2);
  EXPECT_EQ(cubic_spline(2.0 * h, h, 2), 0.0);
  EXPECT_NEAR(cubic_spline(0, h, 2), 15.0 / (7 * M_PI * h * h) * 2.0 / 3.0, 1e-12);
}

TEST(Occupancy, HalfFilledBoxIsHalfWithinOneCellRow) {
  const Real dx = 1e-3, h = 1.3 * dx;
  CavityMask m = box_cavity(Vec3(0, 0, 0), Vec3(0.04, 0.04, 0), dx / 2, 2);
  ASSERT_EQ(m.cells[0], 80);
  ASSERT_EQ(m.cells[1], 80);
  Particles p = test::lattice_2d(Vec3(0, 0, 0), Vec3(0.04, 0.02, 0), dx, 1000);
  const auto colour = colour_field(m, p, h);
  const auto ref = reference_colour(m, h);
  const auto wet = wet_cells(m, colour, 0.5, &ref);
  Index n = 0;
  for (auto w : wet) n += w;
  const double fraction = double(n) / double(m.cavity_cells());
  EXPECT_NEAR(fraction, 0.5, 1.0 / 80.0);
  // The mass check agrees.
  EXPECT_NEAR(p.fluid_mass() / 1000.0 / m.cavity_volume(), 0.5, 1e-9);
  // Wall correction: no dry film along the side walls or in the bottom corners.
  EXPECT_TRUE(wet[size_t(m.index(0, 0, 0))]);
  EXPECT_TRUE(wet[size_t(m.index(79, 10, 0))]);
  EXPECT_FALSE(wet[size_t(m.index(40, 60, 0))]);
  // Bulk colour is 1.
  EXPECT_NEAR(colour[size_t(m.index(40, 20, 0))], 1.0, 0.02);
}

TEST(Occupancy, MoldCellsAreNeverWet) {
  const Real dx = 1e-3;
  CavityMask m = box_cavity(Vec3(0, 0, 0), Vec3(0.01, 0.01, 0), dx / 2, 2);
  for (int i = 0; i < 10; ++i) m.inside[size_t(m.index(i, 5, 0))] = 0;
  Particles p = test::lattice_2d(Vec3(0, 0, 0), Vec3(0.01, 0.01, 0), dx, 1000);
  const auto wet = wet_cells(m, colour_field(m, p, 1.3 * dx));
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(wet[size_t(m.index(i, 5, 0))]);
  EXPECT_TRUE(wet[size_t(m.index(10, 10, 0))]);
}

TEST(Occupancy, MaskFromGridNeedsCavityField) {
  ImageGrid g;
  g.cells = {4, 4, 1};
  g.spacing = 0.5e-3;
  EXPECT_THROW(cavity_mask_from_grid(g, 2, "cavity.vti"), InputError);
  auto& f = g.add_field("cavity", 1, true);
  f.values.assign(16, 1.0);
  f.values[0] = 0;
  CavityMask m = cavity_mask_from_grid(g, 2, "cavity.vti");
  EXPECT_EQ(m.cavity_cells(), 15);
  EXPECT_DOUBLE_EQ(m.centre(0).z(), 0.0);
}

TEST(Occupancy, ThreeDimensionalBlock) {
  const Real dx = 1e-3, h = 1.3 * dx;
  CavityMask m = box_cavity(Vec3(0, 0, 0), Vec3(0.01, 0.01, 0.01), dx / 2, 3);
  Particles p;
  for (double z = 0.5 * dx; z < 0.01; z += dx)
    for (double y = 0.5 * dx; y < 0.005; y += dx)
      for (double x = 0.5 * dx; x < 0.01; x += dx) p.add(Vec3(x, y, z), 1000 * dx * dx * dx, 1000);
  const auto ref = reference_colour(m, h);
  const auto wet = wet_cells(m, colour_field(m, p, h), 0.5, &ref);
  Index n = 0;
  for (auto w : wet) n += w;
  EXPECT_NEAR(double(n) / double(m.cavity_cells()), 0.5, 1.0 / 20.0);
  EXPECT_TRUE(wet[size_t(m.index(0, 0, 0))]);  // corner
}

namespace {

/// The colour at every cavity cell by summing over every point (no bins): the reference for
/// colour_field's scattered sums.
std::vector<double> colour_by_all_points(const CavityMask& m, const std::vector<Vec3>& x, const std::vector<Real>& v,
                                         Real h) {
  std::vector<double> out(size_t(m.n_cells()), 0.0);
  for (Index c = 0; c < m.n_cells(); ++c) {
    if (!m.inside[size_t(c)]) continue;
    for (size_t s = 0; s < x.size(); ++s) {
      Vec3 r = m.centre(c) - x[s];
      if (m.dimension == 2) r.z() = 0;
      out[size_t(c)] += v[s] * cubic_spline(r.norm(), h, m.dimension);
    }
  }
  return out;
}

/// `bottom_heavy`: most points in a layer one bin deep at the bottom, as in a mold that fills
/// from below; the threads' slabs (equal shares of the points) then meet inside one bin.
void expect_colour_matches_all_points(int dimension, bool bottom_heavy = false) {
  const Real dx = 1e-3, h = 1.3 * dx;
  CavityMask m = box_cavity(Vec3(0, 0, 0), Vec3(0.012, 0.01, 0.008), dx / 2, dimension);
  for (int j = 0; j < m.cells[1]; ++j) m.inside[size_t(m.index(3, j, 0))] = 0;  // a mold wall
  std::vector<Vec3> x;
  std::vector<Real> v;
  std::mt19937 random(7);
  auto uniform = [&](Real a, Real b) { return std::uniform_real_distribution<Real>(a, b)(random); };
  for (int n = 0; n < (dimension == 2 ? 300 : 900); ++n) {
    // Some points past the grid's edges too: their kernels reach into it.
    // (The layer lies across the last axis, along which the threads' slabs are cut.)
    const bool low = bottom_heavy && n % 5 != 0;
    const Real px = uniform(-0.002, 0.014), py = low && dimension == 2 ? uniform(0.0, 0.002) : uniform(-0.002, 0.012);
    x.emplace_back(px, py, dimension == 2 ? 0.0 : low ? uniform(0.0, 0.002) : uniform(-0.002, 0.01));
    v.push_back(dimension == 2 ? dx * dx : dx * dx * dx);
  }
  const std::vector<double> expected = colour_by_all_points(m, x, v, h);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const std::vector<float> one = colour_field(m, x, v, h);
  omp_set_num_threads(3);
  const std::vector<float> three = colour_field(m, x, v, h);
  omp_set_num_threads(threads);
  Index compared = 0;
  for (Index c = 0; c < m.n_cells(); ++c) {
    ASSERT_EQ(one[size_t(c)], three[size_t(c)]) << "cell " << c << ": the sums depend on the thread count";
    if (!m.inside[size_t(c)]) {
      EXPECT_EQ(one[size_t(c)], 0.0f);
      continue;
    }
    EXPECT_NEAR(one[size_t(c)], expected[size_t(c)], 1e-6 * std::max(1.0, expected[size_t(c)])) << "cell " << c;
    compared += expected[size_t(c)] > 0.1;
  }
  EXPECT_GT(compared, m.n_cells() / 4);  // not a test of empty cells
}

}  // namespace

TEST(Occupancy, ColourEqualsTheSumOverEveryPoint2D) { expect_colour_matches_all_points(2); }
TEST(Occupancy, ColourEqualsTheSumOverEveryPoint3D) { expect_colour_matches_all_points(3); }
TEST(Occupancy, ColourEqualsTheSumOverEveryPointWhenTheMetalLiesLow) {
  expect_colour_matches_all_points(2, true);
  expect_colour_matches_all_points(3, true);
}
