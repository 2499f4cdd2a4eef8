// SPDX-License-Identifier: MIT
// Bubble bookkeeping (air/bubbles.hpp) on hand-made labels: closing at p_atm, keeping the air
// mass while a bubble shrinks (Eq. (A1)), merging (masses add), splitting (by the cells each
// part takes), venting and collapsing; and the permeable wall's leak (Eq. (A4)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ladle/air/air_model.hpp"
#include "ladle/air/bubbles.hpp"

using namespace ladle;

namespace {

constexpr double kPatm = 101325, kRho = 1.2, kCell = 1e-6;

/// Regions from a label string, one character a cell: '.' wet, 'v' vented, 'a'.. bubble regions
/// (region index = letter - 'a'), 's' a below-resolution region.
DryRegions regions(const std::string& cells) {
  DryRegions r;
  std::vector<char> names;
  for (char ch : cells) {
    if (ch == '.') {
      r.label.push_back(-1);
      continue;
    }
    auto it = std::find(names.begin(), names.end(), ch);
    if (it == names.end()) {
      names.push_back(ch);
      r.kind.push_back(ch == 'v' ? DryKind::Vented : ch == 's' ? DryKind::BelowResolution : DryKind::Bubble);
      r.cells.push_back(0);
      r.centroid.push_back(Vec3::Zero());
      r.wall_faces.push_back(0);
      it = names.end() - 1;
    }
    const int l = int(it - names.begin());
    r.label.push_back(l);
    ++r.cells[size_t(l)];
  }
  return r;
}

double total_air(const BubbleTracker& t) {
  double m = 0;
  for (const Bubble& b : t.bubbles()) m += b.air_mass;
  return m;
}

}  // namespace

TEST(Bubbles, CloseAtAtmosphereAndKeepTheirAirWhileShrinking) {
  BubbleTracker t(kPatm, kRho, 1.4, kCell);
  std::vector<BubbleEvent> ev;
  t.update(regions("aaaaaaaaaa..vv"), 0.0, ev);
  ASSERT_EQ(t.bubbles().size(), 1u);
  EXPECT_EQ(ev.at(0).what, "closed");
  EXPECT_NEAR(t.bubbles()[0].pressure, kPatm, 1e-9);
  const double m = t.bubbles()[0].air_mass;
  EXPECT_NEAR(m, kRho * 10 * kCell, 1e-15);
  t.update(regions("..aaaaaaaa..vv"), 1.0, ev);  // the metal took two cells
  ASSERT_EQ(t.bubbles().size(), 1u);
  EXPECT_EQ(t.bubbles()[0].id, 1);
  EXPECT_DOUBLE_EQ(t.bubbles()[0].air_mass, m);
  EXPECT_NEAR(t.bubbles()[0].pressure, kPatm * std::pow(10.0 / 8.0, 1.4), 1e-6);
}

TEST(Bubbles, MergedAirAddsUpAndSplitAirGoesByCells) {
  BubbleTracker t(kPatm, kRho, 1.0, kCell);
  std::vector<BubbleEvent> ev;
  t.update(regions("aaaa..bbbbbb"), 0.0, ev);
  const double m = total_air(t);
  t.update(regions("aaaaaaaaaa.."), 1.0, ev);  // the two join, 10 cells of 10
  ASSERT_EQ(t.bubbles().size(), 1u);
  EXPECT_DOUBLE_EQ(t.bubbles()[0].air_mass, m);
  EXPECT_EQ(t.bubbles()[0].id, 2) << "the id goes on with the bubble that gave the most air";
  EXPECT_EQ(ev.back().what, "merged 1");
  // A split: of the 10 cells, 3 and 6 stay dry on either side of one the metal took (a new
  // cell beyond brings no air); the air goes 3 : 6.
  t.update(regions("aaa.bbbbbbb."), 2.0, ev);
  ASSERT_EQ(t.bubbles().size(), 2u);
  EXPECT_NEAR(t.bubbles()[0].air_mass, m / 3, 1e-18);
  EXPECT_NEAR(t.bubbles()[1].air_mass, 2 * m / 3, 1e-18);
  EXPECT_EQ(t.bubbles()[1].id, 2);
  EXPECT_EQ(ev.back().what, "split from 2");
}

TEST(Bubbles, VentingAndCollapseEndABubble) {
  BubbleTracker t(kPatm, kRho, 1.4, kCell);
  std::vector<BubbleEvent> ev;
  t.update(regions("aaaaaaaaaa..bbbbbbbbbb"), 0.0, ev);
  const double m = total_air(t);
  ev.clear();
  t.update(regions("vvvvvvvvvv............"), 1.0, ev);  // a opens to the air; b is squeezed out
  EXPECT_TRUE(t.bubbles().empty());
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].what, "vented");
  EXPECT_EQ(ev[1].what, "collapsed");
  EXPECT_NEAR(t.vented_air_mass() + t.lost_air_mass(), m, 1e-15);
}

