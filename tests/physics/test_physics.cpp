// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>
#include <omp.h>

#include <array>
#include <cstdio>
#include <cmath>
#include <random>
#include <vector>

#include "ladle/kernels/cubic_spline.hpp"
#include "ladle/kernels/wendland_c2.hpp"
#include "ladle/neighbors/cell_grid.hpp"
#include "ladle/physics/artificial_viscosity.hpp"
#include "ladle/physics/eos_tait.hpp"
#include "ladle/physics/fluid_rates.hpp"
#include "ladle/physics/lennard_jones.hpp"
#include "ladle/physics/span_pairs_avx512.hpp"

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
  // The density carried is floored where the pressure is: below it, torn liquid.
  EXPECT_NEAR(floored.pressure(floored.min_density), floored.min_pressure, 1e-9 * floored.p0);
  EXPECT_DOUBLE_EQ(floored.carried(900.0), floored.min_density);
  EXPECT_DOUBLE_EQ(floored.carried(990.0), 990.0);
  EXPECT_DOUBLE_EQ(no_tension.carried(999.0), 1000.0);
  EXPECT_DOUBLE_EQ(unbounded.carried(100.0), 100.0);
  EXPECT_DOUBLE_EQ(TaitEos(1000.0, 40.0, 2.0).carried(100.0), 100.0);  // a floor under -p0: no density floor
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

// A block of fluid on a floor and against a wall, with two layers of ghosts (some inactive) and
// Type I wall particles, ordered by cell as the solver keeps them, for the rate loops below.
// `still`: a column of still water 0.3 m deep (hydrostatic density, velocities of 1 cm/s, the
// sound speed of a casting case, 10 sqrt(2 g H)); otherwise random densities (±0.5 %) and
// velocities (±1 m/s).
template <int D>
struct RateFixture {
  struct Set {
    std::vector<Vec3> x, v;
    std::vector<double> rho, p, m, inv_rho, p_rho2;
    std::vector<std::uint8_t> active;
    CellGrid grid;
  };
  double dx = 0.01, h = 1.3 * dx;
  CubicSpline k{1.3 * 0.01, D};
  Set fluid, ghosts;
  std::vector<Vec3> walls;
  CellGrid wall_grid;
  MomentumParameters mp;
  DensityDiffusion diffusion;

  explicit RateFixture(bool still) {
    const double c0 = still ? 10.0 * std::sqrt(2 * 9.81 * 0.3) : 20.0;
    TaitEos eos{1000.0, c0};
    std::mt19937 rng(5 + D);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int n_side = D == 2 ? 14 : 7;
    const double top = n_side * dx;
    const Vec3 lo(-4 * dx, -4 * dx, D == 3 ? -4 * dx : -h), hi(0.16, 0.16, D == 3 ? 0.11 : h);
    const double speed = still ? 0.01 : 1.0;
    auto add = [&](Set& s, const Vec3& x, bool ghost) {
      s.x.push_back(x);
      s.v.emplace_back(speed * u(rng), speed * u(rng), D == 3 ? speed * u(rng) : 0.0);
      // Still: rho0 (1 + g (depth below 0.3 m of head) / c0^2) from Tait's law, linearised.
      const double depth = 0.3 - top + (top - x[1]);
      s.rho.push_back(still ? 1000.0 * (1.0 + 9.81 * depth / (c0 * c0)) : 1000.0 + 5.0 * u(rng));
      s.p.push_back(eos.pressure(s.rho.back()));
      s.m.push_back(1000.0 * std::pow(dx, D));
      s.active.push_back(!ghost || u(rng) > -0.5);
    };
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
    wall_grid.configure(lo, hi, h, D, -1, 1);
    wall_grid.build(walls);
    mp.gravity = Vec3(0, -9.81, 0);
    mp.viscosity = 1e-3;
    mp.sound_speed = c0;
    mp.model = ViscosityModel::Morris;
    mp.av = ArtificialViscosity{0.1, 0.0, h, 0.01 * h * h};
    mp.lj = LennardJones{0.25 * dx, 20.0, 12.0, 4.0};
    mp.eta2 = 0.01 * h * h;
    diffusion = DensityDiffusion{2.0 * 0.1 * h * c0, 0.01 * h * h, 1000.0 * mp.gravity / (c0 * c0)};
  }
  static SphSource source(const Set& s, bool with_active) {
    return SphSource{&s.grid, s.x.data(), s.v.data(), s.rho.data(), s.p.data(), s.m.data(), nullptr,
                     with_active ? s.active.data() : nullptr, s.inv_rho.data(), s.p_rho2.data()};
  }
  std::array<SphSource, 2> sources() const { return {source(fluid, false), source(ghosts, true)}; }
  SphTargets targets() const {
    return SphTargets{&fluid.grid, fluid.x.data(), fluid.v.data(), fluid.rho.data(), fluid.p.data(), fluid.m.data(),
                      nullptr};
  }
  size_t size() const { return fluid.x.size(); }
  template <class P>
  void fused(std::vector<double>& drho, std::vector<Vec3>& a, ThreadPartition& partition) const {
    drho.assign(size(), 0.0);
    a.assign(size(), Vec3::Zero());
    fused_rates<D, false, CubicSpline, 2, P>(k, targets(), 0, size(), sources(), &wall_grid, walls.data(), mp,
                                             diffusion, drho.data(), a.data(), partition);
  }
};

