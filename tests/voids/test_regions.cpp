// SPDX-License-Identifier: MIT
// The regions of dry cells (voids/regions.hpp): the opening by a box, and label_dry_regions,
// the split that the solver's bubbles and ladle-post's pores share.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "ladle/voids/regions.hpp"

using namespace ladle;

namespace {
constexpr Real kCell = 0.5e-3;

void paint(const CavityMask& m, std::vector<std::uint8_t>& mark, int i0, int i1, int j0, int j1, int k0 = 0,
           int k1 = 0) {
  for (int k = k0; k <= k1; ++k)
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) mark[size_t(m.index(i, j, k))] = 1;
}

Index count(const std::vector<std::uint8_t>& mark) {
  Index n = 0;
  for (auto v : mark) n += v;
  return n;
}
}  // namespace

// The opening keeps blocks at least 2 radius + 1 cells wide whole, removes thinner ones, and
// never adds a cell.
TEST(Regions, OpeningKeepsWideBlocksAndRemovesThinOnes) {
  const CavityMask m = box_cavity(Vec3(0, 0, 0), Vec3(0.02, 0.02, 0), kCell, 2);
  std::vector<std::uint8_t> dry(size_t(m.n_cells()), 0);
  paint(m, dry, 2, 8, 2, 8);      // 7 x 7: kept
  paint(m, dry, 15, 18, 2, 30);   // 4 wide: gone
  paint(m, dry, 25, 29, 10, 14);  // 5 x 5: kept
  const std::vector<std::uint8_t> opened = open_dry_cells(m, dry, 2);
  EXPECT_EQ(count(opened), 49 + 25);
  for (size_t c = 0; c < dry.size(); ++c) EXPECT_LE(opened[c], dry[c]);
  EXPECT_EQ(open_dry_cells(m, dry, 0), dry);
}

// Two rooms joined by a neck one cell wide: two regions, the neck split at its middle between
// them (each neck cell joins the core it reaches first), every dry cell labelled.
TEST(Regions, ANeckSplitsBetweenTheRegionsOnItsTwoSides) {
  const CavityMask m = box_cavity(Vec3(0, 0, 0), Vec3(0.02, 0.01, 0), kCell, 2);
  std::vector<std::uint8_t> dry(size_t(m.n_cells()), 0);
  paint(m, dry, 2, 9, 4, 11);    // room A, 8 x 8
  paint(m, dry, 30, 37, 4, 11);  // room B
  paint(m, dry, 10, 29, 7, 7);   // the neck: 20 cells
  const DryLabels d = label_dry_regions(m, dry, 2);
  EXPECT_EQ(d.cores, 2);
  EXPECT_EQ(d.count, 2);
  EXPECT_EQ(count(d.core), 128);
  const int a = d.label[size_t(m.index(5, 5, 0))], b = d.label[size_t(m.index(33, 5, 0))];
  EXPECT_NE(a, b);
  for (int i = 10; i <= 19; ++i) EXPECT_EQ(d.label[size_t(m.index(i, 7, 0))], a) << i;
  for (int i = 20; i <= 29; ++i) EXPECT_EQ(d.label[size_t(m.index(i, 7, 0))], b) << i;
  for (size_t c = 0; c < dry.size(); ++c) EXPECT_EQ(d.label[c] >= 0, dry[c] != 0);
  // Without the opening the neck joins them.
  EXPECT_EQ(label_dry_regions(m, dry, 0).count, 1);
}

// Dry cells that reach no core (a sliver by itself) are regions of their own, after the cores.
TEST(Regions, SliversWithoutACoreComeAfterTheCores) {
  const CavityMask m = box_cavity(Vec3(0, 0, 0), Vec3(0.02, 0.02, 0), kCell, 2);
  std::vector<std::uint8_t> dry(size_t(m.n_cells()), 0);
  paint(m, dry, 1, 2, 1, 30);     // a sliver, first in index order
  paint(m, dry, 10, 20, 10, 20);  // a room
  const DryLabels d = label_dry_regions(m, dry, 2);
  EXPECT_EQ(d.cores, 1);
  EXPECT_EQ(d.count, 2);
  EXPECT_EQ(d.label[size_t(m.index(15, 15, 0))], 0);
  EXPECT_EQ(d.label[size_t(m.index(1, 1, 0))], 1);
  EXPECT_FALSE(d.core[size_t(m.index(1, 1, 0))]);
}

// In 3D a film of one cell between two blocks joins nothing; a film as thick as the box does.
TEST(Regions, ThreeDimensionalFilm) {
  const CavityMask m = box_cavity(Vec3(0, 0, 0), Vec3(0.01, 0.006, 0.006), kCell, 3);
  for (int thick : {1, 5}) {
    std::vector<std::uint8_t> dry(size_t(m.n_cells()), 0);
    paint(m, dry, 1, 6, 1, 6, 1, 6);
    paint(m, dry, 13, 18, 1, 6, 1, 6);
    paint(m, dry, 7, 12, 1, thick, 1, 6);
    const DryLabels d = label_dry_regions(m, dry, 2);
    EXPECT_EQ(d.count, thick >= 5 ? 1 : 2) << "film of " << thick << " cells";
  }
}

