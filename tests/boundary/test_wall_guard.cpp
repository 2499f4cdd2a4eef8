// SPDX-License-Identifier: MIT
// The wall guard alone, on a distance image of the half plane y > 0 (2D): the signed
// distance it samples, the put-back of a shallow crossing, a leak beyond dx, the box test,
// and that the deep-inside lookup changes no answer.
#include <gtest/gtest.h>

#include <Eigen/Geometry>  // cross products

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

/// The guard's settings at kDx; by default the 2D box of floor_image.
WallGuardGeometry geometry(int dimension = 2, const Vec3& lo = Vec3(-0.1, -0.05, -0.013),
                           const Vec3& hi = Vec3(0.1, 0.15, 0.013)) {
  WallGuardGeometry g;
  g.dimension = dimension;
  g.dx = kDx;
  g.put_back = 0.25 * kDx;
  g.lo = lo;
  g.hi = hi;
  g.cell_size = 1.3 * kDx;
  return g;
}

}  // namespace

TEST(WallGuard, SamplesTheSignedDistance) {
  const WallGuard guard(geometry(), floor_image());
  // Within 3 dx of the wall the image's own samples; farther, its tile's bound: below the
  // truth, above 3 dx (wall_guard.hpp, TiledDistance).
  for (double y : {-0.004, 0.0, 0.0123, 0.02}) EXPECT_NEAR(guard.signed_distance(Vec3(0.01, y, 0)), y, 1e-12);
  const double far = guard.signed_distance(Vec3(0.01, 0.05, 0));
  EXPECT_LE(far, 0.05);
  EXPECT_GE(far, 3 * kDx);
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

namespace {

/// Signed distance to the tilted plane n.p = 0 (positive on n's side) over a 3D box, at dx/2.
const Vec3 kTilted = Vec3(0.3, 1.0, 0.2).normalized();

DistanceImage tilted_image() {
  DistanceImage d;
  d.spacing = 0.5 * kDx;
  d.origin = Vec3(-0.1, -0.05, -0.05);
  d.cells = {41, 42, 21};  // not multiples of the tile: the last tiles are partial
  d.values.resize(size_t(41 * 42 * 21));
  for (int k = 0; k < 21; ++k)
    for (int j = 0; j < 42; ++j)
      for (int i = 0; i < 41; ++i)
        d.values[size_t(d.index(i, j, k))] = kTilted.dot(d.origin + d.spacing * Vec3(i + 0.5, j + 0.5, k + 0.5));
  return d;
}

}  // namespace

// Tiles far from the surface keep one bound: every sample within 3 dx of the surface is the
// image's own, the others keep their sign and never exceed the truth's magnitude.
TEST(TiledDistance, KeepsTheSamplesNearTheSurfaceAndBoundsTheRest) {
  const DistanceImage image = tilted_image();
  const TiledDistance tiled(image, 3 * kDx);
  EXPECT_EQ(tiled.tiles(), size_t(11 * 11 * 6));
  EXPECT_GT(tiled.stored_tiles(), 0u);
  EXPECT_LT(tiled.stored_tiles(), tiled.tiles() * 6 / 10) << "most of the box is far from the plane";
  for (int k = 0; k < 21; ++k)
    for (int j = 0; j < 42; ++j)
      for (int i = 0; i < 41; ++i) {
        const double truth = image.values[size_t(image.index(i, j, k))], got = tiled.at(i, j, k);
        if (std::abs(truth) < 3 * kDx) {
          ASSERT_EQ(got, truth) << i << " " << j << " " << k;
        } else {
          ASSERT_EQ(got > 0, truth > 0);
          ASSERT_LE(std::abs(got), std::abs(truth));
          ASSERT_GE(std::abs(got), 3 * kDx);
        }
      }
}

// The guard on the tiled image answers as the plane says: nothing inside, a put-back to r0
// along the plane's normal within dx outside, a leak beyond.
TEST(WallGuard, TiledImageGivesThePlanesAnswers) {
  const WallGuard guard(geometry(3, Vec3(-0.09, -0.04, -0.04), Vec3(0.09, 0.15, 0.04)), tilted_image());
  int counts[3] = {0, 0, 0};
  for (int n = 0; n < 4000; ++n) {
    // A fixed quasi-random set of points in the box's inner part.
    const Vec3 p(-0.08 + 0.16 * std::fmod(n * 0.618034, 1.0), -0.03 + 0.13 * std::fmod(n * 0.754878, 1.0),
                 -0.03 + 0.06 * std::fmod(n * 0.569840, 1.0));
    const double d = kTilted.dot(p);
    if (std::abs(d + kDx) < 1e-6 || std::abs(d) < 1e-6) continue;  // on a threshold: rounding decides
    Vec3 x = p, v(0, -1, 0), w(0, -1, 0);
    const WallContact c = guard.check(x, v, w);
    const WallContact expected = d >= 0 ? WallContact::None : d >= -kDx ? WallContact::PutBack : WallContact::Leak;
    ASSERT_EQ(c, expected) << "at " << p.transpose() << ", distance " << d;
    if (c == WallContact::PutBack) {
      EXPECT_NEAR(kTilted.dot(x), 0.25 * kDx, 1e-7);
      EXPECT_NEAR((x - p).cross(kTilted).norm(), 0.0, 1e-7) << "moved along the normal";
      EXPECT_GE(v.dot(kTilted), -1e-12) << "no velocity into the wall";
    }
    ++counts[int(c)];
  }
  EXPECT_GT(counts[0], 1000);
  EXPECT_GT(counts[1], 100);
  EXPECT_GT(counts[2], 100);
}
