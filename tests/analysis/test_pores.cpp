// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>

#include "ladle/analysis/pores.hpp"
#include "synthetic.hpp"

using namespace ladle;
using namespace ladle::analysis;

namespace {
const Real kDx = 1e-3;
const Real kCell = 0.5e-3;
}  // namespace

TEST(Pores, TwoEnclosedOneVentedOneBelowResolution) {
  CavityMask m = box_cavity(Vec3(0, 0, 0), Vec3(0.02, 0.02, 0), kCell, 2);
  ASSERT_EQ(m.cells[0], 40);
  std::vector<std::uint8_t> wet(size_t(m.n_cells()), 1);
  test::paint(m, wet, 5, 10, 5, 10, 0);    // pore A, 36 cells
  test::paint(m, wet, 20, 24, 5, 9, 0);    // pore B, 25 cells
  test::paint(m, wet, 5, 34, 35, 39, 0);   // air under the vented top wall
  test::paint(m, wet, 30, 31, 20, 21, 0);  // 4 cells: below (2 dx)^2 = 16 cells
  // A block of mold, "dry" but never air.
  for (int j = 25; j <= 30; ++j)
    for (int i = 10; i <= 17; ++i) {
      m.inside[size_t(m.index(i, j, 0))] = 0;
      wet[size_t(m.index(i, j, 0))] = 0;
    }
  std::vector<Box> vents = {{Vec3(0, 0.0198, -1), Vec3(0.02, 0.021, 1)}};
  AirRegions air = find_air_regions(m, wet, vents, kDx);
  EXPECT_EQ(air.regions.size(), 4u);
  EXPECT_EQ(air.count(AirKind::Pore), 2);
  EXPECT_EQ(air.count(AirKind::Vented), 1);
  EXPECT_EQ(air.count(AirKind::BelowResolution), 1);
  EXPECT_EQ(air.min_pore_cells, 16);
  EXPECT_NEAR(air.resolution_volume, 4e-6, 1e-15);
  // Pore A: 36 cells of 0.25 mm2, centroid at the middle of cells 5..10.
  const int a = air.label[size_t(m.index(7, 7, 0))];
  ASSERT_GE(a, 0);
  const AirRegion& A = air.regions[size_t(a)];
  EXPECT_EQ(A.kind, AirKind::Pore);
  EXPECT_EQ(A.cells, 36);
  EXPECT_NEAR(A.volume, 36 * kCell * kCell, 1e-15);
  EXPECT_NEAR(A.centroid.x(), 8.0 * kCell, 1e-12);
  EXPECT_NEAR(A.centroid.y(), 8.0 * kCell, 1e-12);
  EXPECT_NEAR(A.bbox_min.x(), 5 * kCell, 1e-12);
  EXPECT_NEAR(A.bbox_max.y(), 11 * kCell, 1e-12);
  EXPECT_EQ(air.label[size_t(m.index(12, 27, 0))], -1);  // mold
  EXPECT_NEAR(air.volume(AirKind::Pore), 61 * kCell * kCell, 1e-15);
}

TEST(Pores, WithoutVentsTheAirOfAClosedMoldIsAPoreAndAnOpenBorderVents) {
  CavityMask m = box_cavity(Vec3(0, 0, 0), Vec3(0.02, 0.02, 0), kCell, 2);
  std::vector<std::uint8_t> wet(size_t(m.n_cells()), 1);
  test::paint(m, wet, 0, 39, 30, 39, 0);
  // The cavity reaches the grid's border, which is open to the atmosphere, as in the solver.
  AirRegions open = find_air_regions(m, wet, {}, kDx);
  EXPECT_EQ(open.count(AirKind::Pore), 0);
  EXPECT_EQ(open.count(AirKind::Vented), 1);
  // A mold wall of one cell all round closes it.
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i)
      if (i == 0 || j == 0 || i == 39 || j == 39) m.inside[size_t(m.index(i, j, 0))] = 0;
  AirRegions closed = find_air_regions(m, wet, {}, kDx);
  EXPECT_EQ(closed.count(AirKind::Pore), 1);
  EXPECT_EQ(closed.count(AirKind::Vented), 0);
}

