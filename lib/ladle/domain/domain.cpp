// SPDX-License-Identifier: MIT
#include "ladle/domain/domain.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "ladle/core/error.hpp"
#include "ladle/core/hash.hpp"
#include "ladle/particles/particle_kind.hpp"
#include "ladle/physics/eos_tait.hpp"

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

Domain::Domain(const SolverSettings& s, const PointCloud& mesh) : settings(s) {
  if (!(s.sound_speed > 0)) throw std::logic_error("Domain: sound speed \"auto\" not resolved (resolve_sound_speed)");
  gates.resize(s.gates.size());
  for (size_t g = 0; g < s.gates.size(); ++g) {
    gates[g].name = s.gates[g].name;
    gates[g].schedule = s.gates[g].schedule;
    gates[g].dx = s.dx;
    gates[g].dimension = s.dimension;
  }
  fluid.with_strain = s.needs_strain();  // the strain rate is stored only where the model reads it
  fluid.with_enthalpy = s.thermal.enabled();
  if (fluid.with_enthalpy) enthalpy_curve.emplace(s.thermal, s.viscosity);
  std::vector<Vec3> blocks;  // initial fluid positions
  add_mesh_particles(mesh, blocks);
  if (fluid.with_enthalpy) mold = MoldColumns(s.thermal, walls.size());
  for (auto& g : gates) {
    if (g.front_layer.empty()) throw InputError("mesh particles", "gate '" + g.name + "'", "has no inlet particles");
    g.open_area = inlet_open_area(g.front_layer.size(), s.dx, s.dimension);
  }
  fill_blocks_hydrostatic(blocks);
  set_box();
  init_ghost_values();
  mold_ghosts = ghosts.size();
  mold_walls = walls.size();
  time = s.start_time;
  heat_step_due = time;
}

void Domain::add_mesh_particles(const PointCloud& mesh, std::vector<Vec3>& blocks) {
  const SolverSettings& s = settings;
  const std::string file = "mesh particles";
  const auto& kind = mesh.require("kind", 1, file).values;
  const auto& normal = mesh.require("normal", 3, file).values;
  const auto& detect = mesh.require("detecting_point", 3, file).values;
  const auto& measure = mesh.require("measure", 1, file).values;  // the walls' areas, for the heat loss
  const auto& gate_id = mesh.require("gate_id", 1, file).values;
  const auto& layer = mesh.require("layer", 1, file).values;
  auto vec3 = [](const std::vector<double>& v, size_t i) { return Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]); };
  auto outside_period = [&](const Vec3& x, const Vec3& n) {
    if (s.periodic_axis < 0) return false;
    if (std::abs(n[s.periodic_axis]) > 0.9) return true;  // a wall closing the periodic direction
    return x[s.periodic_axis] < s.periodic_lo || x[s.periodic_axis] >= s.periodic_hi;
  };
  lo = Vec3::Constant(1e300);
  hi = Vec3::Constant(-1e300);
  for (size_t i = 0; i < mesh.points.size(); ++i) {
    const Vec3 x = mesh.points[i];
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
    const auto k = static_cast<ParticleKind>(int(kind[i]));
    if (k != ParticleKind::Fluid && outside_period(x, vec3(normal, i))) continue;
    switch (k) {
      case ParticleKind::Fluid: blocks.push_back(x); break;
      case ParticleKind::Wall:
        walls.id.push_back(std::uint32_t(walls.x.size()));
        walls.x.push_back(x);
        if (s.thermal.enabled()) walls.area.push_back(measure[i]);
        break;
      case ParticleKind::Ghost:
        ghosts.id.push_back(std::uint32_t(ghosts.x.size()));
        ghosts.x.push_back(x);
        ghosts.detecting_point.push_back(vec3(detect, i));
        ghosts.normal.push_back(vec3(normal, i));
        break;
      case ParticleKind::Inlet: {
        const int g = int(gate_id[i]);
        if (g < 0 || g >= int(gates.size()))
          throw InputError(file, "particle " + std::to_string(i), "inlet particle of unknown gate " + std::to_string(g));
        gates[size_t(g)].normal = vec3(normal, i);
        if (int(layer[i]) == 0) gates[size_t(g)].front_layer.push_back(x);
        break;
      }
    }
  }
}

