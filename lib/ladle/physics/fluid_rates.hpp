// SPDX-License-Identifier: MIT
#pragma once
/// The fluid's rates, as loops over a range of target particles reading neighbours through grids.
///
/// density_rate_and_strain  Eq. (6) of the seed paper in the standard form with the relative
///   velocity (the text prints v_j; the paper's definitions of v_ij imply v_i - v_j):
///     d rho_i / dt = sum_j m_j v_ij . grad_i W_ij
///   and the shear strain rate of Eq. (7) (Liu & Liu 2003, Eq. 4.51):
///     eps_i^{ab} = sum_j V_j v_ji^b dW/dx^a + sum_j V_j v_ji^a dW/dx^b - 2/3 delta^{ab} sum_j V_j v_ji . grad W
///   plus, when `delta` > 0, the density diffusion of Molteni & Colagrossi (2009), the paper's
///   Ref. [11], which removes the high-frequency pressure noise of weakly compressible SPH:
///     D_i = 2 delta h c0 sum_j (rho_j - rho_i) (x_ji . grad_i W_ij) / (r_ij^2 + eta^2) V_j
/// acceleration  Eq. (7): pressure, Monaghan artificial viscosity (Eqs. (9)-(10)), laminar
///   viscosity (strain-rate form, or Morris et al. 1997 as an option), gravity, and the Type I
///   Lennard-Jones repulsion, Eq. (16).
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>
#include <vector>

#include "ladle/core/thread_partition.hpp"
#include "ladle/core/case_types.hpp"
#include "ladle/neighbors/sph_source.hpp"
#include "ladle/physics/artificial_viscosity.hpp"
#include "ladle/physics/heat_conduction.hpp"
#include "ladle/physics/lennard_jones.hpp"
#include "ladle/physics/span_pairs_avx512.hpp"

