// SPDX-License-Identifier: MIT
#include "ladle/integrate/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "ladle/boundary/ghost_update.hpp"
#include "ladle/core/thread_partition.hpp"
#include "ladle/core/error.hpp"
#include "ladle/kernels/cubic_spline.hpp"
#include "ladle/kernels/wendland_c2.hpp"
#include "ladle/particles/particle_kind.hpp"
#include "ladle/physics/eos_tait.hpp"
#include "ladle/physics/fluid_rates.hpp"

namespace ladle {

std::string_view limit_name(TimeStepLimit l) {
  switch (l) {
    case TimeStepLimit::Cfl: return "cfl";
    case TimeStepLimit::Force: return "force";
    case TimeStepLimit::Viscous: return "viscous";
    case TimeStepLimit::Output: return "output";
  }
  return "?";
}

SolverSettings SolverSettings::from_case(const CaseConfig& c) {
  SolverSettings s;
  s.dimension = c.dimension;
  s.dx = c.dx;
  s.h = c.h();
  s.kernel = c.kernel;
  s.rho0 = c.density;
  s.sound_speed = c.sound_speed;
  s.viscosity = c.viscosity;
  s.gravity = c.run_gravity();
  s.wall = c.wall;
  s.ghost_pressure = c.ghost_pressure;
  s.viscosity_model = c.viscosity_model;
  s.lj_r0 = c.lj_r0_ratio * c.dx;
  s.lj_b0 = c.lj_b0;
  s.lj_a = c.lj_a;
  s.lj_b = c.lj_b;
  s.alpha = c.alpha_viscosity;
  s.beta = c.beta_viscosity;
  s.eta_ratio = c.eta_ratio;
  s.density_diffusion = c.density_diffusion;
  s.tension_limit = c.tension_limit;
  s.cfl = c.cfl;
  s.periodic_axis = c.periodic_axis;
  s.start_time = c.start_time;
  s.end_time = c.end_time;
  s.max_density_deviation = c.max_density_deviation;
  s.min_time_step = c.min_time_step;
  s.gates = c.gates;
  return s;
}

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
/// Inside a parallel region: body(i) for this thread's share of [0, n) in `partition`.
template <class F>
void for_share(const ThreadPartition& partition, size_t n, F&& body) {
  const auto share = partition.range(n, omp_get_thread_num(), omp_get_num_threads());
  for (size_t i = share.first; i < share.second; ++i) body(i);
}
}  // namespace

/// Grids, scratch arrays and the cavity's signed distance: the parts of the state that are
/// derived (rebuilt from the particles), kept out of the public header.
struct Simulation::Impl {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  CellGrid fluid_grid, ghost_grid, wall_grid, inlet_grid;
  // 3D: the fluid again, in support-size cells with a 3^3 stencil, for the ghosts' Shepard
  // sums: 27 cells to walk instead of 125 for 1.7 times the candidates, 20 % less ghost time in
  // the casting fill (in 2D, 9 cells against 25, no gain: the fluid grid serves).
  CellGrid shepard_grid;
  std::vector<std::uint32_t> ghosts_near_fluid;  ///< scratch of the ghost update (no per-step allocation)
  GhostCells ghost_cells;  ///< the ghosts' cells in the grid their Shepard sums search (fixed)
  bool use_shepard_grid = false;
  /// The grid the ghosts' Shepard sums search; ghost_cells hold cells of this grid.
  CellGrid& ghost_search_grid() { return use_shepard_grid ? shepard_grid : fluid_grid; }
  // Inlet particles as a neighbour source: fixed density rho0, pressure 0, mass rho0 V.
  std::vector<Real> inlet_rho, inlet_p, inlet_m;
  std::vector<int> inlet_gate;  ///< gate of each inlet particle, in the inlet grid's order
  std::vector<std::array<Real, 6>> inlet_strain;
  // Leak test: the mesher's signed distance (positive inside the cavity), if given.
  std::optional<ImageGrid> cavity;
  const PointField* sdf = nullptr;
  TaitEos eos{1000.0, 40.0};
  // Inlet particles reordered by their grid (identity order for the fused rate loop).
  std::vector<Vec3> inlet_x, inlet_v;
  std::vector<std::uint8_t> leaving;  ///< leak test flags, per fluid particle
  ThreadPartition partition;  ///< the fluid's split among the threads, kept by every per-particle loop
  /// Per fluid-grid cell: every point of the cell lies inside the cavity (signed distance > 0
  /// with a margin), so a particle there needs no wall-contact test. Empty: test everywhere.
  std::vector<std::uint8_t> deep_inside;
  // 1 / rho and p / rho^2 of each source, per step, for the fused rate loop.
  std::vector<Real> fluid_inv_rho, fluid_p_rho2, ghost_inv_rho, ghost_p_rho2, inlet_inv_rho, inlet_p_rho2;

