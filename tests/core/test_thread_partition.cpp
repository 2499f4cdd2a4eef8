// SPDX-License-Identifier: MIT
// ThreadPartition: the shares cover the range once, and the feedback moves work from a slow
// thread to a fast one without letting any share vanish.
#include <gtest/gtest.h>

#include "ladle/core/thread_partition.hpp"

using namespace ladle;

namespace {
// Every index of [0, n) in exactly one share, shares contiguous and in thread order.
void expect_cover(const ThreadPartition& p, size_t n, int team) {
  size_t next = 0;
  for (int t = 0; t < team; ++t) {
    const auto r = p.range(n, t, team);
    EXPECT_EQ(r.first, next) << "thread " << t;
    EXPECT_LE(r.first, r.second) << "thread " << t;
    next = r.second;
  }
  EXPECT_EQ(next, n);
}

// One balanced loop whose threads take `cost[t]` seconds per unit share.
void time_loop(ThreadPartition& p, int team, const std::vector<double>& cost) {
  p.start_timing(team);
  for (int t = 0; t < team; ++t) p.record(t, team, cost[size_t(t)] * (p.cut(t + 1, team) - p.cut(t, team)));
}
}  // namespace

TEST(ThreadPartition, SharesCoverTheRangeOnce) {
  ThreadPartition p;
  for (size_t n : {0u, 1u, 7u, 1000u})
    for (int team : {1, 2, 3, 8}) expect_cover(p, n, team);
  p.rebalance(3);
  time_loop(p, 3, {1.0, 2.0, 5.0});
  p.rebalance(3);
  for (size_t n : {0u, 1u, 7u, 1000u}) expect_cover(p, n, 3);
}

TEST(ThreadPartition, MovesWorkToTheFasterThreadHalfWayEachStep) {
  ThreadPartition p;
  p.rebalance(2);
  EXPECT_DOUBLE_EQ(p.cut(1, 2), 0.5);
  time_loop(p, 2, {1.0, 3.0});  // thread 1 three times slower per unit
  p.rebalance(2);
  // Equal times need shares 3/4 and 1/4; half-way from 1/2: 5/8.
  EXPECT_NEAR(p.cut(1, 2), 0.625, 1e-12);
  for (int step = 0; step < 40; ++step) {
    time_loop(p, 2, {1.0, 3.0});
    p.rebalance(2);
  }
  EXPECT_NEAR(p.cut(1, 2), 0.75, 1e-9);
  // Without new times the cuts stay; a very short loop is not trusted either.
  p.rebalance(2);
  EXPECT_NEAR(p.cut(1, 2), 0.75, 1e-9);
  p.start_timing(2);
  p.record(0, 2, 1e-9);
  p.record(1, 2, 1e-9);
  p.rebalance(2);
  EXPECT_NEAR(p.cut(1, 2), 0.75, 1e-9);
}

TEST(ThreadPartition, NoShareFallsBelowAQuarterOfEqual) {
  ThreadPartition p;
  p.rebalance(2);
  for (int step = 0; step < 60; ++step) {
    time_loop(p, 2, {1.0, 1000.0});  // thread 1 nearly stalled
    p.rebalance(2);
  }
  const double share1 = 1.0 - p.cut(1, 2);
  EXPECT_GE(share1, 0.125 * 0.999);
  EXPECT_LT(share1, 0.2);
}

TEST(ThreadPartition, ANewTeamSizeStartsFromEqualShares) {
  ThreadPartition p;
  p.rebalance(2);
  time_loop(p, 2, {1.0, 3.0});
  p.rebalance(2);
  p.rebalance(4);
  for (int t = 0; t <= 4; ++t) EXPECT_DOUBLE_EQ(p.cut(t, 4), 0.25 * t);
  // Times recorded for another team size are ignored.
  p.start_timing(2);
  p.record(0, 4, 1.0);
  p.rebalance(4);
  EXPECT_DOUBLE_EQ(p.cut(1, 4), 0.25);
}
