// SPDX-License-Identifier: MIT
#pragma once
/// Cubic spline kernel, Eq. (3) of the seed paper (Cao, Zhou, Jiang 2015), after Liu & Liu (2003):
///   W(q) = alpha_d * { 2/3 - q^2 + q^3/2 (0 <= q < 1);  (2 - q)^3 / 6 (1 <= q < 2);  0 (q >= 2) }
/// with q = r / h and alpha_d = 15 / (7 pi h^2) in 2D, 3 / (2 pi h^3) in 3D. Support radius 2h.
#include <algorithm>
#include <cmath>
#include <numbers>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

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

  /// W(r) as w() gives it, bit for bit, without a branch: both pieces computed and one selected,
  /// so that a loop over a row of grid cells vectorises (voids/cavity_grid.cpp's colour).
  double w_selected(double r) const {
    const double q = r * inv_h;
    const double inner = alpha * (2.0 / 3.0 - q * q + 0.5 * q * q * q);
    const double t = std::max(2.0 - q, 0.0);
    const double outer = alpha * t * t * t / 6.0;
    return q < 1.0 ? inner : outer;
  }

  /// (dW/dr) / r: multiply by x_ij to get grad_i W_ij. Finite at r = 0.
  /// Branch-free, so that a pair loop vectorises on any SIMD width: both pieces are computed
  /// and one selected (the outer piece's division is unconditional, never speculated). T = float
  /// serves the mixed-precision pair loop (physics/fluid_rates.hpp); the coefficients are
  /// rounded to T once per call, which the loop hoists.
  template <class T = double>
  T grad_factor(T r) const {
    const T ih = T(inv_h), q = r * ih;
    const T inner = T(alpha) * ih * ih * (T(-2) + T(1.5) * q);
    const T t = std::max(T(2) - q, T(0));
    const T outer = T(-0.5) * T(alpha) * ih * t * t / std::max(r, T(1e-30));
    return q < T(1) ? inner : outer;
  }
#if defined(__AVX512F__)
  /// grad_factor for eight distances, for the AVX-512 span pair loop
  /// (physics/span_pairs_avx512.hpp). The zero-masked max: GCC 12 reports the unmasked form's
  /// undefined start vector as maybe uninitialised.
  __m512d grad_factor_x8(__m512d r) const {
    const __m512d ih = _mm512_set1_pd(inv_h), a = _mm512_set1_pd(alpha), q = _mm512_mul_pd(r, ih);
    const __m512d inner = a * ih * ih * (_mm512_set1_pd(-2.0) + _mm512_set1_pd(1.5) * q);
    const __m512d t = _mm512_maskz_max_pd(__mmask8(0xFF), _mm512_set1_pd(2.0) - q, _mm512_setzero_pd());
    const __m512d outer =
        _mm512_set1_pd(-0.5) * a * ih * t * t / _mm512_maskz_max_pd(__mmask8(0xFF), r, _mm512_set1_pd(1e-30));
    return _mm512_mask_blend_pd(_mm512_cmp_pd_mask(q, _mm512_set1_pd(1.0), _CMP_LT_OQ), outer, inner);
  }
#endif
};

}  // namespace ladle