  /// Trilinear (bilinear in 2D) sample of the signed distance at p; +inf without a cavity.
  double signed_distance(const Vec3& p, int dimension) const {
    if (!sdf) return 1e300;
    const ImageGrid& g = *cavity;
    double f[3];
    int i0[3];
    for (int a = 0; a < 3; ++a) {
      if (a >= dimension || g.cells[static_cast<size_t>(a)] == 1) {
        i0[a] = 0;
        f[a] = 0;
        continue;
      }
      double s = (p[a] - g.origin[a]) / g.spacing - 0.5;
      int n = g.cells[static_cast<size_t>(a)];
      if (s < 0 || s > n - 1) return -1e300;  // outside the mask: outside the mold's box
      i0[a] = std::min(int(std::floor(s)), n - 2);
      f[a] = s - i0[a];
    }
    double sum = 0.0;
    for (int c = 0; c < 8; ++c) {
      int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
      if ((dj && g.cells[1] == 1) || (dk && g.cells[2] == 1)) continue;
      double w = (di ? f[0] : 1 - f[0]) * (g.cells[1] == 1 ? 1.0 : (dj ? f[1] : 1 - f[1])) *
                 (g.cells[2] == 1 ? 1.0 : (dk ? f[2] : 1 - f[2]));
      sum += w * sdf->values[static_cast<size_t>(g.index(i0[0] + di, i0[1] + dj, i0[2] + dk))];
    }
    return sum;
  }
};

