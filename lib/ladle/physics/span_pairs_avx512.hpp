// SPDX-License-Identifier: MIT
#pragma once
/// The fused rate loop's pair terms in 3D on AVX-512, straight from the candidates' cell spans
/// (issue 18): the same sums as the packed loop of physics/fluid_rates.hpp (Eqs. (6), (7), (10)
/// of the seed paper, Molteni & Colagrossi's diffusion, Morris's viscosity), with no candidate
/// filter and no packing. Each span of the ball's cells is a contiguous index range of its
/// source (the sources are in their grid's order), so eight candidates at a time are loaded as
/// they lie in memory: the positions and velocities as three vectors deinterleaved, the scalar
/// fields as one; a lane mask keeps the real neighbours (0 < r < support, active), and a masked
/// lane carries m_j = 0, so it adds nothing, as the packed loop's padding pairs do.
/// The packed loop spent about 8 ns a real pair filtering and packing against 1.4 ns of pair
/// terms; this one computes the terms for every candidate (2.49 a real pair in 3d-1.73) and
/// ran the 3D benchmark's step 1.36 times faster than the packed loop (docs/performance.md). The neighbours are the
/// same; the lanes sum them in another order than the packed loop's, so results agree to
/// rounding (tests/physics: FluidRates.FusedLoopMatchesGeneralLoops3D), and a target's sums
/// still do not depend on the thread count.
/// Built only where the compiler targets AVX-512 (-march=native on such a machine, or
/// -mavx512f -mavx512bw -mavx512vl): `kSpanPairsAvx512` says so.
#if defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512VL__)
#define LADLE_SPAN_PAIRS_AVX512 1
#include <immintrin.h>

#include <algorithm>
#include <array>
#include <cstdint>

#include "ladle/neighbors/sph_source.hpp"
#include "ladle/physics/artificial_viscosity.hpp"

namespace ladle {

inline constexpr bool kSpanPairsAvx512 = true;

// The unmasked intrinsics _mm512_sqrt_pd and _mm512_reduce_add_pd start from an undefined
// vector that GCC 12 reports as maybe uninitialised (-Werror): the zero-masked square root and
// a plain sum of the lanes do the same without one. Kernels give Kernel::grad_factor_x8.
/// The sum of the eight lanes.
inline double lane_sum(__m512d v) {
  alignas(64) double l[8];
  _mm512_store_pd(l, v);
  return ((l[0] + l[4]) + (l[2] + l[6])) + ((l[1] + l[5]) + (l[3] + l[7]));
}

/// n3 <= 24 consecutive doubles (n3 / 3 points x, y, z) from q as three vectors of one
/// component each; past n3 the lanes read 0 (masked loads: never beyond the array).
inline void load_points_x8(const double* q, unsigned n3, __m512d& c0, __m512d& c1, __m512d& c2) {
  auto mask = [](unsigned n) { return n >= 8 ? __mmask8(0xFF) : __mmask8((1u << n) - 1); };
  const __m512d a = _mm512_maskz_loadu_pd(mask(n3), q);
  const __m512d b = _mm512_maskz_loadu_pd(n3 > 8 ? mask(n3 - 8) : __mmask8(0), q + 8);
  const __m512d c = _mm512_maskz_loadu_pd(n3 > 16 ? mask(n3 - 16) : __mmask8(0), q + 16);
  // Component k of point l is element 3 l + k: lanes from a and b first, then the last from c.
  c0 = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a, _mm512_setr_epi64(0, 3, 6, 9, 12, 15, 0, 0), b),
                              _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 10, 13), c);
  c1 = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a, _mm512_setr_epi64(1, 4, 7, 10, 13, 0, 0, 0), b),
                              _mm512_setr_epi64(0, 1, 2, 3, 4, 8, 11, 14), c);
  c2 = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a, _mm512_setr_epi64(2, 5, 8, 11, 14, 0, 0, 0), b),
                              _mm512_setr_epi64(0, 1, 2, 3, 4, 9, 12, 15), c);
}

/// One target's state and the pair terms' constants.
struct SpanPairTarget {
  double x[3], v[3];
  double rho, inv_rho, p_rho2;
};
struct SpanPairConstants {
  double support2, eta2, av_h, av_alpha_c, av_beta, two_mu;
  double hydrostatic[3];  ///< rho0 g / c0^2 of the diffusion's hydrostatic part
};
/// A target's sums, in lanes: d rho/dt (before the diffusion), the diffusion's sum, the acceleration.
struct SpanPairSums {
  __m512d drho = _mm512_setzero_pd(), diffuse = _mm512_setzero_pd();
  __m512d acc0 = _mm512_setzero_pd(), acc1 = _mm512_setzero_pd(), acc2 = _mm512_setzero_pd();
};