// The fused rate loop (packed pairs, padding, the static grids' stencil marks) computes what
// the general two-pass loops compute, Morris viscosity and density diffusion included, with
// fluid, ghost (some inactive) and wall sources; and the marks change no bit.
template <int D>
void fused_matches_general() {
  RateFixture<D> fx(false);
  const size_t n = fx.size();
  std::vector<double> drho_general(n), drho_fused, drho_marked;
  std::vector<Vec3> a_general(n), a_fused, a_marked;
  density_rate_and_strain(fx.k, fx.targets(), 0, n, fx.sources(), drho_general.data(), nullptr, fx.diffusion);
  acceleration(fx.k, fx.targets(), nullptr, 0, n, fx.sources(), &fx.wall_grid, fx.walls.data(), fx.mp,
               a_general.data());
  ThreadPartition partition;
  fx.template fused<double>(drho_fused, a_fused, partition);
  fx.ghosts.grid.mark_stencils_with_particles();
  fx.wall_grid.mark_stencils_with_particles();
  partition.rebalance(omp_get_max_threads());  // the second call runs on a rebalanced split
  fx.template fused<double>(drho_marked, a_marked, partition);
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

// Targets marked inactive (on MPI ranks, the halo copies) are skipped and written zero; every
// other target's rates are the same to the bit as without the mask.
template <int D>
void inactive_targets_are_skipped() {
  RateFixture<D> fx(false);
  const size_t n = fx.size();
  ThreadPartition partition;
  std::vector<double> drho_all, drho_masked(n);
  std::vector<Vec3> a_all, a_masked(n);
  fx.template fused<double>(drho_all, a_all, partition);
  std::vector<std::uint8_t> own(n);
  for (size_t i = 0; i < n; ++i) own[i] = i % 3 != 0;
  SphTargets t = fx.targets();
  t.active = own.data();
  fused_rates<D, false, CubicSpline, 2, double>(fx.k, t, 0, n, fx.sources(), &fx.wall_grid, fx.walls.data(), fx.mp,
                                                fx.diffusion, drho_masked.data(), a_masked.data(), partition);
  for (size_t i = 0; i < n; ++i) {
    ASSERT_EQ(drho_masked[i], own[i] ? drho_all[i] : 0.0) << "particle " << i;
    ASSERT_EQ(a_masked[i], own[i] ? a_all[i] : Vec3::Zero()) << "particle " << i;
    if (!own[i]) {
      ASSERT_NE(a_all[i], Vec3::Zero());  // the skipped ones did have rates
    }
  }
}
TEST(FluidRates, InactiveTargetsAreSkippedAndTheOthersUnchanged2D) { inactive_targets_are_skipped<2>(); }
TEST(FluidRates, InactiveTargetsAreSkippedAndTheOthersUnchanged3D) { inactive_targets_are_skipped<3>(); }

// The mixed-precision loop (float pair terms) against the double one, on still water and on a
// splashing state. The bounds are what matters to a step: an acceleration error far below
// gravity, and a density-rate error that moves rho by far less than the 0.1 % of a weakly
// compressible fluid's density noise in the CFL step h / c0.
template <int D>
void mixed_precision_error(bool still, double max_accel_error, double max_density_change) {
  const RateFixture<D> fx(still);
  ThreadPartition partition;
  std::vector<double> drho_double, drho_mixed;
  std::vector<Vec3> a_double, a_mixed;
  fx.template fused<double>(drho_double, a_double, partition);
  fx.template fused<float>(drho_mixed, a_mixed, partition);
  double a_err = 0, drho_err = 0, a_scale = 0;
  for (size_t i = 0; i < fx.size(); ++i) {
    a_err = std::max(a_err, (a_mixed[i] - a_double[i]).norm());
    a_scale = std::max(a_scale, a_double[i].norm());
    drho_err = std::max(drho_err, std::abs(drho_mixed[i] - drho_double[i]));
  }
  ASSERT_GT(a_scale, 1.0);  // the loop did compute something
  const double dt = 0.2 * fx.h / fx.mp.sound_speed;
  std::printf("mixed precision, %dD %s: max |da| %.3g m/s2 (%.2g g), max |drho| error x dt / rho0 %.3g\n", D,
              still ? "still water" : "splash", a_err, a_err / 9.81, drho_err * dt / 1000.0);
  EXPECT_LT(a_err, max_accel_error * 9.81);
  EXPECT_LT(drho_err * dt / 1000.0, max_density_change);
}

// The span pair loop's kernel gradients (AVX-512, eight distances at a time) are the kernels'
// grad_factor to rounding, for both kernels, inside the support, at its edge and beyond it.
// The loop itself is FusedLoopMatchesGeneralLoops3D's (the cubic spline): this test's binary is
// built as the step is, so on an AVX-512 machine the 3D fused loop is the span loop.
TEST(FluidRates, SpanPairKernelGradientsMatchTheKernels) {
#if LADLE_SPAN_PAIRS_AVX512
  std::printf("3D fused loop: the span pair loop (AVX-512)\n");
  const double h = 0.013;
  auto check = [&](const auto& kernel, const char* name) {
    double worst = 0.0, scale = 0.0;
    for (int k = 0; k < 300; ++k) {
      alignas(64) double r[8], g[8];
      for (int l = 0; l < 8; ++l) r[l] = (8 * k + l) * (2.2 * h / 2400.0);  // to 1.1 supports
      _mm512_store_pd(g, kernel.grad_factor_x8(_mm512_load_pd(r)));
      for (int l = 0; l < 8; ++l) {
        const double want = kernel.grad_factor(r[l]);
        scale = std::max(scale, std::abs(want));
        worst = std::max(worst, std::abs(g[l] - want));
        if (r[l] >= kernel.support()) {
          ASSERT_EQ(g[l], 0.0) << name << " at r = " << r[l];
        }
      }
    }
    EXPECT_LT(worst, 1e-13 * scale) << name;
  };
  check(CubicSpline(h, 3), "cubic spline");
  check(WendlandC2(h, 3), "Wendland C2");
#else
  GTEST_SKIP() << "built without AVX-512: the 3D fused loop packs its pairs";
#endif
}

TEST(FluidRates, FusedLoopMatchesGeneralLoops2D) { fused_matches_general<2>(); }
TEST(FluidRates, FusedLoopMatchesGeneralLoops3D) { fused_matches_general<3>(); }
// Measured 2026-12-20: still water 8e-6 g and 2e-11 (2D), 1.1e-5 g and 3e-11 (3D); the splash
// 6e-6 g and 4e-9. The bounds leave about ten times that.
TEST(FluidRates, MixedPrecisionStillWater2D) { mixed_precision_error<2>(true, 1e-4, 5e-10); }
TEST(FluidRates, MixedPrecisionStillWater3D) { mixed_precision_error<3>(true, 1e-4, 5e-10); }
TEST(FluidRates, MixedPrecisionSplash3D) { mixed_precision_error<3>(false, 1e-4, 5e-8); }
