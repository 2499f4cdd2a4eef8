// SPDX-License-Identifier: MIT
// ladle-bench: particle-steps per second of the solver on dam breaks in a box tank (no CAD),
// for 1 and 2 threads, with the per-phase split, neighbour statistics and memory per particle.
//
//   ladle-bench                 # all cases
//   ladle-bench 3d-1.73 2d-1.41 # selected cases; --steps N overrides the step count,
//                               # --repeat N the runs per thread count (default 5, median),
//                               # --pair-precision double|mixed the rate loop's pair terms
//                               # (default: the solver's), --threads 1|2 one thread count only
//                               # (to run two binaries side by side, one on each core),
//                               # --thermal the energy equation on (A356 in sand, issue 20)
//   mpirun -n 2 ladle-bench --mpi 3d-1.30   # an MPI build: the case on the ranks, one thread
//                               # each unless OMP_NUM_THREADS says otherwise (scripts/bench-mpi)
//
// The figures are printed; nothing fails on time.
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "ladle/core/materials.hpp"
#include "ladle/integrate/simulation.hpp"
#include "ladle/neighbors/cell_grid.hpp"
#include "support/box_case.hpp"
#ifdef LADLE_MPI
#include "ladle/parallel/mpi_exchange.hpp"
#endif

using namespace ladle;

namespace {

struct BenchCase {
  std::string name;
  int dimension;
  KernelChoice kernel;
  double h_ratio;
  int steps;
};

/// DualSPHysics 01_DamBreak-like: tank 1.6 x 0.4 (height) x 0.67, column 0.4 x 0.3 x 0.67 (3D);
/// the 2D case is its x-y section.
struct Built {
  SolverSettings settings;
  PointCloud mesh;
  ImageGrid cavity;
};

Built build_case(const BenchCase& c, PairPrecision precision, bool thermal) {
  const double g = 9.81;
  test::BoxCase box;
  box.dimension = c.dimension;
  box.dx = c.dimension == 3 ? 0.4 / 47.0 : 0.4 / 300.0;
  const double depth = c.dimension == 3 ? 0.67 : 0.0;
  box.hi = Vec3(1.6, 0.4, depth);
  box.fluid_hi = Vec3(0.4, 0.3, depth);
  SolverSettings s;
  s.dimension = c.dimension;
  s.dx = box.dx;
  s.h = c.h_ratio * box.dx;
  s.kernel = c.kernel;
  s.rho0 = 1000;
  s.sound_speed = 10 * std::sqrt(2 * g * 0.3);
  s.viscosity = 1e-3;
  s.gravity = Vec3(0, -g, 0);
  s.lj_r0 = 0.25 * box.dx;
  s.alpha = 0.02;
  s.end_time = 1e9;
  // The box is closed, so with the air model its whole air space would be one bubble: set up
  // (a colour field over the tank) at every run and held in memory, while the step's cost is
  // what these cases measure, as DualSPHysics' (which has no air). The air's cost is measured
  // on the seed fill below, where the air matters.
  s.air.model = AirModelChoice::None;
  s.pair_precision = precision;
  // --thermal: the energy equation (issue 20) on the same tank, A356's values at 700 degC in a
  // sand mold (semi-infinite columns), its cost against the isothermal step's.
  if (thermal) {
    ThermalSettings& t = s.thermal;
    set_metal(t, material_properties(MaterialPreset::A356));
    t.initial_temperature = t.pour_temperature = 973.15;
    t.mold_model = MoldThermal::SemiInfinite;
  }
  box.support = 2 * s.h;
  Built b{s, test::make_box_particles(box), test::make_box_cavity(box)};
  return b;
}

/// Candidate pairs (5^d stencil of h cells, as the solver) and real pairs (r < 2h) of the fluid targets
/// against fluid and active ghosts, counted outside the solver so any solver version compares.
/// `ghost_real`: the real pairs whose source is a ghost (the boundary's share of the pair loop).
void pair_statistics(const Simulation& sim, double& real, double& candidates, double& ghost_real) {
  const auto& f = sim.fluid();
  const auto& gh = sim.ghosts();
  const auto& s = sim.settings();
  const double support = 2 * s.h, s2 = support * support;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const auto& x : f.x) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
  for (const auto& x : gh.x) { lo = lo.cwiseMin(x); hi = hi.cwiseMax(x); }
  lo -= Vec3::Constant(support);
  hi += Vec3::Constant(support);
  if (s.dimension == 2) { lo.z() = -support; hi.z() = support; }
  CellGrid fg, gg;
  // As the solver: cells of h (half the support), a 5^d stencil.
  fg.configure(lo, hi, 0.5 * support, s.dimension, -1, 2);
  gg.configure(lo, hi, 0.5 * support, s.dimension, -1, 2);
  fg.build(f.x);
  gg.build(gh.x);
  // As the solver's rate loop: the stencil's cells that meet the support's ball.
  const std::vector<std::uint32_t>& forder = fg.order();
  const std::vector<std::uint32_t>& gorder = gg.order();
  double r = 0, c = 0, rg = 0;
#pragma omp parallel for reduction(+ : r, c, rg)
  for (size_t i = 0; i < f.size(); ++i) {
    fg.for_each_ball_range_of(fg.coords_of(f.x[i]), f.x[i], support, [&](std::uint32_t b, std::uint32_t e) {
      for (std::uint32_t k = b; k < e; ++k) {
        c += 1;
        const double d2 = (f.x[i] - f.x[forder[k]]).squaredNorm();
        if (d2 < s2 && d2 > 0) r += 1;
      }
    });
    gg.for_each_ball_range_of(gg.coords_of(f.x[i]), f.x[i], support, [&](std::uint32_t b, std::uint32_t e) {
      for (std::uint32_t k = b; k < e; ++k) {
        const std::uint32_t j = gorder[k];
        if (!gh.active[j]) continue;
        c += 1;
        const double d2 = (f.x[i] - gh.x[j]).squaredNorm();
        if (d2 < s2) r += 1, rg += 1;
      }
    });
  }
  real = r;
  candidates = c;
  ghost_real = rg;
}