namespace ladle {

/// Targets for a rate loop: positions, velocities, densities (and pressures for Eq. (7)).
struct SphTargets {
  const CellGrid* wrap_grid = nullptr;  ///< supplies the periodic minimum image
  const Vec3* x = nullptr;
  const Vec3* v = nullptr;
  const Real* rho = nullptr;
  const Real* p = nullptr;
  const Real* m = nullptr;
  /// skip targets with 0: inactive ghosts; on MPI ranks, the fluid's halo copies, whose owner
  /// computes their rates (their a and drho are written 0)
  const std::uint8_t* active = nullptr;
  // The energy equation (the fused loop's heat instances): as in SphSource.
  const Real* temperature = nullptr;
  const Real* conductivity = nullptr;
  const Real* viscosity = nullptr;
};

/// Density diffusion coefficient 2 delta h c0 and eta^2 of the term above (0 disables it).
/// The density differences are taken less their hydrostatic part, rho0 g . (x_j - x_i) / c0^2
/// (Fourtakas et al. 2019, as in DualSPHysics): Molteni & Colagrossi's term alone diffuses the
/// hydrostatic density profile and drives spurious currents in still water (1.2 % of sqrt(gH)).
struct DensityDiffusion {
  double coefficient = 0.0;
  double eta2 = 0.0;
  Vec3 hydrostatic = Vec3::Zero();  ///< rho0 g / c0^2, kg/m4
};

/// Calls f(s, j, d, r2, g) for every real neighbour j (0 < r < support) of the point xi in
/// each source: d = x_i - x_j (minimum image), r2 = |d|^2, g = grad_i W_ij. Inactive source
/// particles (dry ghosts) are skipped. Shared by the two-pass (strain-rate) loops below.
template <class Kernel, size_t NS, class F>
inline void for_each_neighbour(const Kernel& kernel, const CellGrid& wrap_grid, const Vec3& xi,
                               const std::array<SphSource, NS>& sources, F&& f) {
  const double support2 = kernel.support() * kernel.support();
  for (const SphSource& s : sources) {
    if (s.empty()) continue;
    s.grid->for_each_candidate(xi, [&](std::uint32_t j) {
      if (s.active && !s.active[j]) return;
      Vec3 d = xi - s.x[j];
      wrap_grid.wrap_displacement(d);
      const double r2 = d.squaredNorm();
      if (r2 >= support2 || r2 == 0.0) return;
      const Vec3 g = kernel.grad_factor(std::sqrt(r2)) * d;
      f(s, j, d, r2, g);
    });
  }
}

template <class Kernel, size_t NS>
void density_rate_and_strain(const Kernel& kernel, const SphTargets& t, size_t begin, size_t end,
                             const std::array<SphSource, NS>& sources, Real* drho_out,
                             std::array<Real, 6>* strain_out, DensityDiffusion diffusion = {}) {
#pragma omp parallel for schedule(static) if (end - begin > 4096)
  for (size_t i = begin; i < end; ++i) {
    if (t.active && !t.active[i]) continue;
    const Vec3 xi = t.x[i];
    const Vec3 vi = t.v[i];
    const double rhoi = t.rho[i];
    double drho = 0.0, diffuse = 0.0;
    double e[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    double div = 0.0;
    for_each_neighbour(kernel, *t.wrap_grid, xi, sources,
                       [&](const SphSource& s, std::uint32_t j, const Vec3& d, double r2, const Vec3& g) {
        const Vec3 vji = s.v[j] - vi;
        drho -= s.m[j] * vji.dot(g);
        const double vol = s.m[j] / s.rho[j];
        diffuse += (s.rho[j] - rhoi + diffusion.hydrostatic.dot(d)) * (-d.dot(g)) / (r2 + diffusion.eta2) * vol;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) e[a][b] += vol * vji[b] * g[a];
        div += vol * vji.dot(g);
      });
    if (drho_out) drho_out[i] = drho + diffusion.coefficient * diffuse;
    if (strain_out) {
      auto& out = strain_out[i];
      for (int a = 0; a < 3; ++a) out[static_cast<size_t>(a)] = 2.0 * e[a][a] - 2.0 / 3.0 * div;
      out[3] = e[0][1] + e[1][0];
      out[4] = e[0][2] + e[2][0];
      out[5] = e[1][2] + e[2][1];
    }
  }
}

struct MomentumParameters {
  Vec3 gravity = Vec3::Zero();
  Real viscosity = 1e-3;  ///< dynamic, Pa s
  Real sound_speed = 40.0;
  ViscosityModel model = ViscosityModel::StrainRate;
  ArtificialViscosity av;
  LennardJones lj;
  Real eta2 = 0.0;        ///< for the Morris denominator
};

/// Acceleration of targets [begin, end), Eq. (7) plus Eq. (16). `strain` of the targets and of
/// each source feed the strain-rate viscosity. Returns nothing; writes a_out[i].
template <class Kernel, size_t NS>
void acceleration(const Kernel& kernel, const SphTargets& t, const std::array<Real, 6>* target_strain, size_t begin,
                  size_t end, const std::array<SphSource, NS>& sources, const CellGrid* wall_grid,
                  const Vec3* wall_x, const MomentumParameters& mp, Vec3* a_out) {
  const double r0_2 = mp.lj.r0 * mp.lj.r0;
#pragma omp parallel for schedule(static) if (end - begin > 4096)
  for (size_t i = begin; i < end; ++i) {
    const Vec3 xi = t.x[i];
    const Vec3 vi = t.v[i];
    const double rhoi = t.rho[i];
    const double pi_r2 = t.p[i] / (rhoi * rhoi);
    static constexpr std::array<Real, 6> kNoStrain{};
    const auto& ei = target_strain ? target_strain[i] : kNoStrain;
    Vec3 acc = mp.gravity;
    for_each_neighbour(kernel, *t.wrap_grid, xi, sources,
                       [&](const SphSource& s, std::uint32_t j, const Vec3& d, double r2, const Vec3& g) {
        const double rhoj = s.rho[j];
        const Vec3 vij = vi - s.v[j];
        const double xv = d.dot(vij);
        const double pi_ij = mp.av.pi_ij(xv, r2, mp.sound_speed, 0.5 * (rhoi + rhoj));
        acc -= s.m[j] * (pi_r2 + s.p[j] / (rhoj * rhoj) + pi_ij) * g;
        if (mp.viscosity > 0) {
          if (mp.model == ViscosityModel::StrainRate) {
            // sum_j m_j (mu eps_i / rho_i^2 + mu eps_j / rho_j^2) . grad_i W_ij
            const double wi = mp.viscosity / (rhoi * rhoi);
            const double wj = mp.viscosity / (rhoj * rhoj);
            for (int a = 0; a < 3; ++a) {
              double sum = 0.0;
              for (int b = 0; b < 3; ++b) {
                const size_t slot = static_cast<size_t>(strain_slot(a, b));
                const double ej = s.strain ? s.strain[j][slot] : 0.0;
                sum += (wi * ei[slot] + wj * ej) * g[b];
              }
              acc[a] += s.m[j] * sum;
            }
          } else {
            // Morris, Fox & Zhu (1997): m_j (mu_i + mu_j) x_ij . grad W / (rho_i rho_j (r^2 + eta^2)) v_ij
            acc += s.m[j] * (2.0 * mp.viscosity) * d.dot(g) / (rhoi * rhoj * (r2 + mp.eta2)) * vij;
          }
        }
      });
    if (wall_grid && !wall_grid->order().empty()) {
      wall_grid->for_each_candidate(xi, [&](std::uint32_t w) {
        Vec3 d = xi - wall_x[w];
        t.wrap_grid->wrap_displacement(d);
        const double r2 = d.squaredNorm();
        if (r2 > r0_2 || r2 == 0.0) return;
        acc += mp.lj.factor(std::sqrt(r2)) * d;
      });
    }
    a_out[i] = acc;
  }
}


/// What the fused loop's pairs carry beyond the isothermal terms: nothing (the isothermal
/// step), each particle's viscosity (the energy equation between its heat steps), or the
/// viscosity and Eq. (T3)'s conduction (the energy equation's heat steps).
enum class PairHeat { None, Viscosity, Conduction };

/// Per-thread scratch of fused_rates: the real neighbours of one target from every source,
/// packed field by field, so that one SIMD loop runs over whole vectors with unit-stride loads
/// (per-source lists, short in a fill, left most pairs to a scalar remainder and gathered every
/// field by index). Grows when a target has more neighbours than ever before; never shrinks.
/// P is the pair loop's precision (double, or float in the mixed-precision loop).
template <class P>
struct PackedPairs {
  std::vector<P> d0, d1, d2, r2, v0, v1, v2, m, rho, inv_rho, p_rho2, rho_diff;
  // The energy equation only: mu_i + mu_j, k_i + k_j and 4 k_i k_j (T_i - T_j): Eq. (T3)'s
  // conductance 4 k_i k_j / (k_i + k_j) is divided out in the pair loop, with 1/(r^2 + eta^2)
  // in one division.
  std::vector<P> mu_sum, k_sum, k_t;
  size_t capacity() const { return d0.size(); }
  void reserve_pairs(size_t n) {
    if (n <= capacity()) return;
    const size_t grown = std::max(n, 2 * capacity());
    for (auto* f : {&d0, &d1, &d2, &r2, &v0, &v1, &v2, &m, &rho, &inv_rho, &p_rho2, &rho_diff, &mu_sum, &k_sum, &k_t})
      f->resize(grown, P(0));
  }
};

/// The fast path when no strain rate is needed (Morris or no laminar viscosity): Eq. (6) with
/// the density diffusion and Eq. (7) with Eq. (16) in one pass over each target's neighbours.
/// The pair terms are those of density_rate_and_strain and acceleration above, rearranged:
/// one reciprocal 1/(r^2 + eta^2) serves the diffusion, Eq. (10) and Morris (the caller checks
/// that their eta^2 agree), and 1/rho_j, p_j/rho_j^2 come precomputed with the sources.
/// Every source must be ordered by its grid (order() the identity), so a stencil row is one
/// contiguous index range. Per target: candidates are filtered into a list of real neighbours
/// per source, their fields packed into one PackedPairs (padded to whole SIMD vectors with
/// massless pairs), then one SIMD loop runs the physics on all of them.
/// D is the dimension (the z components are skipped in 2D), Periodic selects the minimum image.
/// P is the precision of the packed pairs and of the pair terms (issue 18): double, or float
/// for the mixed-precision loop, which runs twice as many pairs per SIMD vector. In both, the
/// candidate filter, the differences x_i - x_j, v_i - v_j and rho_j - rho_i (less its
/// hydrostatic part) are taken in double and only then rounded to P, so that float carries
/// small relative quantities (|x_ij| < 2h, never a position). Each SIMD lane sums its share of
/// a target's pairs in P (about 20 pairs in 3D with 8 float lanes), and the lanes' total is
/// added in double to the wall terms; positions and the time integration stay double.
/// docs/architecture.md gives the error this leaves (tests/physics: FluidRates.MixedPrecision*).
/// Targets are split among the threads by `partition`, which records the threads' times.
/// Heat: the energy equation's instances. Both take Morris's viscosity per particle,
/// (mu_i + mu_j) in place of 2 mu (targets and sources carry it). `Conduction` also writes
/// dH/dt (J/(kg s)) of the conduction, Eq. (T3) of physics/heat_conduction.hpp, to `dh_out`
/// (targets and sources carry temperature and conductivity); it shares the Morris term's
/// m_j x_ij . grad W / (rho_i rho_j (r^2 + eta^2)). The solver runs it once per heat interval
/// and `Viscosity` on the steps between (integrate/stepper.cpp).
template <int D, bool Periodic, class Kernel, size_t NS, class P = double, PairHeat Heat = PairHeat::None>
void fused_rates(const Kernel& kernel, const SphTargets& t, size_t begin, size_t end,
                 const std::array<SphSource, NS>& sources, const CellGrid* wall_grid, const Vec3* wall_x,
                 const MomentumParameters& mp, DensityDiffusion diffusion, Real* drho_out, Vec3* a_out,
                 ThreadPartition& partition, Real* dh_out = nullptr) {
  // Pairs are padded to whole vectors of the build's SIMD width: with float on AVX2, padding
  // to 16 would leave 2D's 20 pairs a target in 32 slots (the mixed loop ran 5 % slower).
#if defined(__AVX512F__)
  constexpr size_t kLanes = 64 / sizeof(P);
#else
  constexpr size_t kLanes = 32 / sizeof(P);
#endif
  constexpr bool kViscosity = Heat != PairHeat::None, kConduction = Heat == PairHeat::Conduction;
  const double support = kernel.support(), support2 = support * support;
  const double r0_2 = mp.lj.r0 * mp.lj.r0;
  // The pair terms' constants, in the pair loop's precision.
  const P two_mu_p = P(mp.viscosity > 0 ? 2.0 * mp.viscosity : 0.0), eta2_p = P(mp.eta2);
  const P av_alpha_c_p = P(mp.av.alpha * mp.sound_speed), av_beta_p = P(mp.av.beta), av_h_p = P(mp.av.h);
  const double hyd0 = diffusion.hydrostatic[0], hyd1 = diffusion.hydrostatic[1], hyd2 = diffusion.hydrostatic[2];
  const CellGrid& wg = *t.wrap_grid;
  const double period = wg.period();
  const int pa = wg.periodic_axis();
  auto wrap = [&](double (&dd)[3]) {
    if constexpr (Periodic) {
      double& x = dd[pa];
      if (x > 0.5 * period) x -= period;
      else if (x < -0.5 * period) x += period;
    }
  };
#pragma omp parallel if (end - begin > 512)  // a few microseconds per target: worth two threads early
  {
    // Per thread, reused by all its targets and kept from step to step (no allocation per step).
    thread_local std::vector<std::uint32_t> nb;
    thread_local PackedPairs<P> pk;
    CellGrid::BallSpans spans;
    if (nb.size() < 1024) nb.resize(1024);
    if (pk.capacity() < 1024) pk.reserve_pairs(1024);
    // Grids that share the first source's cells take the target's cell from it (computed once
    // per target); their stencil marks, where kept (the static ghost and wall grids), skip a
    // stencil with no particle in it.
    std::array<bool, NS> shares_cells{};
    const CellGrid* first_grid = nullptr;
    for (size_t k = 0; k < NS; ++k) {
      if (!sources[k].grid) continue;
      if (!first_grid) first_grid = sources[k].grid;
      shares_cells[k] = sources[k].grid->same_cells(*first_grid);
    }
    const bool wall_shares_cells = first_grid && wall_grid && wall_grid->same_cells(*first_grid);
    // The stencil clipped to the support's ball in 3D only: in 2D it saves too few candidates
    // (2.49 to 2.13 a real pair) for the spans' cost, and the whole stencil, one call site of
    // the filter, ran the 2D benchmark 7 % faster (docs/performance.md). Periodic grids take
    // the whole stencil too.
    constexpr bool kClipToBall = D == 3 && !Periodic;
    const bool walk_spans = kClipToBall && first_grid && first_grid->periodic_axis() < 0;
    [[maybe_unused]] constexpr bool kSpanPairs = kSpanPairsAvx512 && kClipToBall && std::is_same_v<P, double> && Heat == PairHeat::None;
#if LADLE_SPAN_PAIRS_AVX512
    [[maybe_unused]] const SpanPairConstants span_constants{support2, mp.eta2, mp.av.h, mp.av.alpha * mp.sound_speed, mp.av.beta,
                                           mp.viscosity > 0 ? 2.0 * mp.viscosity : 0.0, {hyd0, hyd1, hyd2}};
#endif
    // Each thread takes its contiguous share of the targets (the solver's other loops keep
    // the same split, so they read what this thread wrote) and reports its time, from which
    // the partition balances the next step. Each target's sums run in a fixed order whatever
    // thread does them.
    const int thread = omp_get_thread_num(), team = omp_get_num_threads();
#pragma omp single
    partition.start_timing(team);
    const auto share = partition.range(end - begin, thread, team);
    const double start = omp_get_wtime();
    for (size_t i = begin + share.first; i < begin + share.second; ++i) {
      if (t.active && !t.active[i]) {  // a target whose rates no one reads (a halo copy)
        drho_out[i] = 0.0;
        a_out[i] = Vec3::Zero();
        if constexpr (kConduction) dh_out[i] = 0.0;
        continue;
      }
      const double xi0 = t.x[i][0], xi1 = t.x[i][1], xi2 = t.x[i][2];
      const double vi0 = t.v[i][0], vi1 = t.v[i][1], vi2 = t.v[i][2];
      const double rhoi = t.rho[i];
      const double inv_rhoi = 1.0 / rhoi;
      const double pi_r2 = t.p[i] / (rhoi * rhoi);
      double mui = 0.0, ki = 0.0, ti = 0.0, dh = 0.0;
      if constexpr (kViscosity) mui = t.viscosity[i];
      if constexpr (kConduction) {
        ki = t.conductivity[i];
        ti = t.temperature[i];
      }
      double drho = 0.0, diffuse = 0.0;
      double acc0 = 0.0, acc1 = 0.0, acc2 = 0.0;
      size_t packed = 0;
      const std::array<int, 3> cell = first_grid ? first_grid->coords_of(t.x[i]) : std::array<int, 3>{0, 0, 0};
      const int cell_index = first_grid ? first_grid->cell_index(cell) : 0;
      // The ball's cell spans, once per target for every source that shares the first grid's
      // cells (no periodic axis: there the whole stencil is walked).
      if (walk_spans) first_grid->ball_spans(cell, t.x[i], support, spans);
#if LADLE_SPAN_PAIRS_AVX512
      // 3D, double, on AVX-512: the pair terms straight from the spans, with no filter and no
      // packing (physics/span_pairs_avx512.hpp); the same neighbours, summed in other lanes.
      if constexpr (kSpanPairs) {
        const SpanPairTarget ti{{xi0, xi1, xi2}, {vi0, vi1, vi2}, rhoi, inv_rhoi, pi_r2};
        SpanPairSums sums;
        for (size_t k = 0; k < NS; ++k) {
          const SphSource& s = sources[k];
          if (s.empty()) continue;
          const std::array<int, 3> c = shares_cells[k] ? cell : s.grid->coords_of(t.x[i]);
          if (!s.grid->stencil_may_hold_particles_at(shares_cells[k] ? cell_index : s.grid->cell_index(c))) continue;
          auto add = [&](std::uint32_t b, std::uint32_t e) { add_span_pairs(kernel, ti, span_constants, s, b, e, sums); };
          if (walk_spans && shares_cells[k]) s.grid->for_each_span_range(spans, add);
          else s.grid->for_each_ball_range_of(c, t.x[i], support, add);
        }
        drho = lane_sum(sums.drho);
        diffuse = lane_sum(sums.diffuse);
        acc0 = lane_sum(sums.acc0);
        acc1 = lane_sum(sums.acc1);
        acc2 = lane_sum(sums.acc2);
      } else
#endif
      {
      for (size_t k = 0; k < NS; ++k) {
        const SphSource& s = sources[k];
        if (s.empty()) continue;
        const std::array<int, 3> c = shares_cells[k] ? cell : s.grid->coords_of(t.x[i]);
        if (!s.grid->stencil_may_hold_particles_at(shares_cells[k] ? cell_index : s.grid->cell_index(c))) continue;
        // 1. Candidates (the cells that meet the support's ball) to real neighbours
        // (0 < r < support), branch-free compaction.
        size_t count = 0;
        const double* sx = s.x[0].data();
        auto filter = [&](std::uint32_t b, std::uint32_t e) {
          if (nb.size() < count + (e - b)) nb.resize(2 * (count + (e - b)));
          std::uint32_t* out = nb.data();
          for (std::uint32_t j = b; j < e; ++j) {
            double dd[3] = {xi0 - sx[3 * j], xi1 - sx[3 * j + 1], D == 3 ? xi2 - sx[3 * j + 2] : 0.0};
            wrap(dd);
            double r2 = dd[0] * dd[0] + dd[1] * dd[1];
            if constexpr (D == 3) r2 += dd[2] * dd[2];
            out[count] = j;
            count += (r2 < support2) & (r2 > 0.0) & (!s.active || s.active[j] != 0);
          }
        };
        if constexpr (!kClipToBall) s.grid->for_each_stencil_range_of(c, filter);
        else if (walk_spans && shares_cells[k]) s.grid->for_each_span_range(spans, filter);
        else s.grid->for_each_ball_range_of(c, t.x[i], support, filter);
        // 2. Their fields, packed after those of the sources before.
        if (packed + count + kLanes > pk.capacity()) pk.reserve_pairs(packed + count + kLanes);
        const std::uint32_t* nbp = nb.data();
        const double* sv = s.v[0].data();
        P *pd0 = pk.d0.data() + packed, *pd1 = pk.d1.data() + packed, *pd2 = pk.d2.data() + packed;
        P *pr2 = pk.r2.data() + packed, *pv0 = pk.v0.data() + packed, *pv1 = pk.v1.data() + packed;
        P *pv2 = pk.v2.data() + packed, *pm = pk.m.data() + packed, *prho = pk.rho.data() + packed;
        P *pinv = pk.inv_rho.data() + packed, *pprho2 = pk.p_rho2.data() + packed;
        P* prd = pk.rho_diff.data() + packed;
        const double *sm = s.m, *srho = s.rho, *sinv = s.inv_rho, *sprho2 = s.p_rho2;
#pragma omp simd
        for (size_t q = 0; q < count; ++q) {
          const std::uint32_t j = nbp[q];
          double dd[3] = {xi0 - sx[3 * j], xi1 - sx[3 * j + 1], D == 3 ? xi2 - sx[3 * j + 2] : 0.0};
          wrap(dd);
          double r2 = dd[0] * dd[0] + dd[1] * dd[1];
          if constexpr (D == 3) r2 += dd[2] * dd[2];
          double drho_hydro = hyd0 * dd[0] + hyd1 * dd[1];
          if constexpr (D == 3) drho_hydro += hyd2 * dd[2];
          pd0[q] = P(dd[0]);
          pd1[q] = P(dd[1]);
          pr2[q] = P(r2);
          pv0[q] = P(vi0 - sv[3 * j]);
          pv1[q] = P(vi1 - sv[3 * j + 1]);
          if constexpr (D == 3) {
            pd2[q] = P(dd[2]);
            pv2[q] = P(vi2 - sv[3 * j + 2]);
          }
          pm[q] = P(sm[j]);
          prho[q] = P(srho[j]);
          pinv[q] = P(sinv[j]);
          pprho2[q] = P(sprho2[j]);
          prd[q] = P(srho[j] - rhoi + drho_hydro);
        }
        if constexpr (kConduction) {
          P *pmu = pk.mu_sum.data() + packed, *pks = pk.k_sum.data() + packed, *pkt = pk.k_t.data() + packed;
          const double *smu = s.viscosity, *sk = s.conductivity, *st = s.temperature;
#pragma omp simd
          for (size_t q = 0; q < count; ++q) {
            const std::uint32_t j = nbp[q];
            pmu[q] = P(mui + smu[j]);
            pks[q] = P(ki + sk[j]);  // > 0: the target (fluid) conducts
            pkt[q] = P(4.0 * ki * sk[j] * (ti - st[j]));
          }
        } else if constexpr (kViscosity) {
          P* pmu = pk.mu_sum.data() + packed;
          const double* smu = s.viscosity;
#pragma omp simd
          for (size_t q = 0; q < count; ++q) pmu[q] = P(mui + smu[nbp[q]]);
        }
        packed += count;
      }
      // Pad to whole vectors with massless pairs at r = h: every term carries m_j, so they add 0.
      for (; packed % kLanes; ++packed) {
        pk.d0[packed] = P(0.5 * kernel.support());
        pk.d1[packed] = pk.d2[packed] = P(0);
        pk.r2[packed] = P(0.25 * support2);
        pk.v0[packed] = pk.v1[packed] = pk.v2[packed] = P(0);
        pk.m[packed] = P(0);
        pk.rho[packed] = P(rhoi);
        pk.inv_rho[packed] = P(inv_rhoi);
        pk.p_rho2[packed] = pk.rho_diff[packed] = P(0);
        if constexpr (kViscosity) pk.mu_sum[packed] = P(0);
        if constexpr (kConduction) {
          pk.k_t[packed] = P(0);
          pk.k_sum[packed] = P(1);
        }
      }
      // 3. The pair terms on all real neighbours, in P: each SIMD lane sums its pairs in P.
      {
        const P *pd0 = pk.d0.data(), *pd1 = pk.d1.data(), *pd2 = pk.d2.data(), *pr2 = pk.r2.data();
        const P *pv0 = pk.v0.data(), *pv1 = pk.v1.data(), *pv2 = pk.v2.data(), *pm = pk.m.data();
        const P *prho = pk.rho.data(), *pinv = pk.inv_rho.data(), *pprho2 = pk.p_rho2.data();
        const P* prd = pk.rho_diff.data();
        const P rhoi_p = P(rhoi), inv_rhoi_p = P(inv_rhoi), pi_r2_p = P(pi_r2);
        const P *pmu = pk.mu_sum.data(), *pks = pk.k_sum.data(), *pkt = pk.k_t.data();
        P vdrho = 0, vdiffuse = 0, vacc0 = 0, vacc1 = 0, vacc2 = 0, vdh = 0;
        {
#pragma omp simd reduction(+ : vdrho, vdiffuse, vacc0, vacc1, vacc2, vdh)
          for (size_t q = 0; q < packed; ++q) {
            const P dd0 = pd0[q], dd1 = pd1[q], dd2 = D == 3 ? pd2[q] : P(0), r2 = pr2[q];
            const P fac = kernel.template grad_factor<P>(std::sqrt(r2));
            const P g0 = fac * dd0, g1 = fac * dd1, g2 = fac * dd2;
            const P mj = pm[q], rhoj = prho[q], inv_rhoj = pinv[q];
            const P vij0 = pv0[q], vij1 = pv1[q], vij2 = D == 3 ? pv2[q] : P(0);
            P vg = vij0 * g0 + vij1 * g1;
            P dg = dd0 * g0 + dd1 * g1;
            P xv = dd0 * vij0 + dd1 * vij1;
            if constexpr (D == 3) {
              vg += vij2 * g2;
              dg += dd2 * g2;
              xv += dd2 * vij2;
            }
            P inv_r2e, inv_r2e_k = P(0);
            if constexpr (kConduction) {  // one division for 1/(r^2 + eta^2) and Eq. (T3)'s 1/(k_i + k_j)
              const P ks = pks[q];
              inv_r2e_k = P(1) / ((r2 + eta2_p) * ks);
              inv_r2e = ks * inv_r2e_k;
            } else {
              inv_r2e = P(1) / (r2 + eta2_p);
            }
            vdrho += mj * vg;  // -= m_j v_ji . g
            vdiffuse -= prd[q] * dg * inv_r2e * (mj * inv_rhoj);
            // Eq. (10): Pi_ij = (-alpha c phi + beta phi^2) / rho_mean where x_ij . v_ij < 0
            // (computed for every pair and then selected: no division under a branch).
            const P phi = av_h_p * xv * inv_r2e;
            const P av = (-av_alpha_c_p * phi + av_beta_p * phi * phi) / (P(0.5) * (rhoi_p + rhoj));
            const P pi_ij = xv < P(0) ? av : P(0);
            const P fp = mj * (pi_r2_p + pprho2[q] + pi_ij);
            P fv;
            if constexpr (kConduction) {
              // m_j x_ij . grad W / (rho_i rho_j): Morris's and Eq. (T3)'s common factor.
              const P common = mj * dg * inv_rhoi_p * inv_rhoj;
              fv = pmu[q] * common * inv_r2e;
              vdh += pkt[q] * common * inv_r2e_k;
            } else if constexpr (kViscosity) {
              fv = pmu[q] * mj * dg * inv_r2e * inv_rhoi_p * inv_rhoj;
            } else {
              fv = mj * two_mu_p * dg * inv_r2e * inv_rhoi_p * inv_rhoj;  // Morris et al. (1997)
            }
            vacc0 += fv * vij0 - fp * g0;
            vacc1 += fv * vij1 - fp * g1;
            if constexpr (D == 3) vacc2 += fv * vij2 - fp * g2;
          }
        }
        drho += double(vdrho);
        diffuse += double(vdiffuse);
        acc0 += double(vacc0);
        acc1 += double(vacc1);
        acc2 += double(vacc2);
        dh += double(vdh);
      }
      }
      const std::array<int, 3> wall_cell = wall_shares_cells ? cell : wall_grid ? wall_grid->coords_of(t.x[i]) : cell;
      if (wall_grid && !wall_grid->order().empty() &&
          wall_grid->stencil_may_hold_particles_at(wall_grid->cell_index(wall_cell))) {
        const auto& order = wall_grid->order();
        wall_grid->for_each_stencil_range_of(wall_cell, [&](std::uint32_t b, std::uint32_t e) {
          for (std::uint32_t k = b; k < e; ++k) {
            const Vec3& xw = wall_x[order[k]];
            double dd[3] = {xi0 - xw[0], xi1 - xw[1], D == 3 ? xi2 - xw[2] : 0.0};
            wrap(dd);
            double r2 = dd[0] * dd[0] + dd[1] * dd[1];
            if constexpr (D == 3) r2 += dd[2] * dd[2];
            if (r2 > r0_2 || r2 == 0.0) continue;
            const double f = mp.lj.factor(std::sqrt(r2));
            acc0 += f * dd[0];
            acc1 += f * dd[1];
            if constexpr (D == 3) acc2 += f * dd[2];
          }
        });
      }
      drho_out[i] = drho + diffusion.coefficient * diffuse;
      a_out[i] = Vec3(mp.gravity[0] + acc0, mp.gravity[1] + acc1, mp.gravity[2] + acc2);
      if constexpr (kConduction) dh_out[i] = dh;
    }
    partition.record(thread, team, omp_get_wtime() - start);
  }
}

}  // namespace ladle
