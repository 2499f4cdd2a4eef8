// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>

#include "ladle/analysis/fill_time.hpp"
#include "ladle/analysis/run_analysis.hpp"
#include "synthetic.hpp"

using namespace ladle;
using namespace ladle::analysis;

TEST(FillTime, RisingLevelIsLinearInHeight) {
  const Real dx = 1e-3, v = 0.02;  // level rises 20 mm/s in a 40 x 40 mm box
  CaseConfig c = test::box_case_2d("/nonexistent");
  CavityMask m = box_cavity(Vec3(0, 0, 0), Vec3(0.04, 0.04, 0), dx / 2, 2);
  PostOptions o;
  o.progress = false;
  RunAnalyzer an(c, m, o);
  const double dt = 0.05;
  for (int s = 1; s <= 40; ++s) {
    const double t = s * dt;
    an.add(t, test::lattice_2d(Vec3(0, 0, 0), Vec3(0.04, std::min(0.04, v * t), 0), dx, 1000));
  }
  RunAnalysis r = an.finish();
  // Fit fill time against cell-centre height over the interior rows of the middle column.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  std::vector<std::pair<double, double>> pts;
  for (int j = 8; j < 72; ++j) {
    const double t = r.fill_time[size_t(m.index(40, j, 0))];
    ASSERT_TRUE(std::isfinite(t)) << "row " << j;
    const double y = m.centre(m.index(40, j, 0)).y();
    pts.emplace_back(y, t);
    sx += y, sy += t, sxx += y * y, sxy += y * t, ++n;
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  const double icpt = (sy - slope * sx) / n;
  EXPECT_NEAR(slope, 1.0 / v, 0.03 / v);
  for (auto [y, t] : pts) EXPECT_NEAR(t, icpt + slope * y, 1.01 * dt) << "y = " << y;
  // Monotone in height.
  for (size_t k = 1; k < pts.size(); ++k) EXPECT_GE(pts[k].second, pts[k - 1].second);
  // The last 5 % to fill is the top band: one region near the top wall.
  ASSERT_FALSE(r.late.empty());
  EXPECT_GT(r.late[0].centroid.y(), 0.036);
  EXPECT_NEAR(r.late[0].volume, 0.05 * m.cavity_volume(), 0.02 * m.cavity_volume());
  // Filled at about 2 s (level 40 mm), wet fraction reaches 0.98 a bit earlier.
  ASSERT_GE(r.time_filled, 0);
  EXPECT_NEAR(r.time_filled, 0.98 * 2.0, 2 * dt);
  EXPECT_NEAR(r.final_fill(), 1.0, 1e-9);
}

TEST(FillTime, NeverWetCellsAreLastToFill) {
  CavityMask m = box_cavity(Vec3(0, 0, 0), Vec3(0.01, 0.01, 0), 0.5e-3, 2);  // 400 cells
  FillTimeField f(m);
  std::vector<std::uint8_t> wet(size_t(m.n_cells()), 1);
  for (int i = 0; i < 20; ++i) wet[size_t(m.index(i, 19, 0))] = 0;  // top row never fills
  f.add(1.0, wet);
  EXPECT_TRUE(std::isnan(f.times()[size_t(m.index(0, 19, 0))]));
  EXPECT_DOUBLE_EQ(f.times()[0], 1.0);
  std::vector<int> labels;
  auto late = last_to_fill(m, f.times(), 0.05, &labels);
  ASSERT_EQ(late.size(), 1u);
  EXPECT_EQ(late[0].cells, 20);
  EXPECT_EQ(late[0].never_filled_cells, 20);
  EXPECT_EQ(labels[size_t(m.index(3, 19, 0))], 0);
  EXPECT_EQ(labels[0], -1);
}