Simulation::Simulation(SolverSettings settings, const PointCloud& mesh, const ImageGrid* cavity)
    : impl_(std::make_unique<Impl>()), settings_(std::move(settings)) {
  const auto& s = settings_;
  const int d = s.dimension;
  const Real volume = std::pow(s.dx, d);
  impl_->eos = TaitEos(s.rho0, s.sound_speed, s.tension_limit);
  const std::string file = "mesh particles";
  const auto& kind = mesh.require("kind", 1, file).values;
  const auto& normal = mesh.require("normal", 3, file).values;
  const auto& detect = mesh.require("detecting_point", 3, file).values;
  const auto& measure = mesh.require("measure", 1, file).values;
  const auto& gate_id = mesh.require("gate_id", 1, file).values;
  const auto& layer = mesh.require("layer", 1, file).values;
  auto vec3 = [](const std::vector<double>& v, size_t i) { return Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]); };

  // Periodic runs drop the walls that close the periodic direction and what lies beyond it.
  auto outside_period = [&](const Vec3& x, const Vec3& n) {
    if (s.periodic_axis < 0) return false;
    if (std::abs(n[s.periodic_axis]) > 0.9) return true;  // a wall closing the periodic direction
    return x[s.periodic_axis] < s.periodic_lo || x[s.periodic_axis] >= s.periodic_hi;
  };

  impl_->lo = Vec3::Constant(1e300);
  impl_->hi = Vec3::Constant(-1e300);
  gates_.resize(s.gates.size());
  for (size_t g = 0; g < s.gates.size(); ++g) {
    gates_[g].name = s.gates[g].name;
    gates_[g].schedule = s.gates[g].schedule;
    gates_[g].dx = s.dx;
    gates_[g].dimension = d;
  }
  const bool need_strain = s.viscosity > 0 && s.viscosity_model == ViscosityModel::StrainRate;
  fluid_.with_strain = need_strain;  // the strain rate is stored only where the model reads it
  std::vector<Vec3> blocks;  // initial fluid positions
  for (size_t i = 0; i < mesh.points.size(); ++i) {
    const Vec3 x = mesh.points[i];
    impl_->lo = impl_->lo.cwiseMin(x);
    impl_->hi = impl_->hi.cwiseMax(x);
    if (static_cast<ParticleKind>(int(kind[i])) != ParticleKind::Fluid && outside_period(x, vec3(normal, i))) continue;
    switch (static_cast<ParticleKind>(int(kind[i]))) {
      case ParticleKind::Fluid: blocks.push_back(x); break;
      case ParticleKind::Wall:
        walls_.x.push_back(x);
        walls_.normal.push_back(vec3(normal, i));
        walls_.measure.push_back(measure[i]);
        break;
      case ParticleKind::Ghost:
        ghosts_.x.push_back(x);
        ghosts_.detecting_point.push_back(vec3(detect, i));
        ghosts_.normal.push_back(vec3(normal, i));
        break;
      case ParticleKind::Inlet: {
        int g = int(gate_id[i]);
        if (g < 0 || g >= int(gates_.size()))
          throw InputError(file, "particle " + std::to_string(i), "inlet particle of unknown gate " + std::to_string(g));
        gates_[size_t(g)].normal = vec3(normal, i);
        if (int(layer[i]) == 0) gates_[size_t(g)].front_layer.push_back(x);
        break;
      }
    }
  }
  if (s.periodic_axis >= 0) {
    impl_->lo[s.periodic_axis] = s.periodic_lo;
    impl_->hi[s.periodic_axis] = s.periodic_hi;
  }
  for (auto& g : gates_) {
    if (g.front_layer.empty()) throw InputError(file, "gate '" + g.name + "'", "has no inlet particles");
    g.open_area = Real(g.front_layer.size()) * std::pow(s.dx, d - 1);
  }

  // Initial fluid at hydrostatic density: depth below the highest particle of the connected
  // body along gravity (blocks are boxes, so the top row lies dx/2 under the block's top).
  const Vec3 gdir = s.gravity.norm() > 0 ? Vec3(s.gravity.normalized()) : Vec3::Zero();
  double top = -1e300;
  for (const Vec3& x : blocks) top = std::max(top, -x.dot(gdir));
  for (const Vec3& x : blocks) {
    const double depth_below = top - (-x.dot(gdir)) + 0.5 * s.dx;
    const double p = s.rho0 * s.gravity.norm() * depth_below;
    const double rho = impl_->eos.density(p);
    size_t i = fluid_.push(x, Vec3::Zero(), rho, rho * volume, next_id_++);
    fluid_.p[i] = p;
  }
  fluid_.shrink_to_fit();

  const Real margin = 2.0 * s.h + 2.0 * s.dx;
  Vec3 lo = impl_->lo - Vec3::Constant(margin), hi = impl_->hi + Vec3::Constant(margin);
  if (d == 2) {
    lo.z() = -s.h;
    hi.z() = s.h;
  }
  if (s.periodic_axis >= 0) {
    lo[s.periodic_axis] = s.periodic_lo;
    hi[s.periodic_axis] = s.periodic_hi;
  }
  impl_->lo = lo;
  impl_->hi = hi;
  // Half-support cells with a 5^d stencil: about 1.7 (3D) / 1.4 (2D) times fewer candidates
  // than support-size cells with 3^d. The Lennard-Jones walls act only within r0 < h: cells
  // of h with a 3^d stencil.
  const double cell = s.h;
  for (CellGrid* g : {&impl_->fluid_grid, &impl_->ghost_grid, &impl_->inlet_grid})
    g->configure(lo, hi, cell, d, s.periodic_axis, 2);
  impl_->wall_grid.configure(lo, hi, std::max(cell, s.lj_r0), d, s.periodic_axis, 1);
  impl_->use_shepard_grid = d == 3 && s.periodic_axis < 0;
  if (impl_->use_shepard_grid) impl_->shepard_grid.configure(lo, hi, 2.0 * s.h, d, -1, 1);

  // Ghosts and walls never move: sort them by cell once so their sums read memory in order.
  {
    CellGrid& gg = impl_->ghost_grid;
    gg.build(ghosts_.x);
    auto order = gg.order();
    auto reorder = [&](std::vector<Vec3>& f) {
      std::vector<Vec3> t(f.size());
      for (size_t k = 0; k < order.size(); ++k) t[k] = f[order[k]];
      f.swap(t);
    };
    reorder(ghosts_.x);
    reorder(ghosts_.detecting_point);
    reorder(ghosts_.normal);
    gg.build(ghosts_.x);
    const size_t n = ghosts_.size();
    ghosts_.v.assign(n, Vec3::Zero());
    ghosts_.rho.assign(n, s.rho0);
    ghosts_.p.assign(n, 0.0);
    ghosts_.volume = volume;
    ghosts_.m.assign(n, s.rho0 * volume);
    if (need_strain) ghosts_.strain.assign(n, {0, 0, 0, 0, 0, 0});
    ghosts_.active.assign(n, 0);
    impl_->wall_grid.build(walls_.x);
    // Static grids, marked once: a fluid particle away from the mold skips their stencils.
    gg.mark_stencils_with_particles();
    impl_->wall_grid.mark_stencils_with_particles();
    impl_->ghost_cells.assign(impl_->ghost_search_grid(), ghosts_);
  }

  if (cavity) {
    impl_->cavity = *cavity;
    impl_->sdf = impl_->cavity->find("signed_distance");
  }
  if (impl_->sdf) {
    // A (bi/tri)linear sample of a distance image changes by at most sqrt(d) per unit length,
    // so a cell whose centre lies deeper than sqrt(d) half-diagonals (plus dx to spare) is
    // inside everywhere. Most of the fluid is in such cells: the contact test of step 6 then
    // costs a lookup, not a distance sample (8 % of a 2D dam break's step before).
    const CellGrid& fg = impl_->fluid_grid;
    impl_->deep_inside.assign(size_t(fg.n_cells()), 0);
    for (int c = 0; c < fg.n_cells(); ++c) {
      Vec3 lower, upper;
      fg.cell_box(c, lower, upper);
      if (d == 2) lower.z() = upper.z() = 0.5 * (lower.z() + upper.z());
      const double half_diagonal = 0.5 * (upper - lower).norm();
      const double depth = impl_->signed_distance(0.5 * (lower + upper), d);
      impl_->deep_inside[size_t(c)] = depth > std::sqrt(double(d)) * half_diagonal + s.dx;
    }
  }
  time_ = s.start_time;
}

Simulation::~Simulation() = default;

