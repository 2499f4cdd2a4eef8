// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <array>

#include "ladle/kernels/cubic_spline.hpp"
#include "ladle/neighbors/cell_grid.hpp"
#include "ladle/physics/artificial_viscosity.hpp"
#include "ladle/physics/eos_tait.hpp"
#include "ladle/physics/fluid_rates.hpp"
#include "ladle/physics/lennard_jones.hpp"

using namespace ladle;

TEST(TaitEos, Equation11) {
  TaitEos eos(1000.0, 40.0);
  EXPECT_DOUBLE_EQ(eos.p0, 1000.0 * 1600.0 / 7.0);
  EXPECT_DOUBLE_EQ(eos.pressure(1000.0), 0.0);
  EXPECT_NEAR(eos.pressure(1010.0), eos.p0 * (std::pow(1.01, 7) - 1), 1e-9);
  EXPECT_NEAR(eos.density(eos.pressure(1003.7)), 1003.7, 1e-9);
  // c^2 = dp/drho at rho0.
  EXPECT_NEAR((eos.pressure(1000.001) - eos.pressure(999.999)) / 0.002, 1600.0, 1e-3);
}

TEST(TaitEos, TensionFloor) {
  TaitEos unbounded(1000.0, 40.0);
  EXPECT_LT(unbounded.pressure(900.0), -0.5 * unbounded.p0);  // Eq. (11) alone: (0.9)^7 - 1 = -0.52
  TaitEos floored(1000.0, 40.0, 0.1);
  EXPECT_DOUBLE_EQ(floored.min_pressure, -0.1 * floored.p0);
  EXPECT_DOUBLE_EQ(floored.pressure(900.0), -0.1 * floored.p0);
  // Above the floor nothing changes, compression included.
  EXPECT_DOUBLE_EQ(floored.pressure(995.0), unbounded.pressure(995.0));
  EXPECT_DOUBLE_EQ(floored.pressure(1020.0), unbounded.pressure(1020.0));
  TaitEos no_tension(1000.0, 40.0, 0.0);
  EXPECT_DOUBLE_EQ(no_tension.pressure(999.0), 0.0);
}

TEST(LennardJones, Equation16) {
  LennardJones lj{0.25e-3, 20.0, 12.0, 4.0};
  EXPECT_EQ(lj.factor(0.26e-3), 0.0);   // beyond r0: nothing
  EXPECT_EQ(lj.factor(0.25e-3), 0.0);   // (r0/r)^a - (r0/r)^b = 0 at r0
  const double r = 0.2e-3, s = 0.25 / 0.2;
  EXPECT_NEAR(lj.factor(r), 20.0 * (std::pow(s, 12) - std::pow(s, 4)) / (r * r), 1e-6);
  EXPECT_GT(lj.factor(r), 0.0);          // repulsive along x_ij
}

TEST(ArtificialViscosity, OnlyApproaching) {
  ArtificialViscosity av{1.0, 2.0, 0.1, 1e-4};
  EXPECT_EQ(av.pi_ij(+0.5, 0.01, 40, 1000), 0.0);
  const double phi = 0.1 * -0.5 / (0.01 + 1e-4);
  EXPECT_DOUBLE_EQ(av.pi_ij(-0.5, 0.01, 40, 1000), (-1.0 * 40 * phi + 2.0 * phi * phi) / 1000);
}

// A uniform lattice in linear shear u = (g y, 0): the SPH strain rate gives eps_xy = g in the
// interior, continuity gives zero, and a uniform pressure gives zero pressure force.
TEST(FluidRates, StrainRateOfLinearShearAndUniformPressure) {
  const double dx = 0.01, h = 1.3 * dx, shear = 2.0;
  CubicSpline k(h, 2);
  std::vector<Vec3> x, v;
  std::vector<double> rho, p, m;
  for (int j = 0; j < 15; ++j)
    for (int i = 0; i < 15; ++i) {
      x.emplace_back((i + 0.5) * dx, (j + 0.5) * dx, 0);
      v.emplace_back(shear * x.back().y(), 0, 0);
      rho.push_back(1000);
      p.push_back(500);
      m.push_back(1000 * dx * dx);
    }
  CellGrid grid;
  grid.configure(Vec3(0, 0, -h), Vec3(0.15, 0.15, h), 2 * h, 2);
  grid.build(x);
  std::vector<std::array<double, 6>> strain(x.size());
  std::vector<double> drho(x.size());
  std::vector<Vec3> a(x.size());
  SphSource src{&grid, x.data(), v.data(), rho.data(), p.data(), m.data(), strain.data(), nullptr};
  SphTargets t{&grid, x.data(), v.data(), rho.data(), p.data(), m.data(), nullptr};
  std::array<SphSource, 1> sources{src};
  density_rate_and_strain(k, t, 0, x.size(), sources, drho.data(), strain.data());
  MomentumParameters mp;
  mp.viscosity = 0.0;
  mp.av = ArtificialViscosity{0.0, 0.0, h, 0.01 * h * h};
  acceleration(k, t, strain.data(), 0, x.size(), sources, nullptr, nullptr, mp, a.data());
  const size_t centre = 7 * 15 + 7;
  // The lattice sum of V_j x_ji (x) grad W is -I only to about 1 % at h = 1.3 dx.
  EXPECT_NEAR(strain[centre][3], shear, 0.02 * shear);
  EXPECT_NEAR(strain[centre][0], 0.0, 1e-9);
  EXPECT_NEAR(drho[centre], 0.0, 1e-9);
  EXPECT_LT(a[centre].norm(), 1e-9);
}