template <class T>
double cap(const std::vector<T>& v) { return double(v.capacity() * sizeof(T)); }

/// Bytes held by the particle arrays the solver reads (grids and scratch not included).
double particle_bytes(const Simulation& sim) {
  const auto& f = sim.fluid();
  const auto& g = sim.ghosts();
  const auto& w = sim.walls();
  const auto& in = sim.inlet();
  double b = cap(f.x) + cap(f.v) + cap(f.v_half) + cap(f.a) + cap(f.rho) + cap(f.rho_half) +
             cap(f.drho) + cap(f.p) + cap(f.m) + cap(f.strain) + cap(f.id);
  b += cap(g.x) + cap(g.detecting_point) + cap(g.normal) + cap(g.v) + cap(g.rho) + cap(g.p) + cap(g.m) +
       cap(g.strain) + cap(g.active);
  b += cap(w.x);
  b += cap(in.x) + cap(in.v) + cap(in.gate) + cap(in.layer);
  return b;
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec) + double(u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_stime.tv_usec);
}

double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) * 1024.0;
}

/// One timed run: `steps` steps after an untimed first one.
struct Timing {
  double wall = 0, cpu = 0;
  Simulation::PhaseTimes phases;
  size_t fluid = 0, total = 0;
};

Timing time_run(const Built& b, int threads, int steps, bool print_statistics) {
  omp_set_num_threads(threads);
  Simulation sim(b.settings, b.mesh, &b.cavity);
  sim.step();  // first step: first-touch of scratch, not timed
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  for (int k = 0; k < steps; ++k) sim.step();
  Timing t;
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.cpu = cpu_seconds() - c0;
  t.phases = sim.phase_times();
  const size_t nf = sim.fluid().size(), ng = sim.ghosts().size(), nw = sim.walls().size();
  t.fluid = nf;
  t.total = nf + ng + nw;
  if (print_statistics) {
    double real = 0, cand = 0, ghost_real = 0;
    pair_statistics(sim, real, cand, ghost_real);
    size_t active_ghosts = 0;
    for (std::uint8_t a : sim.ghosts().active) active_ghosts += a != 0;
    std::printf("particles: %zu (fluid %zu, ghost %zu of which %zu active, wall %zu)\n", t.total, nf, ng,
                active_ghosts, nw);
    std::printf("pairs per step: real %.4g (%.1f per fluid particle; %.1f %% of them with a ghost), candidates "
                "tested %.4g (%.2f per real pair)\n",
                real, real / double(nf), 100 * ghost_real / real, cand, cand / real);
    std::printf("memory: solver %.0f B/particle (particle arrays %.0f, grids and scratch included); peak RSS %.0f "
                "B/particle (whole process: the mesh and cavity image of the setup included)\n",
                double(sim.memory_bytes()) / double(t.total), particle_bytes(sim) / double(t.total),
                peak_rss_bytes() / double(t.total));
    std::printf("memory: of the solver's, the wall guard %.1f B/particle (its distance image in tiles near the "
                "surface, wall_guard.hpp)\n",
                double(sim.wall_guard().memory_bytes()) / double(t.total));
  }
  return t;
}

