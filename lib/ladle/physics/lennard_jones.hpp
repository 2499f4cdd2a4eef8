// SPDX-License-Identifier: MIT
#pragma once
/// Lennard-Jones repulsion of Type I wall particles on fluid, Eq. (16) of the seed paper:
///   F_ij = B0 [ (r0/r)^a - (r0/r)^b ] x_ij / r^2  for r <= r0, else 0,
/// an acceleration (B0 in m2/s2). Defaults r0 = dx/4, B0 = 20 m2/s2, a = 12, b = 4.
#include <cmath>

namespace ladle {

struct LennardJones {
  double r0 = 0.25e-3;
  double b0 = 20.0;
  double a = 12.0;
  double b = 4.0;

  /// Factor f such that the acceleration on i is f * x_ij (x_ij = x_i - x_j).
  double factor(double r) const {
    if (r > r0 || r <= 0.0) return 0.0;
    const double s = r0 / r;
    return b0 * (std::pow(s, a) - std::pow(s, b)) / (r * r);
  }
};

}  // namespace ladle
