// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>
#include <omp.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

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

// The fused rate loop (packed pairs, padding, the static grids' stencil marks) computes what
// the general two-pass loops compute, Morris viscosity and density diffusion included, with
// fluid, ghost (some inactive) and wall sources; and the marks change no bit.
template <int D>
void fused_matches_general() {
  const double dx = 0.01, h = 1.3 * dx;
  CubicSpline k(h, D);
  TaitEos eos{1000.0, 20.0};
  std::mt19937 rng(5 + D);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n_side = D == 2 ? 14 : 7;
  const Vec3 lo(-4 * dx, -4 * dx, D == 3 ? -4 * dx : -h), hi(0.16, 0.16, D == 3 ? 0.11 : h);
  struct Set {
    std::vector<Vec3> x, v;
    std::vector<double> rho, p, m, inv_rho, p_rho2;
    std::vector<std::uint8_t> active;
    CellGrid grid;
  };
  auto add = [&](Set& s, const Vec3& x, bool ghost) {
    s.x.push_back(x);
    s.v.emplace_back(u(rng), u(rng), D == 3 ? u(rng) : 0.0);
    s.rho.push_back(1000.0 + 5.0 * u(rng));
    s.p.push_back(eos.pressure(s.rho.back()));
    s.m.push_back(1000.0 * std::pow(dx, D));
    s.active.push_back(!ghost || u(rng) > -0.5);
  };
  Set fluid, ghosts;
  for (int kk = 0; kk < (D == 3 ? n_side : 1); ++kk)
    for (int j = 0; j < n_side; ++j)
      for (int i = 0; i < n_side; ++i) {
        const Vec3 base((i + 0.5) * dx, (j + 0.5) * dx, D == 3 ? (kk + 0.5) * dx : 0.0);
        add(fluid, base + 0.2 * dx * Vec3(u(rng), u(rng), D == 3 ? u(rng) : 0.0), false);
      }
  // Two ghost layers below the floor y = 0 and left of the wall x = 0.
  for (int kk = 0; kk < (D == 3 ? n_side : 1); ++kk)
    for (int j = -2; j < n_side; ++j)
      for (int i = -2; i < n_side; ++i)
        if (i < 0 || j < 0) add(ghosts, Vec3((i + 0.5) * dx, (j + 0.5) * dx, D == 3 ? (kk + 0.5) * dx : 0.0), true);
  // Type I wall particles on the floor at dx/2; one fluid particle within r0 of it.
  std::vector<Vec3> walls;
  for (int i = 0; i < 2 * n_side; ++i) walls.emplace_back((i + 0.5) * 0.5 * dx, 0.0, D == 3 ? 0.5 * dx : 0.0);
  fluid.x[0] = Vec3(0.5 * 0.5 * dx + 0.001, 0.002, D == 3 ? 0.5 * dx : 0.0);
  // Cell order, as the solver keeps it, then an identity order.
  for (Set* s : {&fluid, &ghosts}) {
    s->grid.configure(lo, hi, h, D, -1, 2);
    s->grid.build(s->x);
    const auto order = s->grid.order();
    auto reorder = [&](auto& f) {
      auto t = f;
      for (size_t q = 0; q < order.size(); ++q) t[q] = f[order[q]];
      f.swap(t);
    };
    reorder(s->x), reorder(s->v), reorder(s->rho), reorder(s->p), reorder(s->m), reorder(s->active);
    s->grid.build(s->x);
    for (size_t q = 0; q < s->x.size(); ++q) {
      s->inv_rho.push_back(1.0 / s->rho[q]);
      s->p_rho2.push_back(s->p[q] / (s->rho[q] * s->rho[q]));
    }
  }
  CellGrid wall_grid;
  wall_grid.configure(lo, hi, h, D, -1, 1);
  wall_grid.build(walls);
  auto source = [](const Set& s, bool with_active) {
    return SphSource{&s.grid, s.x.data(), s.v.data(), s.rho.data(), s.p.data(), s.m.data(), nullptr,
                     with_active ? s.active.data() : nullptr, s.inv_rho.data(), s.p_rho2.data()};
  };
  std::array<SphSource, 2> sources{source(fluid, false), source(ghosts, true)};
  SphTargets t{&fluid.grid, fluid.x.data(), fluid.v.data(), fluid.rho.data(), fluid.p.data(), fluid.m.data(), nullptr};
  MomentumParameters mp;
  mp.gravity = Vec3(0, -9.81, 0);
  mp.viscosity = 1e-3;
  mp.sound_speed = 20.0;
  mp.model = ViscosityModel::Morris;
  mp.av = ArtificialViscosity{0.1, 0.0, h, 0.01 * h * h};
  mp.lj = LennardJones{0.25 * dx, 20.0, 12.0, 4.0};
  mp.eta2 = 0.01 * h * h;
  const DensityDiffusion diffusion{2.0 * 0.1 * h * 20.0, 0.01 * h * h, 1000.0 * mp.gravity / (20.0 * 20.0)};
  const size_t n = fluid.x.size();
  std::vector<double> drho_general(n), drho_fused(n), drho_marked(n);
  std::vector<Vec3> a_general(n), a_fused(n), a_marked(n);
  density_rate_and_strain(k, t, 0, n, sources, drho_general.data(), nullptr, diffusion);
  acceleration(k, t, nullptr, 0, n, sources, &wall_grid, walls.data(), mp, a_general.data());
  ThreadPartition partition;
  fused_rates<D, false>(k, t, 0, n, sources, &wall_grid, walls.data(), mp, diffusion, drho_fused.data(), a_fused.data(),
                        partition);
  ghosts.grid.mark_stencils_with_particles();
  wall_grid.mark_stencils_with_particles();
  partition.rebalance(omp_get_max_threads());  // the second call runs on a rebalanced split
  fused_rates<D, false>(k, t, 0, n, sources, &wall_grid, walls.data(), mp, diffusion, drho_marked.data(), a_marked.data(),
                        partition);
  double a_scale = 0, drho_scale = 0;
  for (size_t i = 0; i < n; ++i) {
    a_scale = std::max(a_scale, a_general[i].norm());
    drho_scale = std::max(drho_scale, std::abs(drho_general[i]));
  }
  ASSERT_GT(a_scale, 1.0);
  for (size_t i = 0; i < n; ++i) {
    ASSERT_NEAR(drho_fused[i], drho_general[i], 1e-10 * drho_scale) << "particle " << i;
    ASSERT_LT((a_fused[i] - a_general[i]).norm(), 1e-10 * a_scale) << "particle " << i;
    ASSERT_EQ(drho_marked[i], drho_fused[i]);
    ASSERT_EQ(a_marked[i], a_fused[i]);
  }
}

TEST(FluidRates, FusedLoopMatchesGeneralLoops2D) { fused_matches_general<2>(); }
TEST(FluidRates, FusedLoopMatchesGeneralLoops3D) { fused_matches_general<3>(); }