// Initial fluid at hydrostatic density: depth below the highest particle of the connected
// body along gravity (blocks are boxes, so the top row lies dx/2 under the block's top).
void Domain::fill_blocks_hydrostatic(const std::vector<Vec3>& blocks) {
  for (const Vec3& x : blocks) fluid.push(x, Vec3::Zero(), settings.rho0, settings.rho0 * particle_volume(), ids.take());
  if (enthalpy_curve) fluid.enthalpy.assign(fluid.size(), enthalpy_curve->enthalpy(settings.thermal.initial_temperature));
  fluid.shrink_to_fit();
  set_fluid_hydrostatic(fluid_top());
}

Real Domain::fluid_top() const {
  const Vec3 gdir = settings.gravity.norm() > 0 ? Vec3(settings.gravity.normalized()) : Vec3::Zero();
  double top = -1e300;
  for (const Vec3& x : fluid.x) top = std::max(top, -x.dot(gdir));
  return top;
}

void Domain::set_fluid_hydrostatic(Real top) {
  const SolverSettings& s = settings;
  const TaitEos eos(s.rho0, s.sound_speed, s.tension_limit);
  const Real volume = particle_volume();
  const Vec3 gdir = s.gravity.norm() > 0 ? Vec3(s.gravity.normalized()) : Vec3::Zero();
  for (size_t i = 0; i < fluid.size(); ++i) {
    const double depth_below = top - (-fluid.x[i].dot(gdir)) + 0.5 * s.dx;
    const double p = s.rho0 * s.gravity.norm() * depth_below;
    const double rho = eos.density(p);
    fluid.rho[i] = fluid.rho_half[i] = rho;
    fluid.m[i] = rho * volume;
    fluid.p[i] = p;
  }
}

void Domain::set_box() {
  const SolverSettings& s = settings;
  if (s.periodic_axis >= 0) {
    lo[s.periodic_axis] = s.periodic_lo;
    hi[s.periodic_axis] = s.periodic_hi;
  }
  const Real margin = 2.0 * s.h + 2.0 * s.dx;
  lo -= Vec3::Constant(margin);
  hi += Vec3::Constant(margin);
  if (s.dimension == 2) {
    lo.z() = -s.h;
    hi.z() = s.h;
  }
  if (s.periodic_axis >= 0) {
    lo[s.periodic_axis] = s.periodic_lo;
    hi[s.periodic_axis] = s.periodic_hi;
  }
}

void Domain::init_ghost_values() {
  const SolverSettings& s = settings;
  const size_t n = ghosts.size();
  const Real volume = particle_volume();
  ghosts.v.assign(n, Vec3::Zero());
  ghosts.rho.assign(n, s.rho0);
  ghosts.p.assign(n, 0.0);
  ghosts.volume = volume;
  ghosts.m.assign(n, s.rho0 * volume);
  if (s.needs_strain()) ghosts.strain.assign(n, {0, 0, 0, 0, 0, 0});
  ghosts.active.assign(n, 0);
}

void Domain::reorder_ghosts(const std::vector<std::uint32_t>& order) {
  auto reorder = [&](auto& f) {
    std::remove_reference_t<decltype(f)> t(f.size());
    for (size_t k = 0; k < order.size(); ++k) t[k] = f[order[k]];
    f.swap(t);
  };
  // Only the fixed fields: the values are uniform until the first ghost update (or are set
  // again by it before they are read).
  reorder(ghosts.x);
  reorder(ghosts.detecting_point);
  reorder(ghosts.normal);
  reorder(ghosts.id);
}

void Domain::hold_fixed_particles(const std::vector<std::uint8_t>& ghost_keep, const std::vector<std::uint8_t>& wall_keep,
                                  const GhostParticles& more_ghosts, const WallParticles& more_walls) {
  if (!whole_fingerprint_) whole_fingerprint_ = fingerprint_of_held();
  ghosts.hold(ghost_keep, more_ghosts);
  walls.hold(wall_keep, more_walls);
  init_ghost_values();
  ++fixed_revision;
}

Real Domain::particle_volume() const { return std::pow(settings.dx, settings.dimension); }

Real Domain::fluid_volume() const {
  Real v = 0;
  for (size_t i = 0; i < fluid.size(); ++i) v += fluid.m[i] / settings.rho0;
  return v;
}