// The box filters against their definition, cell by cell, on random marks of grids whose sides
// differ (so that no axis stands in for another), in 2D and 3D: a dilation sets a cell when a
// marked cell lies within radius along every axis; the opening keeps a dry cell when some
// (2 radius + 1)-box of dry cells holds it.
TEST(Regions, BoxFiltersMatchTheirDefinition) {
  for (int d : {2, 3}) {
    const Vec3 hi = d == 2 ? Vec3(37 * kCell, 23 * kCell, 0) : Vec3(17 * kCell, 11 * kCell, 13 * kCell);
    const CavityMask m = box_cavity(Vec3(0, 0, 0), hi, kCell, d);
    const int nx = m.cells[0], ny = m.cells[1], nz = m.cells[2];
    std::vector<std::uint8_t> mark(size_t(m.n_cells()));
    std::uint32_t seed = 12345;
    for (auto& v : mark) v = ((seed = seed * 1664525u + 1013904223u) >> 28) < 5;  // about 30 % set
    const int r = 2, kr = d == 3 ? r : 0;
    auto box_all = [&](int i, int j, int k, auto&& test) {  // test over the box around (i, j, k)
      for (int c = k - kr; c <= k + kr; ++c)
        for (int b = j - r; b <= j + r; ++b)
          for (int a = i - r; a <= i + r; ++a)
            if (!test(a, b, c)) return false;
      return true;
    };
    auto set = [&](const std::vector<std::uint8_t>& v, int a, int b, int c) {
      return a >= 0 && b >= 0 && c >= 0 && a < nx && b < ny && c < nz && v[size_t(m.index(a, b, c))];
    };
    const std::vector<std::uint8_t> dilated = dilate_cells(m, mark, r), opened = open_dry_cells(m, mark, r);
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const bool any = !box_all(i, j, k, [&](int a, int b, int c) { return !set(mark, a, b, c); });
          bool kept = false;  // some full box of marked cells holds (i, j, k)
          box_all(i, j, k, [&](int a, int b, int c) {
            kept = kept || box_all(a, b, c, [&](int p, int q, int s) { return set(mark, p, q, s); });
            return true;
          });
          ASSERT_EQ(dilated[size_t(m.index(i, j, k))] != 0, any) << d << "D at " << i << " " << j << " " << k;
          ASSERT_EQ(opened[size_t(m.index(i, j, k))] != 0, kept && set(mark, i, j, k))
              << d << "D at " << i << " " << j << " " << k;
        }
  }
}

// label_components numbers the face-connected components as a flood fill seeded at each
// unlabelled cell in index order numbers them (the solver's bubbles and ladle-post's pores are
// numbered so): checked against such a flood fill on random cells in 2D and 3D, where spirals and
// U shapes join sets that met late.
TEST(Regions, LabelsAreThoseOfAFloodFillInIndexOrder) {
  std::uint32_t state = 12345;
  auto coin = [&](double p) {
    state = state * 1664525u + 1013904223u;
    return double(state >> 8) / double(1u << 24) < p;
  };
  for (int d : {2, 3})
    for (double p : {0.3, 0.5, 0.6}) {
      const Vec3 hi = d == 2 ? Vec3(0.02, 0.015, 0) : Vec3(0.008, 0.006, 0.005);
      const CavityMask m = box_cavity(Vec3(0, 0, 0), hi, kCell, d);
      std::vector<std::uint8_t> select(size_t(m.n_cells()));
      for (auto& s : select) s = coin(p);
      int count = 0;
      const std::vector<int> label = label_components(m, select, &count);
      // The reference: a breadth-first flood fill from each unlabelled selected cell in index order.
      std::vector<int> expect(select.size(), -1);
      int next = 0;
      for (Index seed = 0; seed < m.n_cells(); ++seed) {
        if (!select[size_t(seed)] || expect[size_t(seed)] >= 0) continue;
        std::vector<Index> queue = {seed};
        expect[size_t(seed)] = next;
        for (size_t q = 0; q < queue.size(); ++q) {
          const auto [i, j, k] = m.ijk(queue[q]);
          for (int a = 0; a < d; ++a)
            for (int s : {-1, 1}) {
              std::array<int, 3> n = {i, j, k};
              n[size_t(a)] += s;
              if (n[size_t(a)] < 0 || n[size_t(a)] >= m.cells[size_t(a)]) continue;
              const Index c = m.index(n[0], n[1], n[2]);
              if (select[size_t(c)] && expect[size_t(c)] < 0) expect[size_t(c)] = next, queue.push_back(c);
            }
        }
        ++next;
      }
      EXPECT_EQ(count, next) << d << "D, p = " << p;
      EXPECT_EQ(label, expect) << d << "D, p = " << p;
      EXPECT_GT(next, 1);
    }
}