void run_case(const BenchCase& c, int steps_override, int repeat, PairPrecision precision,
              const std::vector<int>& thread_counts, bool thermal) {
  const int steps = steps_override > 0 ? steps_override : c.steps;
  Built b = build_case(c, precision, thermal);
  std::printf("\n== %s: %dD dam break, %s, h = %.2f dx, %s pair terms%s, %d steps, median of %d alternating runs ==\n",
              c.name.c_str(), c.dimension, c.kernel == KernelChoice::CubicSpline ? "cubic spline" : "Wendland C2",
              c.h_ratio, precision == PairPrecision::Mixed ? "mixed-precision" : "double",
              thermal ? ", energy equation" : "", steps, repeat);
  // 1 and 2 threads alternate, so that a slow spell of the (shared, virtual) machine falls on
  // both; the median run of each is reported, as the anchor's median of three.
  std::vector<Timing> runs[3];
  for (int r = 0; r < repeat; ++r)
    for (int threads : thread_counts)
      runs[threads].push_back(time_run(b, threads, steps, r == 0 && threads == thread_counts.front()));
  double rate[3] = {0, 0, 0};
  for (int threads : thread_counts) {
    auto& v = runs[threads];
    std::sort(v.begin(), v.end(), [](const Timing& a, const Timing& b) { return a.wall < b.wall; });
    const Timing& t = v[v.size() / 2];
    rate[threads] = double(t.total) * steps / t.wall;
    const auto& ph = t.phases;
    const double sum = ph.predict + ph.sort + ph.ghosts + ph.rates + ph.integrate + ph.inlet + ph.thermal;
    std::string walls;
    for (const Timing& x : v) walls += (walls.empty() ? "" : " ") + std::to_string(x.wall).substr(0, 5);
    // On a shared machine the wall time includes time the cores gave to other work; the CPU
    // time (all threads, OpenMP spin-waits included) gives the per-core rate that the
    // machine's own load does not dilute.
    std::printf("%d thread%s: %.3f s wall (runs: %s), %.3f s CPU; %.4g particle-steps/s (fluid only %.4g); "
                "per CPU-second %.4g; phases %%: predict %.2f sort %.2f ghosts %.2f rates %.2f integrate %.2f "
                "inlet %.2f thermal %.2f\n",
                threads, threads > 1 ? "s" : " ", t.wall, walls.c_str(), t.cpu, rate[threads],
                double(t.fluid) * steps / t.wall, double(t.total) * steps / t.cpu, 100 * ph.predict / sum,
                100 * ph.sort / sum, 100 * ph.ghosts / sum, 100 * ph.rates / sum, 100 * ph.integrate / sum,
                100 * ph.inlet / sum, 100 * ph.thermal / sum);
  }
  if (thread_counts.size() == 2) std::printf("speed-up 2 threads / 1: %.2f (medians)\n", rate[2] / rate[1]);
}

