// SPDX-License-Identifier: MIT
#pragma once
/// Cubic spline kernel, Eq. (3) of the seed paper (Cao, Zhou, Jiang 2015), after Liu & Liu (2003):
///   W(q) = alpha_d * { 2/3 - q^2 + q^3/2 (0 <= q < 1);  (2 - q)^3 / 6 (1 <= q < 2);  0 (q >= 2) }
/// with q = r / h and alpha_d = 15 / (7 pi h^2) in 2D, 3 / (2 pi h^3) in 3D. Support radius 2h.
#include <cmath>
#include <numbers>

namespace ladle {

struct CubicSpline {
  double h = 1.0;
  double alpha = 1.0;  ///< alpha_d of Eq. (3)
  double inv_h = 1.0;

  CubicSpline(double smoothing_length, int dimension)
      : h(smoothing_length),
        alpha(dimension == 2 ? 15.0 / (7.0 * std::numbers::pi * h * h) : 3.0 / (2.0 * std::numbers::pi * h * h * h)),
        inv_h(1.0 / smoothing_length) {}

  double support() const { return 2.0 * h; }

  double w(double r) const {
    const double q = r * inv_h;
    if (q < 1.0) return alpha * (2.0 / 3.0 - q * q + 0.5 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return alpha * t * t * t / 6.0;
    }
    return 0.0;
  }

  /// (dW/dr) / r: multiply by x_ij to get grad_i W_ij. Finite at r = 0.
  double grad_factor(double r) const {
    const double q = r * inv_h;
    if (q < 1.0) return alpha * inv_h * inv_h * (-2.0 + 1.5 * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return r > 0 ? -alpha * inv_h * 0.5 * t * t / r : 0.0;
    }
    return 0.0;
  }
};

}  // namespace ladle