PointCloud Simulation::snapshot() const {
  PointCloud c;
  const size_t nf = fluid_.size(), ni = inlet_.size(), n = nf + ni;
  c.points.reserve(n);
  auto& vel = c.add_field("velocity", 3);
  auto& rho = c.add_field("density", 1);
  auto& p = c.add_field("pressure", 1);
  auto& m = c.add_field("mass", 1);
  auto& kind = c.add_field("kind", 1, true);
  auto& id = c.add_field("id", 1, true);
  for (auto* f : {&vel, &rho, &p, &m, &kind, &id}) f->values.reserve(n * size_t(f->components));
  for (size_t i = 0; i < nf; ++i) {
    c.points.push_back(fluid_.x[i]);
    for (int a = 0; a < 3; ++a) vel.values.push_back(fluid_.v[i][a]);
    rho.values.push_back(fluid_.rho[i]);
    p.values.push_back(fluid_.p[i]);
    m.values.push_back(fluid_.m[i]);
    kind.values.push_back(double(ParticleKind::Fluid));
    id.values.push_back(double(fluid_.id[i]));
  }
  for (size_t i = 0; i < ni; ++i) {
    c.points.push_back(inlet_.x[i]);
    for (int a = 0; a < 3; ++a) vel.values.push_back(inlet_.v[i][a]);
    rho.values.push_back(settings_.rho0);
    p.values.push_back(0.0);
    m.values.push_back(settings_.rho0 * std::pow(settings_.dx, settings_.dimension));
    kind.values.push_back(double(ParticleKind::Inlet));
    id.values.push_back(-1.0 - inlet_.gate[i]);
  }
  std::ostringstream t;
  t.precision(12);
  t << time_;
  c.metadata["time"] = t.str();
  c.metadata["step"] = std::to_string(steps_);
  c.metadata["dimension"] = std::to_string(settings_.dimension);
  c.metadata["dx"] = std::to_string(settings_.dx);
  c.metadata["h"] = std::to_string(settings_.h);
  return c;
}

size_t Simulation::memory_bytes() const {
  auto c = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  const Impl& im = *impl_;
  size_t b = fluid_.memory_bytes();
  b += c(ghosts_.x) + c(ghosts_.detecting_point) + c(ghosts_.normal) + c(ghosts_.v) + c(ghosts_.rho) + c(ghosts_.p) +
       c(ghosts_.m) + c(ghosts_.strain) + c(ghosts_.active);
  b += c(walls_.x) + c(walls_.normal) + c(walls_.measure);
  b += c(inlet_.x) + c(inlet_.v) + c(inlet_.gate) + c(inlet_.layer);
  for (const CellGrid* g : {&im.fluid_grid, &im.ghost_grid, &im.wall_grid, &im.inlet_grid, &im.shepard_grid})
    b += g->memory_bytes();
  b += c(im.inlet_rho) + c(im.inlet_p) + c(im.inlet_m) + c(im.inlet_strain) + c(im.inlet_x) + c(im.inlet_v) +
       c(im.leaving) + c(im.ghosts_near_fluid) + im.ghost_cells.memory_bytes();
  for (const auto* v : {&im.fluid_inv_rho, &im.fluid_p_rho2, &im.ghost_inv_rho, &im.ghost_p_rho2, &im.inlet_inv_rho,
                        &im.inlet_p_rho2})
    b += c(*v);
  return b;
}

std::uint64_t Simulation::fixed_particles_fingerprint() const {
  std::uint64_t h = fnv1a64(ghosts_.x.data(), ghosts_.x.size() * sizeof(Vec3));
  h = fnv1a64(ghosts_.detecting_point.data(), ghosts_.detecting_point.size() * sizeof(Vec3), h);
  h = fnv1a64(walls_.x.data(), walls_.x.size() * sizeof(Vec3), h);
  for (const auto& g : gates_) h = fnv1a64(g.front_layer.data(), g.front_layer.size() * sizeof(Vec3), h);
  return h;
}

void Simulation::write_state(StateWriter& out) const {
  out.put(fixed_particles_fingerprint());
  out.put<std::uint8_t>(fluid_.with_strain);
  const FluidParticles& f = fluid_;
  for (const auto* v : {&f.x, &f.v, &f.v_half, &f.a}) out.put_vector(*v);
  for (const auto* v : {&f.rho, &f.rho_half, &f.drho, &f.p, &f.m}) out.put_vector(*v);
  out.put_vector(f.strain);
  out.put_vector(f.id);
  out.put_vector(inlet_.x);
  out.put_vector(inlet_.v);
  out.put_vector(inlet_.gate);
  out.put_vector(inlet_.layer);
  out.put<std::uint64_t>(gates_.size());
  for (const auto& g : gates_) {
    out.put(g.travelled);
    out.put(g.layers_converted);
    out.put(g.scheduled_volume);
  }
  out.put<std::uint64_t>(leaks_.size());
  for (const auto& l : leaks_) {
    out.put(l.time);
    out.put(l.id);
    out.put(l.position);
    out.put(l.velocity);
  }
  out.put(time_);
  out.put(dt_);
  out.put(dt_prev_);
  out.put(limit_);
  out.put(steps_);
  out.put(next_id_);
  out.put(wall_contacts_);
  out.put(diag_);
  out.put(times_);
}