TEST(Bubbles, SurfaceCellsThatTurnVentedOrSmallKeepTheirAirInTheBubble) {
  BubbleTracker t(kPatm, kRho, 1.4, kCell);
  std::vector<BubbleEvent> ev;
  t.update(regions("aaaaaaaaaaaaaaaaaaaaa.vv"), 0.0, ev);
  const double m = total_air(t);
  t.update(regions("saaaaaaaaaaaaaaaaaaaavvv"), 1.0, ev);  // one of 21 cells each way: its surface moved
  ASSERT_EQ(t.bubbles().size(), 1u);
  EXPECT_DOUBLE_EQ(t.bubbles()[0].air_mass, m);
}

TEST(Bubbles, AVoidOpeningInsideTheMetalHoldsNoAir) {
  BubbleTracker t(kPatm, kRho, 1.4, kCell);
  std::vector<BubbleEvent> ev;
  t.update(regions("............vvvv"), 0.0, ev);
  t.update(regions("..aaaaaa....vvvv"), 1.0, ev);  // dry cells where there was metal: vapour
  EXPECT_TRUE(t.bubbles().empty());
  t.update(regions("..........aaaaa."), 2.0, ev);  // air cut off from the vented air: a bubble
  ASSERT_EQ(t.bubbles().size(), 1u);
  EXPECT_NEAR(t.bubbles()[0].air_mass, kRho * 5 * kCell, 1e-18);
}

TEST(Bubbles, StateRoundTrips) {
  BubbleTracker t(kPatm, kRho, 1.4, kCell), u(kPatm, kRho, 1.4, kCell);
  std::vector<BubbleEvent> ev;
  t.update(regions("aaaa..bbbbbb..vv"), 0.5, ev);
  StateWriter w;
  t.write_state(w);
  StateReader r(w.bytes());
  u.read_state(r);
  EXPECT_TRUE(r.at_end());
  ASSERT_EQ(u.bubbles().size(), 2u);
  EXPECT_EQ(u.cell_tags(), t.cell_tags());
  EXPECT_EQ(u.bubbles()[1].air_mass, t.bubbles()[1].air_mass);
}

TEST(AirModel, PermeableWallLetsTheOverpressureOutAtDarcysRate) {
  // A 2D box of air against its mold walls, no fluid: one bubble at p_atm; compressed by hand
  // to 2 bar, it leaks through the walls at Eq. (A4) until it is back at p_atm.
  AirSettings s;
  s.permeability = 1e-11;
  s.wall_thickness = 0.02;
  CavityMask mask = box_cavity(Vec3(-0.005, -0.005, 0), Vec3(0.025, 0.025, 0), 0.0005, 2);
  for (Index c = 0; c < mask.n_cells(); ++c) {
    const Vec3 x = mask.centre(c);
    mask.inside[size_t(c)] = x.x() > 0 && x.x() < 0.02 && x.y() > 0 && x.y() < 0.02;
  }
  AirModel air(s, mask, 0.001, 0.0013, 1e6);
  air.detect({}, {}, 0.0);
  air.push_fluid(nullptr, nullptr, nullptr, nullptr, 0);
  ASSERT_EQ(air.bubbles().size(), 1u);
  Bubble& b = air.tracker().bubbles()[0];
  const double area = 0.08;  // the perimeter, per metre of depth
  EXPECT_NEAR(double(b.wall_faces) * mask.face_area(), area, 1e-12);
  b.air_mass *= 2.0;  // p = 2^1.4 p_atm
  b.pressure = air.tracker().pressure(b.air_mass, b.volume);
  const double p = b.pressure, m = b.air_mass, dt = 1e-4;
  const double expected = 1e-11 / (AirSettings::kAirViscosity * 0.02) * area * (p * p - kPatm * kPatm) /
                          (2 * AirSettings::kAirGasConstant * s.temperature) * dt;
  air.detect({}, {}, dt);
  air.push_fluid(nullptr, nullptr, nullptr, nullptr, 0);
  EXPECT_NEAR(m - air.bubbles()[0].air_mass, expected, 1e-6 * expected);
  EXPECT_NEAR(air.wall_leak_mass(), expected, 1e-6 * expected);
  air.detect({}, {}, 1e3);  // long after: at p_atm, not below
  air.push_fluid(nullptr, nullptr, nullptr, nullptr, 0);
  EXPECT_NEAR(air.bubbles()[0].pressure, kPatm, 1e-6 * kPatm);
}
