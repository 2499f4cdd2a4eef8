// SPDX-License-Identifier: MIT
// The wall guard alone, on a distance image of the half plane y > 0 (2D): the signed
// distance it samples, the put-back of a shallow crossing, a leak beyond dx, the box test,
// and that the deep-inside lookup changes no answer.
#include <gtest/gtest.h>

#include "ladle/boundary/wall_guard.hpp"

using namespace ladle;

namespace {

constexpr double kDx = 0.01;

/// Cell-centred distance to the floor y = 0 over [-0.1, 0.1] x [-0.05, 0.15], at dx/2.
DistanceImage floor_image() {
  DistanceImage d;
  d.spacing = 0.5 * kDx;
  d.origin = Vec3(-0.1, -0.05, 0);
  d.cells = {40, 40, 1};
  d.values.resize(40 * 40);
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i) d.values[size_t(d.index(i, j, 0))] = d.origin.y() + (j + 0.5) * d.spacing;
  return d;
}

WallGuardGeometry geometry() {
  WallGuardGeometry g;
  g.dimension = 2;
  g.dx = kDx;
  g.put_back = 0.25 * kDx;
  g.lo = Vec3(-0.1, -0.05, -0.013);
  g.hi = Vec3(0.1, 0.15, 0.013);
  g.cell_size = 1.3 * kDx;
  return g;
}

}  // namespace

TEST(WallGuard, SamplesTheSignedDistance) {
  const WallGuard guard(geometry(), floor_image());
  for (double y : {-0.004, 0.0, 0.0123, 0.05}) EXPECT_NEAR(guard.signed_distance(Vec3(0.01, y, 0)), y, 1e-12);
  EXPECT_LT(guard.signed_distance(Vec3(0.5, 0.0, 0)), -1e299) << "outside the image: outside the mold";
  const WallGuard no_image(geometry(), std::nullopt);
  EXPECT_GT(no_image.signed_distance(Vec3(0, -1, 0)), 1e299);
}

TEST(WallGuard, PutsBackAShallowCrossingAndRemovesTheVelocityIntoTheWall) {
  const WallGuard guard(geometry(), floor_image());
  Vec3 x(0.02, -0.3 * kDx, 0), v_half(0.1, -0.5, 0), v(0.2, -0.4, 0);
  double depth = -1.0;
  EXPECT_EQ(guard.check(x, v_half, v, &depth), WallContact::PutBack);
  EXPECT_NEAR(depth, 0.3 * kDx, 1e-12) << "how far it had crossed the surface";
  EXPECT_NEAR(x.y(), 0.25 * kDx, 1e-12);
  EXPECT_NEAR(x.x(), 0.02, 1e-12);
  EXPECT_NEAR(v_half.y(), 0.0, 1e-12);
  EXPECT_NEAR(v_half.x(), 0.1, 1e-12);
  EXPECT_NEAR(v.y(), 0.0, 1e-12);
  // Moving away from the wall already: the velocity stays.
  Vec3 x2(0.0, -0.2 * kDx, 0), up(0, 0.3, 0), up_now(0, 0.3, 0);
  EXPECT_EQ(guard.check(x2, up, up_now), WallContact::PutBack);
  EXPECT_DOUBLE_EQ(up.y(), 0.3);
}

TEST(WallGuard, FlagsLeaksBeyondDxAndOutsideTheBox) {
  const WallGuard guard(geometry(), floor_image());
  Vec3 v(0, -1, 0), w(0, -1, 0);
  Vec3 deep(0.0, -1.5 * kDx, 0);
  EXPECT_EQ(guard.check(deep, v, w), WallContact::Leak);
  EXPECT_DOUBLE_EQ(deep.y(), -1.5 * kDx) << "a leak is not moved";
  Vec3 out(0.0, 0.2, 0);
  EXPECT_EQ(guard.check(out, v, w), WallContact::Leak);
  Vec3 inside(0.0, 0.05, 0);
  EXPECT_EQ(guard.check(inside, v, w), WallContact::None);
  EXPECT_DOUBLE_EQ(v.y(), -1.0);
  // Without an image only the box counts.
  const WallGuard no_image(geometry(), std::nullopt);
  Vec3 below(0.0, -0.04, 0);
  EXPECT_EQ(no_image.check(below, v, w), WallContact::None);
  EXPECT_EQ(no_image.check(out, v, w), WallContact::Leak);
}

TEST(WallGuard, PeriodicAxisIsNotABoxWall) {
  WallGuardGeometry g = geometry();
  g.periodic_axis = 0;
  const WallGuard guard(g, std::nullopt);
  Vec3 x(0.3, 0.05, 0), v = Vec3::Zero(), w = Vec3::Zero();
  EXPECT_EQ(guard.check(x, v, w), WallContact::None);
}

// The deep-inside cells only skip samples: on a dense set of points the answers and the
// put-back positions equal those of the plain test (a guard with a lookup cell so large that
// no cell is deep).
TEST(WallGuard, DeepInsideLookupChangesNoAnswer) {
  const WallGuard fast(geometry(), floor_image());
  WallGuardGeometry coarse = geometry();
  coarse.cell_size = 1.0;
  const WallGuard plain(coarse, floor_image());
  int put_back = 0;
  for (int j = 0; j < 200; ++j)
    for (int i = 0; i < 21; ++i) {
      const Vec3 p(-0.09 + 0.009 * i, -0.02 + 0.0007 * j, 0);
      Vec3 xa = p, xb = p, va(0.1, -0.2, 0), vb = va, wa = va, wb = va;
      const WallContact a = fast.check(xa, va, wa), b = plain.check(xb, vb, wb);
      ASSERT_EQ(a, b) << "at " << p.transpose();
      EXPECT_EQ(xa, xb);
      EXPECT_EQ(va, vb);
      put_back += a == WallContact::PutBack;
    }
  EXPECT_GT(put_back, 100);
}