// The colour reads a liquid film of one or two particles as broken: a channel of dry cells
// about dx wide joins no regions (the solver's bubbles are split so too), a wider one does.
// Every dry cell still belongs to a region.
TEST(Pores, AFilmOfDryCellsJoinsNoRegions) {
  CavityMask m = box_cavity(Vec3(0, 0, 0), Vec3(0.02, 0.02, 0), kCell, 2);
  std::vector<Box> vents = {{Vec3(0, 0.0198, -1), Vec3(0.02, 0.021, 1)}};
  for (int width : {2, 3, 6}) {
    std::vector<std::uint8_t> wet(size_t(m.n_cells()), 1);
    test::paint(m, wet, 5, 14, 5, 14, 0);                  // a pore of 10 x 10 cells
    test::paint(m, wet, 0, 39, 32, 39, 0);                 // the vented air above
    test::paint(m, wet, 9, 8 + width, 15, 31, 0);          // a channel between them
    AirRegions air = find_air_regions(m, wet, vents, kDx);
    const bool joined = width >= 5;  // the opening's box is 2 radius + 1 = 5 cells
    EXPECT_EQ(air.count(AirKind::Pore), joined ? 0 : 1) << "channel " << width << " cells";
    EXPECT_EQ(air.count(AirKind::Vented), 1) << "channel " << width << " cells";
    Index dry = 0, labelled = 0;
    for (Index c = 0; c < m.n_cells(); ++c) {
      dry += !wet[size_t(c)];
      labelled += air.label[size_t(c)] >= 0;
    }
    EXPECT_EQ(labelled, dry);
    if (!joined) {
      // The pore keeps its block and the half of the channel nearer to it.
      const AirRegion& pore = air.regions[size_t(air.label[size_t(m.index(7, 7, 0))])];
      EXPECT_EQ(pore.kind, AirKind::Pore);
      EXPECT_GE(pore.cells, 100 + 6 * width);
      EXPECT_LE(pore.cells, 100 + 11 * width);
    }
  }
}

TEST(Pores, ThreeDimensionalResolutionLimit) {
  CavityMask m = box_cavity(Vec3(0, 0, 0), Vec3(0.01, 0.01, 0.01), kCell, 3);
  std::vector<std::uint8_t> wet(size_t(m.n_cells()), 1);
  auto block = [&](int i0, int n) {
    for (int k = i0; k < i0 + n; ++k)
      for (int j = i0; j < i0 + n; ++j)
        for (int i = i0; i < i0 + n; ++i) wet[size_t(m.index(i, j, k))] = 0;
  };
  block(2, 5);   // 125 cells >= (2 dx / cell)^3 = 64
  block(12, 3);  // 27 cells
  AirRegions air = find_air_regions(m, wet, {}, kDx);
  EXPECT_EQ(air.min_pore_cells, 64);
  EXPECT_EQ(air.count(AirKind::Pore), 1);
  EXPECT_EQ(air.count(AirKind::BelowResolution), 1);
  EXPECT_NEAR(equivalent_diameter(air.volume(AirKind::Pore), 3), std::cbrt(6 * 125 * std::pow(kCell, 3) / M_PI), 1e-12);
}

TEST(Pores, FaceConnectivityOnly) {
  CavityMask m = box_cavity(Vec3(0, 0, 0), Vec3(0.005, 0.005, 0), kCell, 2);
  std::vector<std::uint8_t> sel(size_t(m.n_cells()), 0);
  sel[size_t(m.index(1, 1, 0))] = 1;
  sel[size_t(m.index(2, 2, 0))] = 1;  // diagonal neighbour: separate
  sel[size_t(m.index(2, 3, 0))] = 1;  // face neighbour of (2,2)
  int count = 0;
  auto label = label_components(m, sel, &count);
  EXPECT_EQ(count, 2);
  EXPECT_EQ(label[size_t(m.index(2, 2, 0))], label[size_t(m.index(2, 3, 0))]);
}

TEST(Pores, VentBoxesProjectToTheSlice) {
  CaseConfig c;
  c.dimension = 2;
  c.slice = SlicePlane{1, 0.005};  // normal y: run (x, z)
  Vent v;
  v.min = Vec3(0.0, 0.004, 0.0);
  v.max = Vec3(0.01, 0.006, 0.02);
  c.vents.push_back(v);
  auto boxes = c.run_vent_boxes();
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(boxes[0].min.x(), 0.0);
  EXPECT_DOUBLE_EQ(boxes[0].max.x(), 0.01);
  EXPECT_DOUBLE_EQ(boxes[0].min.y(), 0.0);
  EXPECT_DOUBLE_EQ(boxes[0].max.y(), 0.02);
  EXPECT_NEAR(equivalent_diameter(M_PI * 0.25, 2), 1.0, 1e-12);
}