/// Adds the pairs of the target with source slots [b, e) of `s` to `sums`.
template <class Kernel>
inline void add_span_pairs(const Kernel& kernel, const SpanPairTarget& ti, const SpanPairConstants& k,
                           const SphSource& s, std::uint32_t b, std::uint32_t e, SpanPairSums& sums) {
  const double* sx = s.x[0].data();
  const double* sv = s.v[0].data();
  const __m512d xi0 = _mm512_set1_pd(ti.x[0]), xi1 = _mm512_set1_pd(ti.x[1]), xi2 = _mm512_set1_pd(ti.x[2]);
  const __m512d vi0 = _mm512_set1_pd(ti.v[0]), vi1 = _mm512_set1_pd(ti.v[1]), vi2 = _mm512_set1_pd(ti.v[2]);
  const __m512d rhoi = _mm512_set1_pd(ti.rho), zero = _mm512_setzero_pd();
  // The accumulators in registers for the span (through `sums` they were spilled every block).
  __m512d drho = sums.drho, diffuse = sums.diffuse, acc0 = sums.acc0, acc1 = sums.acc1, acc2 = sums.acc2;
  for (std::uint32_t j = b; j < e; j += 8) {
    const unsigned n = std::min<std::uint32_t>(8u, e - j);
    const __mmask8 lanes = __mmask8((1u << n) - 1);
    __m512d x0, x1, x2, v0, v1, v2;
    load_points_x8(sx + 3 * size_t(j), 3 * n, x0, x1, x2);
    const __m512d d0 = xi0 - x0, d1 = xi1 - x1, d2 = xi2 - x2;
    const __m512d r2 = d0 * d0 + d1 * d1 + d2 * d2;
    __mmask8 in = lanes & _mm512_cmp_pd_mask(r2, _mm512_set1_pd(k.support2), _CMP_LT_OQ) &
                  _mm512_cmp_pd_mask(r2, zero, _CMP_GT_OQ);
    if (s.active) {
      const __m128i flags = _mm_maskz_loadu_epi8(lanes, s.active + j);
      in &= __mmask8(_mm_test_epi8_mask(flags, flags));
    }
    if (!in) continue;
    load_points_x8(sv + 3 * size_t(j), 3 * n, v0, v1, v2);
    const __m512d mj = _mm512_maskz_loadu_pd(in, s.m + j);
    const __m512d rhoj = _mm512_mask_loadu_pd(rhoi, in, s.rho + j);  // a masked lane: rho_i (finite terms)
    const __m512d inv_rhoj = _mm512_maskz_loadu_pd(in, s.inv_rho + j);
    const __m512d p_rho2j = _mm512_maskz_loadu_pd(in, s.p_rho2 + j);
    const __m512d fac = kernel.grad_factor_x8(_mm512_maskz_sqrt_pd(__mmask8(0xFF), r2));
    const __m512d g0 = fac * d0, g1 = fac * d1, g2 = fac * d2;
    const __m512d vij0 = vi0 - v0, vij1 = vi1 - v1, vij2 = vi2 - v2;
    const __m512d vg = vij0 * g0 + vij1 * g1 + vij2 * g2;
    const __m512d dg = d0 * g0 + d1 * g1 + d2 * g2;
    const __m512d xv = d0 * vij0 + d1 * vij1 + d2 * vij2;
    const __m512d inv_r2e = _mm512_set1_pd(1.0) / (r2 + _mm512_set1_pd(k.eta2));
    drho += mj * vg;
    const __m512d hydro = _mm512_set1_pd(k.hydrostatic[0]) * d0 + _mm512_set1_pd(k.hydrostatic[1]) * d1 +
                          _mm512_set1_pd(k.hydrostatic[2]) * d2;
    diffuse -= (rhoj - rhoi + hydro) * dg * inv_r2e * (mj * inv_rhoj);
    // Eq. (10) where x_ij . v_ij < 0.
    const __m512d phi = _mm512_set1_pd(k.av_h) * xv * inv_r2e;
    const __m512d av = (_mm512_set1_pd(-k.av_alpha_c) * phi + _mm512_set1_pd(k.av_beta) * phi * phi) /
                       (_mm512_set1_pd(0.5) * (rhoi + rhoj));
    const __m512d pi_ij = _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(xv, zero, _CMP_LT_OQ), av);
    const __m512d fp = mj * (_mm512_set1_pd(ti.p_rho2) + p_rho2j + pi_ij);
    const __m512d fv = mj * _mm512_set1_pd(k.two_mu * ti.inv_rho) * dg * inv_r2e * inv_rhoj;  // Morris et al. (1997)
    acc0 += fv * vij0 - fp * g0;
    acc1 += fv * vij1 - fp * g1;
    acc2 += fv * vij2 - fp * g2;
  }
  sums.drho = drho;
  sums.diffuse = diffuse;
  sums.acc0 = acc0;
  sums.acc1 = acc1;
  sums.acc2 = acc2;
}

}  // namespace ladle
#else
namespace ladle {
inline constexpr bool kSpanPairsAvx512 = false;
}
#endif
