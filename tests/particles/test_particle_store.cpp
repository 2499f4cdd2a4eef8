// SPDX-License-Identifier: MIT
// The particle sets' whole-particle operations move every field: a new field that one of them
// forgot would be lost when particles migrate between MPI ranks or are merged on a resume.
#include <gtest/gtest.h>

#include "ladle/particles/particle_store.hpp"

using namespace ladle;

namespace {
// Every field of particle i set from i, so that a field left behind shows.
FluidParticles numbered(size_t n) {
  FluidParticles f;
  f.with_strain = true;
  f.with_enthalpy = true;
  f.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const double k = double(i) + 1;
    f.x[i] = Vec3(k, 0, 0), f.v[i] = Vec3(0, k, 0), f.v_half[i] = Vec3(0, 0, k), f.a[i] = Vec3(k, k, 0);
    f.rho[i] = 1000 + k, f.rho_half[i] = 2000 + k, f.drho[i] = 3000 + k, f.p[i] = 4000 + k, f.m[i] = 5000 + k;
    f.strain[i] = {k, k, k, k, k, -k};
    f.id[i] = std::int64_t(10 * i);
    f.enthalpy[i] = 6000 + k, f.enthalpy_rate[i] = 7000 + k;
  }
  return f;
}

void expect_particle(const FluidParticles& f, size_t i, const FluidParticles& ref, size_t j) {
  EXPECT_EQ(f.x[i], ref.x[j]);
  EXPECT_EQ(f.v[i], ref.v[j]);
  EXPECT_EQ(f.v_half[i], ref.v_half[j]);
  EXPECT_EQ(f.a[i], ref.a[j]);
  EXPECT_EQ(f.rho[i], ref.rho[j]);
  EXPECT_EQ(f.rho_half[i], ref.rho_half[j]);
  EXPECT_EQ(f.drho[i], ref.drho[j]);
  EXPECT_EQ(f.p[i], ref.p[j]);
  EXPECT_EQ(f.m[i], ref.m[j]);
  EXPECT_EQ(f.strain[i], ref.strain[j]);
  EXPECT_EQ(f.id[i], ref.id[j]);
  EXPECT_EQ(f.enthalpy[i], ref.enthalpy[j]);
  EXPECT_EQ(f.enthalpy_rate[i], ref.enthalpy_rate[j]);
}
}  // namespace

TEST(FluidParticles, KeepMovesEveryFieldInOrder) {
  const FluidParticles ref = numbered(6);
  FluidParticles f = ref;
  f.copy.assign(6, 0);
  f.keep({0, 1, 1, 0, 0, 1});
  ASSERT_EQ(f.size(), 3u);
  EXPECT_TRUE(f.copy.empty());
  expect_particle(f, 0, ref, 1);
  expect_particle(f, 1, ref, 2);
  expect_particle(f, 2, ref, 5);
}

TEST(FluidParticles, AppendFromTakesEveryField) {
  const FluidParticles ref = numbered(4);
  FluidParticles f = numbered(2);
  EXPECT_EQ(f.append_from(ref, 3), 2u);
  EXPECT_EQ(f.append_from(ref, 0), 3u);
  ASSERT_EQ(f.size(), 4u);
  expect_particle(f, 2, ref, 3);
  expect_particle(f, 3, ref, 0);
}

TEST(GhostParticles, HoldKeepsAndTakesInTheMeshOrder) {
  GhostParticles g, more;
  for (std::uint32_t id : {7u, 2u, 9u}) {
    g.x.emplace_back(id, 0, 0), g.detecting_point.emplace_back(0, id, 0), g.normal.emplace_back(0, 0, id);
    g.id.push_back(id);
  }
  for (std::uint32_t id : {4u, 1u}) {
    more.x.emplace_back(id, 0, 0), more.detecting_point.emplace_back(0, id, 0), more.normal.emplace_back(0, 0, id);
    more.id.push_back(id);
  }
  g.hold({1, 0, 1}, more);  // drops 2, takes 4 and 1
  ASSERT_EQ(g.size(), 4u);
  const std::uint32_t expected[] = {1, 4, 7, 9};
  for (size_t a = 0; a < 4; ++a) {
    EXPECT_EQ(g.id[a], expected[a]);
    EXPECT_EQ(g.x[a], Vec3(expected[a], 0, 0));
    EXPECT_EQ(g.detecting_point[a], Vec3(0, expected[a], 0));
    EXPECT_EQ(g.normal[a], Vec3(0, 0, expected[a]));
  }
}

TEST(WallParticles, HoldKeepsTheAreaWhereItIsKept) {
  WallParticles w, more;
  w.x = {Vec3(3, 0, 0), Vec3(5, 0, 0)}, w.area = {30, 50}, w.id = {3, 5};
  more.x = {Vec3(4, 0, 0)}, more.area = {40}, more.id = {4};
  w.hold({1, 1}, more);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w.id, (std::vector<std::uint32_t>{3, 4, 5}));
  EXPECT_EQ(w.area, (std::vector<Real>{30, 40, 50}));
  WallParticles plain, none;
  plain.x = {Vec3(1, 0, 0)}, plain.id = {1};
  plain.hold({0}, none);
  EXPECT_EQ(plain.size(), 0u);
  EXPECT_TRUE(plain.area.empty());
}
