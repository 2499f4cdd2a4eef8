// SPDX-License-Identifier: MIT
// Particle pictures: particles land where they are, coloured by their field; mold stays grey.
#include <gtest/gtest.h>

#include "ladle/analysis/particle_picture.hpp"
#include "ladle/core/error.hpp"

using namespace ladle;
using namespace ladle::analysis;

TEST(ParticlePicture, ColoursBySpeedAtThePosition) {
  CavityMask mask = box_cavity(Vec3(0, 0, 0), Vec3(0.1, 0.1, 0), 0.0005, 2);
  // Mark the left quarter as mold.
  for (int j = 0; j < mask.cells[1]; ++j)
    for (int i = 0; i < mask.cells[0] / 4; ++i) mask.inside[size_t(mask.index(i, j, 0))] = 0;
  PointCloud snap;
  snap.points = {Vec3(0.075, 0.025, 0), Vec3(0.075, 0.075, 0)};
  snap.add_field("kind", 1, true).values = {0, 0};
  snap.add_field("velocity", 3).values = {0, 0, 0, 2, 0, 0};
  snap.add_field("pressure", 1).values = {100, 200};
  ParticlePictureOptions o;
  o.max_side = 200;
  Raster img = render_particles(mask, snap, o);
  ASSERT_EQ(img.width(), 200);
  // 200 px for 0.1 m: the slow particle (lower) at (150, 150), the fast one at (150, 50), y down.
  const Rgb slow = img.get(150, 149), fast = img.get(150, 49);
  const Rgb lo = colour_map(0.0), hi = colour_map(1.0);
  EXPECT_EQ(slow.r, lo.r);
  EXPECT_EQ(slow.g, lo.g);
  EXPECT_EQ(fast.r, hi.r);
  EXPECT_EQ(fast.g, hi.g);
  const Rgb mold = img.get(10, 100), cavity = img.get(100, 100);
  EXPECT_EQ(mold.r, 150);
  EXPECT_EQ(cavity.r, 255);
  o.field = ParticleField::Pressure;
  snap.fields.erase(snap.fields.begin() + 1);  // pressure pictures need no velocity
  EXPECT_NO_THROW(render_particles(mask, snap, o));
}

// Hot metal: the snapshot's temperature (K) is shown in °C, on the range the caller sets (one
// scale for a warm and a cold pour); a snapshot without temperatures is refused.
TEST(ParticlePicture, TemperatureInCelsiusOnTheGivenScale) {
  PointCloud snap;
  snap.points = {Vec3(0.01, 0.01, 0), Vec3(0.02, 0.01, 0), Vec3(0.03, 0.01, 0)};
  snap.add_field("kind", 1, true).values = {0, 1, 0};  // the wall particle is left out
  snap.add_field("temperature", 1).values = {973.15, 900.0, 903.15};
  ParticlePictureOptions o;
  o.field = ParticleField::Temperature;
  o.low = 557;
  o.high = 713;
  const ParticleValues v = particle_values(snap, o);
  ASSERT_EQ(v.fluid.size(), 2u);
  EXPECT_NEAR(v.value[0], 700.0, 1e-9);
  EXPECT_NEAR(v.value[1], 630.0, 1e-9);
  EXPECT_EQ(v.low, 557);
  EXPECT_EQ(v.high, 713);
  snap.fields.pop_back();
  EXPECT_THROW(particle_values(snap, o), InputError);
}
