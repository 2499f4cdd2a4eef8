// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "ladle/analysis/pore_tracker.hpp"
#include "synthetic.hpp"

using namespace ladle;
using namespace ladle::analysis;

namespace {

struct Script {
  CavityMask m = box_cavity(Vec3(0, 0, 0), Vec3(0.03, 0.01, 0), 0.5e-3, 2);  // 60 x 20 cells
  std::vector<Box> vents = {{Vec3(0, 0.0099, -1), Vec3(0.03, 0.011, 1)}};
  std::vector<std::uint8_t> full() const { return std::vector<std::uint8_t>(size_t(m.n_cells()), 1); }
  AirRegions air(const std::vector<std::uint8_t>& wet) const { return find_air_regions(m, wet, vents, 1e-3); }
  int id_at(const AirRegions& a, const std::vector<int>& ids, int i, int j) const {
    const int l = a.label[size_t(m.index(i, j, 0))];
    return l < 0 ? -1 : ids[size_t(l)];
  }
};

bool has_event(const PoreTracker& t, PoreEventKind k, int pore, std::vector<int> others = {}) {
  for (const auto& e : t.events())
    if (e.kind == k && e.pore == pore && (others.empty() || e.others == others)) return true;
  return false;
}

}  // namespace

TEST(PoreTracker, BirthMergeSplitClosure) {
  Script s;
  PoreTracker t(2);
  // t0: A (100 cells) and B (36 cells).
  auto w0 = s.full();
  test::paint(s.m, w0, 2, 11, 5, 14, 0);
  test::paint(s.m, w0, 20, 25, 5, 10, 0);
  auto a0 = s.air(w0);
  auto ids0 = t.update(0.0, a0);
  const int A = s.id_at(a0, ids0, 5, 5), B = s.id_at(a0, ids0, 22, 7);
  EXPECT_EQ(A, 1);
  EXPECT_EQ(B, 2);
  EXPECT_TRUE(has_event(t, PoreEventKind::Birth, 1));
  EXPECT_TRUE(has_event(t, PoreEventKind::Birth, 2));

  // t1: a bridge 3 dx wide joins them (a thinner one would not: find_air_regions opens the dry
  // cells by dx): the larger (A) keeps its id, B is merged.
  auto w1 = w0;
  test::paint(s.m, w1, 12, 19, 5, 10, 0);
  auto a1 = s.air(w1);
  auto ids1 = t.update(0.1, a1);
  EXPECT_EQ(a1.count(AirKind::Pore), 1);
  EXPECT_EQ(s.id_at(a1, ids1, 22, 7), A);
  EXPECT_TRUE(has_event(t, PoreEventKind::Merge, A, {B}));
  EXPECT_EQ(t.find(B)->merged_into, A);
  EXPECT_FALSE(t.find(B)->open);
  EXPECT_EQ(t.find(A)->merged_from, std::vector<int>{B});

  // t2: the bridge fills: split; the larger part keeps A, the other is new, split from A.
  auto a2 = s.air(w0);
  auto ids2 = t.update(0.2, a2);
  EXPECT_EQ(s.id_at(a2, ids2, 5, 5), A);
  const int C = s.id_at(a2, ids2, 22, 7);
  EXPECT_EQ(C, 3);
  EXPECT_EQ(t.find(C)->split_from, A);
  EXPECT_TRUE(has_event(t, PoreEventKind::Split, C, {A}));
  EXPECT_DOUBLE_EQ(t.find(C)->birth_time, 0.2);

  // t3: C fills (closure "filled"); a new pore D is born elsewhere.
  auto w3 = s.full();
  test::paint(s.m, w3, 2, 11, 5, 14, 0);
  test::paint(s.m, w3, 40, 45, 5, 10, 0);
  auto a3 = s.air(w3);
  auto ids3 = t.update(0.3, a3);
  const int D = s.id_at(a3, ids3, 42, 7);
  EXPECT_EQ(D, 4);
  EXPECT_TRUE(has_event(t, PoreEventKind::Closure, C));
  EXPECT_EQ(t.find(C)->closure, "filled");
  EXPECT_DOUBLE_EQ(t.find(C)->end_time, 0.3);
  EXPECT_EQ(s.id_at(a3, ids3, 5, 5), A);

  // t4: D opens to the vented top: closure "vented"; A shrinks but stays.
  auto w4 = s.full();
  test::paint(s.m, w4, 2, 9, 5, 12, 0);
  test::paint(s.m, w4, 40, 45, 5, 19, 0);
  auto a4 = s.air(w4);
  auto ids4 = t.update(0.4, a4);
  EXPECT_EQ(t.find(D)->closure, "vented");
  EXPECT_EQ(s.id_at(a4, ids4, 5, 5), A);
  EXPECT_EQ(t.open_ids(), std::vector<int>{A});
  const TrackedPore* pa = t.find(A);
  EXPECT_EQ(pa->history.size(), 5u);
  EXPECT_NEAR(pa->max_volume, (100 + 36 + 48) * 0.25e-6, 1e-15);
  EXPECT_NEAR(pa->last().region.volume, 64 * 0.25e-6, 1e-15);
}

TEST(PoreTracker, MergeOfThreeKeepsTheLargest) {
  Script s;
  PoreTracker t(2);
  auto w0 = s.full();
  test::paint(s.m, w0, 2, 6, 5, 9, 0);     // 25 cells, id 1
  test::paint(s.m, w0, 10, 19, 5, 12, 0);  // 80 cells, id 2
  test::paint(s.m, w0, 24, 29, 5, 10, 0);  // 36 cells, id 3
  t.update(0, s.air(w0));
  auto w1 = w0;
  test::paint(s.m, w1, 2, 29, 5, 9, 0);  // a bridge 2.5 dx wide
  auto a1 = s.air(w1);
  auto ids1 = t.update(1, a1);
  EXPECT_EQ(s.id_at(a1, ids1, 3, 6), 2);
  EXPECT_TRUE(has_event(t, PoreEventKind::Merge, 2));
  EXPECT_EQ(t.find(1)->merged_into, 2);
  EXPECT_EQ(t.find(3)->merged_into, 2);
}