size_t Domain::add_fluid(const Vec3& x, const Vec3& v) {
  const size_t i = fluid.push(x, v, settings.rho0, settings.rho0 * particle_volume(), ids.take());
  if (enthalpy_curve) fluid.enthalpy[i] = enthalpy_curve->enthalpy(settings.thermal.pour_temperature_at(time));
  return i;
}

PointCloud Domain::snapshot(bool with_inlet) const {
  PointCloud c;
  const size_t nf = fluid.size(), ni = with_inlet ? inlet.size() : 0, n = nf + ni;
  c.points.reserve(n);
  auto& vel = c.add_field("velocity", 3);
  auto& rho = c.add_field("density", 1);
  auto& p = c.add_field("pressure", 1);
  auto& m = c.add_field("mass", 1);
  auto& kind = c.add_field("kind", 1, true);
  auto& id = c.add_field("id", 1, true);
  for (auto* f : {&vel, &rho, &p, &m, &kind, &id}) f->values.reserve(n * size_t(f->components));
  const Real inlet_mass = settings.rho0 * particle_volume();
  for (size_t i = 0; i < nf; ++i) {
    c.points.push_back(fluid.x[i]);
    for (int a = 0; a < 3; ++a) vel.values.push_back(fluid.v[i][a]);
    rho.values.push_back(fluid.rho[i]);
    p.values.push_back(fluid.p[i]);
    m.values.push_back(fluid.m[i]);
    kind.values.push_back(double(ParticleKind::Fluid));
    id.values.push_back(double(fluid.id[i]));
  }
  for (size_t i = 0; i < ni; ++i) {
    c.points.push_back(inlet.x[i]);
    for (int a = 0; a < 3; ++a) vel.values.push_back(inlet.v[i][a]);
    rho.values.push_back(settings.rho0);
    p.values.push_back(0.0);
    m.values.push_back(inlet_mass);
    kind.values.push_back(double(ParticleKind::Inlet));
    id.values.push_back(-1.0 - inlet.gate[i]);
  }
  if (enthalpy_curve) {
    auto& temperature = c.add_field("temperature", 1);
    auto& solid = c.add_field("solid_fraction", 1);
    for (size_t i = 0; i < nf; ++i) {
      Real temp, fs;
      enthalpy_curve->state(fluid.enthalpy[i], temp, fs);
      temperature.values.push_back(temp);
      solid.values.push_back(fs);
    }
    const Real pour = settings.thermal.pour_temperature_at(time);
    temperature.values.insert(temperature.values.end(), ni, pour);
    solid.values.insert(solid.values.end(), ni, enthalpy_curve->solid_fraction(enthalpy_curve->enthalpy(pour)));
  }
  std::ostringstream t;
  t.precision(12);
  t << time;
  c.metadata["time"] = t.str();
  c.metadata["step"] = std::to_string(steps);
  c.metadata["dimension"] = std::to_string(settings.dimension);
  c.metadata["dx"] = std::to_string(settings.dx);
  c.metadata["h"] = std::to_string(settings.h);
  return c;
}

std::uint64_t Domain::fixed_particles_fingerprint() const {
  return whole_fingerprint_ ? *whole_fingerprint_ : fingerprint_of_held();
}

std::uint64_t Domain::fingerprint_of_held() const {
  std::uint64_t h = fnv1a64(ghosts.x.data(), ghosts.x.size() * sizeof(Vec3));
  h = fnv1a64(ghosts.detecting_point.data(), ghosts.detecting_point.size() * sizeof(Vec3), h);
  h = fnv1a64(walls.x.data(), walls.x.size() * sizeof(Vec3), h);
  for (const auto& g : gates) h = fnv1a64(g.front_layer.data(), g.front_layer.size() * sizeof(Vec3), h);
  return h;
}

