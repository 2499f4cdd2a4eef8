// SPDX-License-Identifier: MIT
#pragma once
/// Wendland C2 kernel (Wendland 1995; normalisation as in Dehnen & Aly 2012, support 2h):
///   W(q) = alpha_d (1 - q/2)^4 (2q + 1), 0 <= q < 2, with alpha_d = 7/(4 pi h^2) in 2D and
///   21/(16 pi h^3) in 3D. An option beside the seed paper's cubic spline (no pairing instability).
#include <algorithm>
#include <cmath>
#include <numbers>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace ladle {

struct WendlandC2 {
  double h = 1.0;
  double alpha = 1.0;
  double inv_h = 1.0;

  WendlandC2(double smoothing_length, int dimension)
      : h(smoothing_length),
        alpha(dimension == 2 ? 7.0 / (4.0 * std::numbers::pi * h * h) : 21.0 / (16.0 * std::numbers::pi * h * h * h)),
        inv_h(1.0 / smoothing_length) {}

  double support() const { return 2.0 * h; }

  double w(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return alpha * t * t * t * t * (2.0 * q + 1.0);
  }

  /// (dW/dr) / r = alpha * (-5 q (1 - q/2)^3) / (h r) = -5 alpha (1 - q/2)^3 / h^2.
  /// Branch-free (the factor (1 - q/2) is clamped at 0 beyond the support), so that a pair loop
  /// vectorises; T = float serves the mixed-precision pair loop.
  template <class T = double>
  T grad_factor(T r) const {
    const T ih = T(inv_h);
    const T t = std::max(T(1) - T(0.5) * r * ih, T(0));
    return T(-5) * T(alpha) * t * t * t * ih * ih;
  }
#if defined(__AVX512F__)
  /// grad_factor for eight distances, for the AVX-512 span pair loop (physics/span_pairs_avx512.hpp).
  __m512d grad_factor_x8(__m512d r) const {
    const __m512d ih = _mm512_set1_pd(inv_h);
    const __m512d t =
        _mm512_maskz_max_pd(__mmask8(0xFF), _mm512_set1_pd(1.0) - _mm512_set1_pd(0.5) * r * ih, _mm512_setzero_pd());
    return _mm512_set1_pd(-5.0 * alpha) * t * t * t * ih * ih;
  }
#endif
};

}  // namespace ladle