void Simulation::read_state(StateReader& in) {
  if (in.get<std::uint64_t>() != fixed_particles_fingerprint())
    throw StateFileError("its ghosts, walls or gates differ from this mesh (was the mold meshed again?)");
  if (in.get<std::uint8_t>() != std::uint8_t(fluid_.with_strain))
    throw StateFileError("it was written with another viscosity model");
  FluidParticles& f = fluid_;
  for (auto* v : {&f.x, &f.v, &f.v_half, &f.a}) in.get_vector(*v);
  for (auto* v : {&f.rho, &f.rho_half, &f.drho, &f.p, &f.m}) in.get_vector(*v);
  in.get_vector(f.strain);
  in.get_vector(f.id);
  const size_t n = f.x.size();
  for (size_t size : {f.v.size(), f.v_half.size(), f.a.size(), f.rho.size(), f.rho_half.size(), f.drho.size(),
                      f.p.size(), f.m.size(), f.id.size()})
    if (size != n) throw StateFileError("fluid arrays of unequal length");
  if (f.with_strain && f.strain.size() != n) throw StateFileError("fluid strain array of the wrong length");
  in.get_vector(inlet_.x);
  in.get_vector(inlet_.v);
  in.get_vector(inlet_.gate);
  in.get_vector(inlet_.layer);
  if (in.get<std::uint64_t>() != gates_.size()) throw StateFileError("gate count differs from this case");
  for (auto& g : gates_) {
    g.travelled = in.get<Real>();
    g.layers_converted = in.get<std::int64_t>();
    g.scheduled_volume = in.get<Real>();
  }
  leaks_.resize(in.get<std::uint64_t>());
  for (auto& l : leaks_) {
    l.time = in.get<Real>();
    l.id = in.get<std::int64_t>();
    l.position = in.get<Vec3>();
    l.velocity = in.get<Vec3>();
  }
  time_ = in.get<Real>();
  dt_ = in.get<Real>();
  dt_prev_ = in.get<Real>();
  limit_ = in.get<TimeStepLimit>();
  steps_ = in.get<std::int64_t>();
  next_id_ = in.get<std::int64_t>();
  wall_contacts_ = in.get<std::int64_t>();
  diag_ = in.get<StepDiagnostics>();
  times_ = in.get<PhaseTimes>();
}

Real Simulation::fluid_volume() const {
  Real v = 0;
  for (size_t i = 0; i < fluid_.size(); ++i) v += fluid_.m[i] / settings_.rho0;
  return v;
}

namespace {

template <class Kernel>
struct StepKernels {
  static void rates(const Kernel& k, FluidParticles& f, GhostParticles& g, const std::array<SphSource, 3>& sources,
                    const CellGrid& fluid_grid, const CellGrid& wall_grid, const WallParticles& walls,
                    const MomentumParameters& mp, bool need_strain, DensityDiffusion diffusion, int dimension,
                    ThreadPartition& partition) {
    SphTargets ft{&fluid_grid, f.x.data(), f.v.data(), f.rho.data(), f.p.data(), f.m.data(), nullptr};
    // The fused loop shares one 1/(r^2 + eta^2) between the diffusion, Eq. (10) and Morris.
    auto close = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); };
    const bool one_eta = close(mp.eta2, mp.av.eta2) && (diffusion.coefficient == 0.0 || close(mp.eta2, diffusion.eta2));
    if (!need_strain && one_eta) {
      const bool periodic = fluid_grid.periodic_axis() >= 0;
      auto run = [&](auto dim, auto per) {
        fused_rates<decltype(dim)::value, decltype(per)::value>(k, ft, 0, f.size(), sources, &wall_grid,
                                                                walls.x.data(), mp, diffusion, f.drho.data(),
                                                                f.a.data(), partition);
      };
      using T = std::true_type;
      using F = std::false_type;
      if (dimension == 2) {
        if (periodic) run(std::integral_constant<int, 2>{}, T{}); else run(std::integral_constant<int, 2>{}, F{});
      } else {
        if (periodic) run(std::integral_constant<int, 3>{}, T{}); else run(std::integral_constant<int, 3>{}, F{});
      }
      return;
    }
    density_rate_and_strain(k, ft, 0, f.size(), sources, f.drho.data(), need_strain ? f.strain.data() : nullptr,
                            diffusion);
    if (need_strain && g.size() > 0) {
      SphTargets gt{&fluid_grid, g.x.data(), g.v.data(), g.rho.data(), g.p.data(), g.m.data(), g.active.data()};
      density_rate_and_strain(k, gt, 0, g.size(), sources, nullptr, g.strain.data());
    }
    acceleration(k, ft, f.strain.data(), 0, f.size(), sources, &wall_grid, walls.x.data(), mp, f.a.data());
  }
};

}  // namespace