void Domain::write_state(StateWriter& out) const {
  out.put(fixed_particles_fingerprint());
  out.put<std::uint8_t>(fluid.with_strain);
  const FluidParticles& f = fluid;
  for (const auto* v : {&f.x, &f.v, &f.v_half, &f.a}) out.put_vector(*v);
  for (const auto* v : {&f.rho, &f.rho_half, &f.drho, &f.p, &f.m}) out.put_vector(*v);
  out.put_vector(f.strain);
  out.put_vector(f.id);
  out.put<std::uint8_t>(f.with_enthalpy);
  if (f.with_enthalpy) {
    out.put_vector(f.enthalpy);
    out.put_vector(f.enthalpy_rate);
    out.put(heat_step_due);
    mold.write_state(out);
  }
  out.put_vector(inlet.x);
  out.put_vector(inlet.v);
  out.put_vector(inlet.gate);
  out.put_vector(inlet.layer);
  out.put<std::uint64_t>(gates.size());
  for (const auto& g : gates) {
    out.put(g.travelled);
    out.put(g.layers_converted);
    out.put(g.scheduled_volume);
  }
  out.put<std::uint64_t>(leaks.size());
  for (const auto& l : leaks) {
    out.put(l.time);
    out.put(l.id);
    out.put(l.position);
    out.put(l.velocity);
  }
  out.put(time);
  out.put(dt);
  out.put(dt_prev);
  out.put(limit);
  out.put(steps);
  out.put(ids.next());
  out.put(wall_contacts);
  out.put(max_wall_penetration);
  out.put(diagnostics);
  out.put(times);
}

void Domain::read_state(StateReader& in) {
  if (in.get<std::uint64_t>() != fixed_particles_fingerprint())
    throw StateFileError("its ghosts, walls or gates differ from this mesh (was the mold meshed again?)");
  if (in.get<std::uint8_t>() != std::uint8_t(fluid.with_strain))
    throw StateFileError("it was written with another viscosity model");
  FluidParticles& f = fluid;
  for (auto* v : {&f.x, &f.v, &f.v_half, &f.a}) in.get_vector(*v);
  for (auto* v : {&f.rho, &f.rho_half, &f.drho, &f.p, &f.m}) in.get_vector(*v);
  in.get_vector(f.strain);
  in.get_vector(f.id);
  if (in.get<std::uint8_t>() != std::uint8_t(f.with_enthalpy))
    throw StateFileError(f.with_enthalpy ? "it was written without the energy equation" : "it was written with the energy equation");
  if (f.with_enthalpy) {
    in.get_vector(f.enthalpy);
    in.get_vector(f.enthalpy_rate);
    heat_step_due = in.get<Real>();
    mold.read_state(in);
  }
  const size_t n = f.x.size();
  if (f.with_enthalpy && (f.enthalpy.size() != n || f.enthalpy_rate.size() != n))
    throw StateFileError("fluid enthalpy arrays of the wrong length");
  for (size_t size : {f.v.size(), f.v_half.size(), f.a.size(), f.rho.size(), f.rho_half.size(), f.drho.size(),
                      f.p.size(), f.m.size(), f.id.size()})
    if (size != n) throw StateFileError("fluid arrays of unequal length");
  if (f.with_strain && f.strain.size() != n) throw StateFileError("fluid strain array of the wrong length");
  in.get_vector(inlet.x);
  in.get_vector(inlet.v);
  in.get_vector(inlet.gate);
  in.get_vector(inlet.layer);
  if (in.get<std::uint64_t>() != gates.size()) throw StateFileError("gate count differs from this case");
  for (auto& g : gates) {
    g.travelled = in.get<Real>();
    g.layers_converted = in.get<std::int64_t>();
    g.scheduled_volume = in.get<Real>();
  }
  leaks.resize(in.get<std::uint64_t>());
  for (auto& l : leaks) {
    l.time = in.get<Real>();
    l.id = in.get<std::int64_t>();
    l.position = in.get<Vec3>();
    l.velocity = in.get<Vec3>();
  }
  time = in.get<Real>();
  dt = in.get<Real>();
  dt_prev = in.get<Real>();
  limit = in.get<TimeStepLimit>();
  steps = in.get<std::int64_t>();
  ids.set_next(in.get<std::int64_t>());
  wall_contacts = in.get<std::int64_t>();
  max_wall_penetration = in.get<Real>();
  diagnostics = in.get<StepDiagnostics>();
  times = in.get<PhaseTimes>();
}

size_t Domain::memory_bytes() const {
  auto c = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  size_t b = fluid.memory_bytes();
  b += c(ghosts.x) + c(ghosts.detecting_point) + c(ghosts.normal) + c(ghosts.v) + c(ghosts.rho) + c(ghosts.p) +
       c(ghosts.m) + c(ghosts.strain) + c(ghosts.active) + c(ghosts.id);
  b += c(walls.x) + c(walls.area) + c(walls.id);
  b += c(inlet.x) + c(inlet.v) + c(inlet.gate) + c(inlet.layer);
  return b;
}

}  // namespace ladle