#ifdef LADLE_MPI
/// The case on MPI ranks: `steps` timed steps after an untimed first, the slowest rank's wall
/// time, the global particle counts, rank 0's phases and the exchange's figures.
int run_on_ranks(const BenchCase& c, int steps_override, PairPrecision precision, int argc, char** argv) {
  MpiSession mpi(argc, argv);
  const int steps = steps_override > 0 ? steps_override : c.steps;
  Built b = build_case(c, precision, false);
  MpiExchange ranks(b.settings);
  Simulation sim(b.settings, b.mesh, &b.cavity, StartFrom::Mesh, &ranks);
  sim.step();
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) sim.step();
  const double wall = ranks.max(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  const double fluid = ranks.sum(double(sim.fluid().size()));
  const double total = fluid + double(sim.domain().mold_ghosts + sim.domain().mold_walls);  // a rank holds its part
  const auto summary = ranks.summary();
  if (mpi.rank() != 0) return 0;
  const auto& ph = sim.phase_times();
  std::printf("\n== %s on %d MPI ranks, %d thread(s) each, %d steps ==\n", c.name.c_str(), mpi.ranks(),
              omp_get_max_threads(), steps);
  std::printf("%.3f s wall (the slowest rank); %.4g particle-steps/s (fluid only %.4g); rank 0's phases s: predict "
              "%.2f sort %.2f ghosts %.2f rates %.2f integrate %.2f inlet %.2f\n",
              wall, total * steps / wall, fluid * steps / wall, ph.predict, ph.sort, ph.ghosts, ph.rates, ph.integrate,
              ph.inlet);
  std::string line;
  for (const auto& [key, value] : summary) line += (line.empty() ? "" : ", ") + key + " " + std::to_string(value);
  std::printf("exchange (whole run, first step included): %s\n", line.c_str());
  return 0;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  const std::vector<BenchCase> cases = {
      {"3d-1.73", 3, KernelChoice::CubicSpline, 1.73, 10},
      {"3d-1.30", 3, KernelChoice::CubicSpline, 1.30, 10},
      {"2d-1.41", 2, KernelChoice::WendlandC2, 1.41, 60},
      {"2d-1.30", 2, KernelChoice::WendlandC2, 1.30, 60},
  };
  std::vector<std::string> wanted;
  int steps = 0, repeat = 5;
  PairPrecision precision = SolverSettings{}.pair_precision;
  std::vector<int> thread_counts = {1, 2};
  bool on_ranks = false, thermal = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--mpi")) {
      on_ranks = true;
      continue;
    }
    if (!std::strcmp(argv[i], "--thermal")) {
      thermal = true;
      continue;
    }
    if (!std::strcmp(argv[i], "--steps") && i + 1 < argc) steps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--pair-precision") && i + 1 < argc) {
      const std::string p = argv[++i];
      if (p != "double" && p != "mixed") {
        std::fprintf(stderr, "ladle-bench: --pair-precision: expected double or mixed, got '%s'\n", p.c_str());
        return 2;
      }
      precision = p == "mixed" ? PairPrecision::Mixed : PairPrecision::Double;
    } else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) {
      const int n = std::atoi(argv[++i]);
      if (n != 1 && n != 2) {
        std::fprintf(stderr, "ladle-bench: --threads: expected 1 or 2, got '%s'\n", argv[i]);
        return 2;
      }
      thread_counts = {n};
    } else if (!std::strcmp(argv[i], "--list")) { for (auto& c : cases) std::printf("%s\n", c.name.c_str()); return 0; }
    else wanted.emplace_back(argv[i]);
  }
  if (on_ranks) {
#ifdef LADLE_MPI
    for (const auto& c : cases)
      if (wanted.size() == 1 && wanted[0] == c.name) return run_on_ranks(c, steps, precision, argc, argv);
    std::fprintf(stderr, "ladle-bench: --mpi takes one case name (--list)\n");
    return 2;
#else
    std::fprintf(stderr, "ladle-bench: --mpi needs an MPI build (-DLADLE_MPI=ON)\n");
    return 2;
#endif
  }
  std::printf("ladle-bench: particle-steps/s count fluid + ghost + wall particles (DualSPHysics counts fluid + boundary)\n");
  for (const auto& c : cases) {
    bool run = wanted.empty();
    for (auto& w : wanted) run = run || w == c.name;
    if (run) run_case(c, steps, repeat, precision, thread_counts, thermal);
  }
  return 0;
}