void Simulation::step(Real dt_cap) {
  using clock = std::chrono::steady_clock;
  const auto& s = settings_;
  Impl& im = *impl_;
  const int d = s.dimension;
  const Real volume = std::pow(s.dx, d);
  const size_t n = fluid_.size();

  // 1. Sort the fluid by cell (counting sort) and reorder its arrays to match.
  auto t0 = clock::now();
  im.partition.rebalance(omp_get_max_threads());  // from the last step's rate loop
  im.fluid_grid.build(fluid_.x);
  fluid_.permute(im.fluid_grid.order(), &im.partition);
  im.fluid_grid.set_identity_order();  // the permuted particles are in cell order: no second sort
  times_.sort += seconds_since(t0);

  // 2. Predictor: values at integer time n from the half step and the last step's rates,
  // Eq. (12) leapfrog (after the sort, so that v, rho and p need no reordering).
  t0 = clock::now();
  const double half_prev = 0.5 * dt_prev_;
  // 1/rho and p/rho^2 once per particle per step: the Shepard sums and the rate loop read them.
  im.fluid_inv_rho.resize(n);
  im.fluid_p_rho2.resize(n);
#pragma omp parallel if (n > kParallelStream)
  for_share(im.partition, n, [&](size_t i) {
    fluid_.v[i] = fluid_.v_half[i] + half_prev * fluid_.a[i];
    const double rho = fluid_.rho_half[i] + half_prev * fluid_.drho[i];
    const double p = im.eos.pressure(rho);
    fluid_.rho[i] = rho;
    fluid_.p[i] = p;
    im.fluid_inv_rho[i] = 1.0 / rho;
    im.fluid_p_rho2[i] = p / (rho * rho);
  });
  times_.predict += seconds_since(t0);

  t0 = clock::now();
  // Inlet particles: positions follow from each gate's travelled distance (section 2.4).
  // As a source they are read in their grid's order.
  place_inlet_particles(gates_, time_, inlet_);
  im.inlet_rho.assign(inlet_.size(), s.rho0);
  im.inlet_p.assign(inlet_.size(), 0.0);
  im.inlet_m.assign(inlet_.size(), s.rho0 * volume);
  if (fluid_.with_strain) im.inlet_strain.assign(inlet_.size(), {0, 0, 0, 0, 0, 0});
  im.inlet_grid.build(inlet_.x);
  {
    const auto& order = im.inlet_grid.order();
    im.inlet_x.resize(order.size());
    im.inlet_v.resize(order.size());
    im.inlet_gate.resize(order.size());
    for (size_t k = 0; k < order.size(); ++k) {
      im.inlet_x[k] = inlet_.x[order[k]];
      im.inlet_v[k] = inlet_.v[order[k]];
      im.inlet_gate[k] = inlet_.gate[order[k]];
    }
    im.inlet_grid.set_identity_order();
  }
  times_.sort += seconds_since(t0);

  // 3. Type II ghosts from their detecting points, Eqs. (13)-(15).
  t0 = clock::now();
  // The same reciprocals of the ghosts and inlet particles (the fluid's came with the predictor).
  auto reciprocals = [](const std::vector<Real>& rho, const std::vector<Real>& p, std::vector<Real>& inv,
                        std::vector<Real>& p_rho2) {
    const size_t m = rho.size();
    inv.resize(m);
    p_rho2.resize(m);
    for (size_t k = 0; k < m; ++k) {  // serial: a stream, not worth a synchronisation
      inv[k] = 1.0 / rho[k];
      p_rho2[k] = p[k] / (rho[k] * rho[k]);
    }
  };
  SphSource fluid_src{&im.fluid_grid, fluid_.x.data(), fluid_.v.data(), fluid_.rho.data(), fluid_.p.data(),
                      fluid_.m.data(), fluid_.with_strain ? fluid_.strain.data() : nullptr, nullptr,
                      im.fluid_inv_rho.data(), im.fluid_p_rho2.data()};
  GhostUpdateParameters gp{s.wall, s.ghost_pressure, s.gravity, 0.05};
  gp.skip_unseen = !(s.viscosity > 0 && s.viscosity_model == ViscosityModel::StrainRate);
  // The grid the ghosts search, marked so that ghosts far from the fluid skip their sums.
  CellGrid& shepard_grid = im.ghost_search_grid();
  if (im.use_shepard_grid) shepard_grid.build(fluid_.x);
  shepard_grid.mark_stencils_with_particles();
  SphSource shepard_src = fluid_src;
  shepard_src.grid = &shepard_grid;
  auto ghost_pass = [&](const auto& kernel) {
    update_ghosts(kernel, ghosts_, 0, ghosts_.size(), shepard_src, im.fluid_grid, im.eos, gp, &im.ghosts_near_fluid,
                  &im.ghost_cells);
  };
  CubicSpline cubic(s.h, d);
  WendlandC2 wendland(s.h, d);
  if (s.kernel == KernelChoice::CubicSpline) ghost_pass(cubic); else ghost_pass(wendland);
  // Inlet particles carry the pressure of the fluid in front of their gate (inlet/gate_inlet.hpp).
  auto inlet_pass = [&](const auto& kernel) {
    update_inlet_pressure(kernel, gates_, im.inlet_gate.data(), im.inlet_x.data(), im.inlet_x.size(), fluid_src,
                          im.fluid_grid, im.eos, s.gravity, volume, im.inlet_rho.data(), im.inlet_p.data(),
                          im.inlet_m.data());
  };
  if (s.kernel == KernelChoice::CubicSpline) inlet_pass(cubic); else inlet_pass(wendland);
  times_.ghosts += seconds_since(t0);

  // 4. Rates: Eq. (6), strain rate, Eq. (7) with Eqs. (9), (10), (16).
  t0 = clock::now();
  reciprocals(ghosts_.rho, ghosts_.p, im.ghost_inv_rho, im.ghost_p_rho2);
  reciprocals(im.inlet_rho, im.inlet_p, im.inlet_inv_rho, im.inlet_p_rho2);
  SphSource ghost_src{&im.ghost_grid, ghosts_.x.data(), ghosts_.v.data(), ghosts_.rho.data(), ghosts_.p.data(),
                      ghosts_.m.data(), ghosts_.strain.empty() ? nullptr : ghosts_.strain.data(), ghosts_.active.data(), im.ghost_inv_rho.data(),
                      im.ghost_p_rho2.data()};
  SphSource inlet_src{&im.inlet_grid, im.inlet_x.data(), im.inlet_v.data(), im.inlet_rho.data(), im.inlet_p.data(),
                      im.inlet_m.data(), im.inlet_strain.empty() ? nullptr : im.inlet_strain.data(), nullptr, im.inlet_inv_rho.data(),
                      im.inlet_p_rho2.data()};
  std::array<SphSource, 3> sources{fluid_src, ghost_src, inlet_src};
  MomentumParameters mp;
  mp.gravity = s.gravity;
  mp.viscosity = s.viscosity;
  mp.sound_speed = s.sound_speed;
  mp.model = s.viscosity_model;
  mp.av = ArtificialViscosity{s.alpha, s.beta, s.h, std::pow(s.eta_ratio * s.h, 2)};
  mp.lj = LennardJones{s.lj_r0, s.lj_b0, s.lj_a, s.lj_b};
  mp.eta2 = 0.01 * s.h * s.h;
  const bool need_strain = s.viscosity > 0 && s.viscosity_model == ViscosityModel::StrainRate;
  const DensityDiffusion diffusion{2.0 * s.density_diffusion * s.h * s.sound_speed, 0.01 * s.h * s.h,
                                   s.rho0 * s.gravity / (s.sound_speed * s.sound_speed)};
  if (s.kernel == KernelChoice::CubicSpline)
    StepKernels<CubicSpline>::rates(cubic, fluid_, ghosts_, sources, im.fluid_grid, im.wall_grid, walls_, mp, need_strain,
                                    diffusion, d, im.partition);
  else
    StepKernels<WendlandC2>::rates(wendland, fluid_, ghosts_, sources, im.fluid_grid, im.wall_grid, walls_, mp,
                                   need_strain, diffusion, d, im.partition);
  times_.rates += seconds_since(t0);

  // 5. Corrector for time n, diagnostics, time step, kick and drift.
  t0 = clock::now();
  double vmax2 = 0.0, amax2 = 0.0, ke = 0.0, dev = 0.0;
  long bad = -1;
#pragma omp parallel if (n > kParallelStream) reduction(max : vmax2, amax2, dev) reduction(+ : ke)
  for_share(im.partition, n, [&](size_t i) {
    fluid_.v[i] = fluid_.v_half[i] + half_prev * fluid_.a[i];
    fluid_.rho[i] = fluid_.rho_half[i] + half_prev * fluid_.drho[i];
    const double v2 = fluid_.v[i].squaredNorm();
    vmax2 = std::max(vmax2, v2);
    amax2 = std::max(amax2, fluid_.a[i].squaredNorm());
    dev = std::max(dev, std::abs(fluid_.rho[i] - s.rho0) / s.rho0);
    ke += 0.5 * fluid_.m[i] * v2;
    if (!std::isfinite(v2) || !std::isfinite(fluid_.rho[i]) || !std::isfinite(fluid_.a[i].squaredNorm())) {
#pragma omp critical
      bad = long(i);
    }
  });
  diag_.kinetic_energy = ke;
  diag_.max_speed = std::sqrt(vmax2);
  diag_.max_density_deviation = dev;
  diag_.max_acceleration = std::sqrt(amax2);
  auto fail = [&](size_t i, const std::string& what) {
    std::ostringstream o;
    o << "instability at step " << steps_ << ", t = " << time_ << " s: " << what << " (fluid particle id "
      << fluid_.id[i] << ", position " << fluid_.x[i].transpose() << " m)";
    throw InstabilityError(o.str());
  };
  if (bad >= 0) fail(size_t(bad), "non-finite velocity, density or acceleration");
  if (dev > s.max_density_deviation) {
    size_t worst = 0;
    for (size_t i = 0; i < n; ++i)
      if (std::abs(fluid_.rho[i] - s.rho0) > std::abs(fluid_.rho[worst] - s.rho0)) worst = i;
    std::ostringstream o;
    o << "density deviation " << dev * 100 << " % exceeds max_density_deviation " << s.max_density_deviation * 100 << " %";
    fail(worst, o.str());
  }

  double vmax_inlet = 0.0;
  for (const auto& g : gates_) vmax_inlet = std::max(vmax_inlet, g.speed(time_));
  const double vmax = std::max(diag_.max_speed, vmax_inlet);
  const double dt_cfl = s.cfl * s.h / (s.sound_speed + vmax);
  const double dt_force = amax2 > 0 ? 0.25 * std::sqrt(s.h / std::sqrt(amax2)) : 1e300;
  const double nu = s.viscosity / s.rho0;
  const double dt_visc = nu > 0 ? 0.125 * s.h * s.h / nu : 1e300;
  dt_ = dt_cfl;
  limit_ = TimeStepLimit::Cfl;
  if (dt_force < dt_) { dt_ = dt_force; limit_ = TimeStepLimit::Force; }
  if (dt_visc < dt_) { dt_ = dt_visc; limit_ = TimeStepLimit::Viscous; }
  if (dt_cap < dt_) { dt_ = dt_cap; limit_ = TimeStepLimit::Output; }
  if (dt_ < s.min_time_step && limit_ != TimeStepLimit::Output) {
    size_t worst = 0;
    for (size_t i = 0; i < n; ++i)
      if (fluid_.a[i].squaredNorm() > fluid_.a[worst].squaredNorm()) worst = i;
    fail(worst, "time step " + std::to_string(dt_) + " s below min_time_step (limit: " + std::string(limit_name(limit_)) + ")");
  }

  const double dt = dt_;
  const double half = 0.5 * dt;
  // Wall contact and leaks, by the cavity's signed distance (positive inside). The composite
  // wall keeps fluid off the surface, but it has a trap: a particle that reaches the site of a
  // Type II ghost (dx/2 inside the wall, on the continued lattice) feels no force from it,
  // grad W(0) = 0, and the ghosts around it balance; the Lennard-Jones layer (r0 = dx/4 at a
  // dx/2 spacing) leaves gaps at the midpoints. So a particle whose centre crossed the surface
  // by less than dx is put back at r0 inside the cavity along the distance's gradient, and its
  // velocity into the wall is removed (a "wall contact", counted). One that went beyond dx
  // (through a gap, or a wall thinner than the ghost layers) is a leak: removed and recorded,
  // never lost silently. The test runs with the drift, in the same pass; the removals (rare)
  // follow serially, after the particles the gates release have had the same test.
  const double leak_depth = -s.dx;
  const double put_back = s.lj_r0;
  const double probe = 0.25 * s.dx;  // the distance image is at dx/2: central differences over it
  const CellGrid& fg = im.fluid_grid;
  auto wall_contact = [&](size_t i) -> int {
    Vec3& x = fluid_.x[i];
    bool out = false;
    for (int a = 0; a < d; ++a)
      if (a != s.periodic_axis && (x[a] < im.lo[a] || x[a] > im.hi[a])) out = true;
    im.leaving[i] = out;
    if (out || (!im.deep_inside.empty() && im.deep_inside[size_t(fg.cell_of(x))])) return 0;
    const double dist = im.signed_distance(x, d);
    if (dist < leak_depth) {
      im.leaving[i] = 1;
      return 0;
    }
    if (dist >= 0.0) return 0;
    Vec3 grad = Vec3::Zero();
    for (int a = 0; a < d; ++a) {
      Vec3 e = Vec3::Zero();
      e[a] = probe;
      grad[a] = im.signed_distance(x + e, d) - im.signed_distance(x - e, d);
    }
    if (!(grad.norm() > 0) || !std::isfinite(grad.norm())) return 0;  // no direction: leave it to the wall forces
    const Vec3 normal = grad.normalized();
    x += (put_back - dist) * normal;
    const double vn = fluid_.v_half[i].dot(normal);
    if (vn < 0) fluid_.v_half[i] -= vn * normal;
    const double vn_now = fluid_.v[i].dot(normal);
    if (vn_now < 0) fluid_.v[i] -= vn_now * normal;
    return 1;
  };
  im.leaving.resize(n);
  long long contacts = 0;
#pragma omp parallel if (n > kParallelStream) reduction(+ : contacts)
  for_share(im.partition, n, [&](size_t i) {
    fluid_.v_half[i] = fluid_.v[i] + half * fluid_.a[i];
    fluid_.rho_half[i] = fluid_.rho[i] + half * fluid_.drho[i];
    fluid_.x[i] += dt * fluid_.v_half[i];
    fg.wrap_position(fluid_.x[i]);
    contacts += wall_contact(i);
  });
  dt_prev_ = dt;
  time_ += dt;
  ++steps_;
  times_.integrate += seconds_since(t0);

  // 6. Inlets advance; each layer that has moved dx past its place becomes fluid (section 2.4).
  t0 = clock::now();
  for (GateInlet& gate : gates_)
    advance_gate(gate, time_ - dt, dt, [&](const Vec3& x, const Vec3& vel) {
      fluid_.push(x, vel, s.rho0, s.rho0 * volume, next_id_++);
    });
  const size_t nl = fluid_.size();
  im.leaving.resize(nl);
  for (size_t i = n; i < nl; ++i) contacts += wall_contact(i);
  wall_contacts_ += contacts;
  for (size_t i = nl; i-- > 0;) {
    if (!im.leaving[i]) continue;
    leaks_.push_back(Leak{time_, fluid_.id[i], fluid_.x[i], fluid_.v_half[i]});
    fluid_.swap_remove(i);
  }
  times_.inlet += seconds_since(t0);
}

}  // namespace ladle
