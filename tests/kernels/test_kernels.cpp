// SPDX-License-Identifier: MIT
// Kernel normalisation (integral of W is 1), vanishing gradient sum on a lattice, and the
// gradient against a finite difference, for both kernels in 2D and 3D.
#include <gtest/gtest.h>

#include "ladle/core/types.hpp"
#include "ladle/kernels/cubic_spline.hpp"
#include "ladle/kernels/wendland_c2.hpp"

using namespace ladle;

template <class K>
class KernelTest : public ::testing::Test {};
using Kernels = ::testing::Types<CubicSpline, WendlandC2>;
TYPED_TEST_SUITE(KernelTest, Kernels);

TYPED_TEST(KernelTest, IntegratesToOne) {
  for (int dim : {2, 3}) {
    const double h = 1.0;
    TypeParam k(h, dim);
    // Midpoint rule on a fine lattice over the support.
    const double s = 0.02;
    const int n = int(2.0 * h / s) + 1;
    double sum = 0.0;
    for (int i = -n; i < n; ++i)
      for (int j = -n; j < n; ++j)
        for (int l = (dim == 3 ? -n : 0); l < (dim == 3 ? n : 1); ++l) {
          Vec3 x((i + 0.5) * s, (j + 0.5) * s, dim == 3 ? (l + 0.5) * s : 0.0);
          sum += k.w(x.norm());
        }
    sum *= dim == 3 ? s * s * s : s * s;
    EXPECT_NEAR(sum, 1.0, 1e-4) << "dimension " << dim;
  }
}

TYPED_TEST(KernelTest, GradientSumVanishesOnLattice) {
  for (int dim : {2, 3}) {
    const double dx = 1.0, h = 1.3;
    TypeParam k(h, dim);
    Vec3 sum = Vec3::Zero();
    double scale = 0.0;
    const Vec3 xi(0.0, 0.0, 0.0);
    for (int i = -4; i <= 4; ++i)
      for (int j = -4; j <= 4; ++j)
        for (int l = (dim == 3 ? -4 : 0); l <= (dim == 3 ? 4 : 0); ++l) {
          Vec3 xj(i * dx, j * dx, l * dx);
          Vec3 d = xi - xj;
          Vec3 g = k.grad_factor(d.norm()) * d;
          sum += g;
          scale += g.norm();
        }
    EXPECT_LT(sum.norm(), 1e-12 * scale) << "dimension " << dim;
    EXPECT_GT(scale, 0.0);
  }
}

TYPED_TEST(KernelTest, GradientMatchesFiniteDifference) {
  TypeParam k(1.0, 2);
  for (double r : {0.1, 0.5, 0.99, 1.01, 1.5, 1.9}) {
    const double e = 1e-6;
    const double fd = (k.w(r + e) - k.w(r - e)) / (2 * e);
    EXPECT_NEAR(k.grad_factor(r) * r, fd, 1e-6) << "r = " << r;
  }
  EXPECT_EQ(k.w(2.0), 0.0);
  EXPECT_EQ(k.grad_factor(2.5), 0.0);
}

TEST(CubicSpline, PaperNormalisation) {
  // alpha_d of Eq. (3): 15/(7 pi h^2) in 2D, 3/(2 pi h^3) in 3D; W(0) = 2/3 alpha_d.
  CubicSpline k2(2.0, 2), k3(2.0, 3);
  EXPECT_DOUBLE_EQ(k2.w(0.0), 2.0 / 3.0 * 15.0 / (7.0 * M_PI * 4.0));
  EXPECT_DOUBLE_EQ(k3.w(0.0), 2.0 / 3.0 * 3.0 / (2.0 * M_PI * 8.0));
}

TEST(CubicSpline, TheBranchFreeValueIsTheSameToTheBit) {
  // w_selected serves the colour's vectorised rows (voids/cavity_grid.cpp), which must give
  // ladle-post's and the air model's pores exactly as w does: both pieces, their joins at
  // q = 1 and 2, the support's edge and past it.
  for (int d : {2, 3}) {
    const CubicSpline k(1.3e-3, d);
    for (int n = 0; n <= 30000; ++n) {
      const double r = 3.0 * k.h * n / 30000.0;
      ASSERT_EQ(k.w_selected(r), k.w(r)) << "r = " << r << ", d = " << d;
    }
    for (double q : {1.0, 2.0}) {
      const double r = q * k.h;
      for (double s : {std::nextafter(r, 0.0), r, std::nextafter(r, 1.0)}) ASSERT_EQ(k.w_selected(s), k.w(s)) << "r = " << s;
    }
  }
}
