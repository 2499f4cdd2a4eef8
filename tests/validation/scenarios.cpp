// SPDX-License-Identifier: MIT
#include "scenarios.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "ladle/geometry/mesher.hpp"
#include "ladle/integrate/simulation.hpp"
#include "ladle/kernels/cubic_spline.hpp"
#include "ladle/kernels/wendland_c2.hpp"
#include "ladle/thermal/enthalpy_curve.hpp"
#include "support/box_case.hpp"

namespace ladle::validation {

std::optional<PairPrecision> pair_precision_from_environment() {
  const char* value = std::getenv("LADLE_PAIR_PRECISION");
  if (!value) return std::nullopt;
  const std::string choice(value);
  if (choice != "mixed" && choice != "double")
    throw std::invalid_argument("LADLE_PAIR_PRECISION = '" + choice + "': expected mixed or double");
  return choice == "mixed" ? PairPrecision::Mixed : PairPrecision::Double;
}

namespace {

constexpr double kG = 9.81;

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

SolverSettings base_settings(int dim, double dx, double rho0, double c, double mu, const Vec3& g, WallCondition wall) {
  SolverSettings s;
  s.dimension = dim;
  s.dx = dx;
  s.h = 1.3 * dx;
  s.rho0 = rho0;
  s.sound_speed = c;
  s.viscosity = mu;
  s.gravity = g;
  s.wall = wall;
  s.lj_r0 = 0.25 * dx;
  s.end_time = 1e9;
  if (const auto precision = pair_precision_from_environment()) s.pair_precision = *precision;
  return s;
}

/// The tanks of the experiments are open at the top: a vent over the whole lid lets the air
/// above the water stay at the atmosphere's pressure (air/air_model.hpp).
void open_top(SolverSettings& s, const test::BoxCase& box) {
  const Vec3 margin = Vec3::Constant(box.dx);
  Box lid{box.lo - margin, box.hi + margin};
  lid.min.y() = box.hi.y() - 0.5 * box.dx;
  if (box.dimension == 2) lid.min.z() = -1.0, lid.max.z() = 1.0;
  s.air.vents = {lid};
}

/// Linear interpolation of a curve (x increasing) at x.
double interpolate(const Curve& c, double x) {
  if (c.x.empty()) return 0;
  if (x <= c.x.front()) return c.y.front();
  if (x >= c.x.back()) return c.y.back();
  auto it = std::upper_bound(c.x.begin(), c.x.end(), x);
  size_t k = size_t(it - c.x.begin());
  double t = (x - c.x[k - 1]) / (c.x[k] - c.x[k - 1]);
  return c.y[k - 1] + t * (c.y[k] - c.y[k - 1]);
}

/// The fluid's colour function sum m/rho W at q (brute force: the validation tanks are small),
/// the wet/dry rule of ladle-post: 1 inside the fluid, 1/2 on a free surface.
template <class Kernel>
double colour_at(const FluidParticles& f, const Kernel& kernel, const Vec3& q) {
  double colour = 0;
  for (size_t i = 0; i < f.size(); ++i) {
    const double r = (f.x[i] - q).norm();
    if (r < kernel.support()) colour += f.m[i] / f.rho[i] * kernel.w(r);
  }
  return colour;
}

}  // namespace

std::vector<std::vector<double>> read_refdata_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read reference data " + path);
  std::vector<std::vector<double>> rows;
  std::string line;
  bool header_seen = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {
      header_seen = true;
      continue;
    }
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

void run(StillWater& w) {
  const double t0 = now_s();
  test::BoxCase box;
  box.dimension = w.dimension;
  box.dx = w.dx;
  const double width = 0.1, thick = 0.04;
  box.hi = Vec3(width, w.depth * 1.2, w.dimension == 3 ? thick : 0.0);
  box.fluid_hi = Vec3(width, w.depth, w.dimension == 3 ? thick : 0.0);
  SolverSettings s = base_settings(w.dimension, w.dx, 1000.0, 10 * std::sqrt(kG * w.depth), 1e-3,
                                   Vec3(0, -kG, 0), w.wall);
  s.alpha = 0.05;
  s.initial_packing = w.packing;
  s.shifting = w.shifting;
  s.kernel = w.kernel;
  s.h = w.h_ratio * w.dx;
  if (std::getenv("LADLE_DELTA")) s.density_diffusion = std::atof(std::getenv("LADLE_DELTA"));
  box.support = 2 * s.h;
  open_top(s, box);
  PointCloud mesh = test::make_box_particles(box);
  ImageGrid cavity = test::make_box_cavity(box);
  Simulation sim(s, mesh, &cavity);
  w.relaxed = sim.relaxed_start();
  // Settle for 70 % of the time, then average p per depth bin over the rest: the acoustic
  // waves of a weakly compressible start ring on for a while. The free surface is measured
  // over the same window (colour 1/2 on verticals across the middle of the tank), because
  // the particles of a settled tank leave the initial square lattice for another packing and
  // the surface ends a few hundredths of dx off the fill height.
  // The surface is the colour's 1/2 with the run's own kernel.
  const CubicSpline cubic(s.h, w.dimension);
  const WendlandC2 wendland(s.h, w.dimension);
  auto colour = [&](const FluidParticles& f, const Vec3& q) {
    return w.kernel == KernelChoice::WendlandC2 ? colour_at(f, wendland, q) : colour_at(f, cubic, q);
  };
  const double support = 2.0 * s.h;
  struct Bin {
    double p = 0, z = 0;
    long n = 0;
  };
  std::map<long, Bin> bins;
  double surface_sum = 0, window_max_speed = 0;
  long surface_samples = 0;
  while (sim.time() < w.t_end) {
    sim.step();
    if (sim.time() > 0.7 * w.t_end && sim.step_count() % 20 == 0) {
      const auto& f = sim.fluid();
      for (size_t i = 0; i < f.size(); ++i) {
        Bin& b = bins[std::lround(f.x[i].y() / w.dx - 0.5)];
        b.p += f.p[i];
        b.z += f.x[i].y();
        b.n += 1;
        window_max_speed = std::max(window_max_speed, f.v[i].norm());
      }
      for (double fx : {0.3, 0.4, 0.5, 0.6, 0.7}) {
        const Vec3 base(fx * width, 0, w.dimension == 3 ? 0.5 * thick : 0.0);
        const double dz = 0.05 * w.dx;
        double z = w.depth + support, above = colour(f, base + Vec3(0, z, 0));
        while (z > 0) {
          const double c = colour(f, base + Vec3(0, z - dz, 0));
          if (c >= 0.5) {
            surface_sum += z - dz + dz * (c - 0.5) / (c - above);
            ++surface_samples;
            break;
          }
          above = c;
          z -= dz;
        }
      }
    }
  }
  w.settled_surface = surface_samples ? surface_sum / double(surface_samples) : w.depth;
  w.worst_pressure_error = w.worst_pressure_error_fill_height = 0;
  for (auto& [index, b] : bins) {
    const double p = b.p / double(b.n), z = b.z / double(b.n);
    const double exact = s.rho0 * kG * (w.settled_surface - z), exact_fill = s.rho0 * kG * (w.depth - z);
    w.pressure_profile.x.push_back(z);
    w.pressure_profile.y.push_back(p);
    w.exact_profile.x.push_back(z);
    w.exact_profile.y.push_back(exact);
    const double bin_centre = (double(index) + 0.5) * w.dx;
    if (bin_centre <= w.settled_surface - 3 * w.dx)
      w.worst_pressure_error = std::max(w.worst_pressure_error, std::abs(p - exact) / exact);
    if (bin_centre <= w.depth - 3 * w.dx)
      w.worst_pressure_error_fill_height = std::max(w.worst_pressure_error_fill_height, std::abs(p - exact_fill) / exact_fill);
  }
  w.max_speed_ratio = sim.diagnostics().max_speed / std::sqrt(kG * w.depth);
  w.window_max_speed_ratio = window_max_speed / std::sqrt(kG * w.depth);
  w.leaks = sim.leaks().size();
  w.steps = sim.step_count();
  w.wall_seconds = now_s() - t0;
}

namespace {
/// Least-squares slope of y against x over the points with lo <= x <= hi.
double slope_over(const std::vector<std::pair<double, double>>& points, double lo, double hi) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (auto [x, y] : points) {
    if (x < lo || x > hi) continue;
    n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double det = n * sxx - sx * sx;
  return det > 0 ? (n * sxy - sx * sy) / det : 0.0;
}
}  // namespace

FrontAlignment align_at_event(const Curve& front, const std::vector<std::pair<double, double>>& experiment,
                              double t_end) {
  const double kEventZ = 1.2, kSlopeFrom = 1.5, kSlopeTo = 3.0;
  FrontAlignment a;
  std::vector<std::pair<double, double>> ref = experiment;
  std::sort(ref.begin(), ref.end());
  const auto event = std::find_if(ref.begin(), ref.end(), [&](const auto& p) { return p.second > kEventZ; });
  if (event == ref.end()) return a;
  a.event_T = event->first;
  a.event_z = event->second;
  // The simulated T at which the front first reaches event_z, between two samples.
  for (size_t k = 1; k < front.x.size() && !a.reached; ++k) {
    if (front.y[k] < a.event_z) continue;
    const double f = (a.event_z - front.y[k - 1]) / (front.y[k] - front.y[k - 1]);
    a.shift = a.event_T - (front.x[k - 1] + f * (front.x[k] - front.x[k - 1]));
    a.reached = true;
  }
  if (!a.reached) return a;
  double sum = 0;
  int n = 0;
  for (auto it = event + 1; it != ref.end() && it->first <= t_end; ++it) {
    const double e = (interpolate(front, it->first - a.shift) - it->second) / it->second;
    sum += e * e;
    ++n;
  }
  a.rms = n ? std::sqrt(sum / n) : 0.0;
  std::vector<std::pair<double, double>> shifted;
  for (size_t k = 0; k < front.x.size(); ++k) shifted.emplace_back(front.x[k] + a.shift, front.y[k]);
  a.slope = slope_over(shifted, kSlopeFrom, kSlopeTo);
  a.slope_experiment = slope_over(ref, kSlopeFrom, kSlopeTo);
  return a;
}

void run(DamBreak& d) {
  const double t0 = now_s();
  test::BoxCase box;
  box.dimension = d.dimension;
  box.dx = d.dx;
  const double depth = d.dimension == 3 ? d.a : 0.0;  // 3D: a square column a x a, height 2a
  box.hi = Vec3(6.0 * d.a, 2.5 * d.a, depth);
  box.fluid_hi = Vec3(d.a, 2.0 * d.a, depth);
  const double vmax = std::sqrt(2 * kG * 2 * d.a);
  SolverSettings s = base_settings(d.dimension, d.dx, 1000.0, 10 * vmax * 1.5, 1e-3, Vec3(0, -kG, 0), d.wall);
  s.alpha = 0.02;
  s.shifting = d.shifting;
  box.support = 2 * s.h;
  open_top(s, box);
  PointCloud mesh = test::make_box_particles(box);
  ImageGrid cavity = test::make_box_cavity(box);
  Simulation sim(s, mesh, &cavity);
  CubicSpline kernel(s.h, d.dimension);
  const double scale = std::sqrt(2 * kG / d.a);
  const double t_end = d.t_star_end / scale;
  double next = 0.0;
  while (sim.time() < t_end) {
    if (sim.time() >= next - 1e-12) {
      // The front is the furthest point along the floor (at height dx, mid-depth in 3D) where
      // the fluid's colour function sum m/rho W reaches 1/2, the wet/dry rule of ladle-post:
      // single spray particles ahead of the surge do not count. At t = 0 it is x = a.
      const auto& f = sim.fluid();
      double front = 0;
      for (size_t i = 0; i < f.size(); ++i) front = std::max(front, f.x[i].x());
      const double ds = 0.25 * d.dx;
      const Vec3 probe_base(0, d.dx, d.dimension == 3 ? 0.5 * depth : 0.0);
      double wet_front = 0.0;
      for (double xs = front + 2 * s.h; xs > 0; xs -= ds) {
        const Vec3 q = probe_base + Vec3(xs, 0, 0);
        if (colour_at(f, kernel, q) >= 0.5) {
          wet_front = xs;
          break;
        }
      }
      d.front.x.push_back(sim.time() * scale);
      d.front.y.push_back(wet_front / d.a);
      next += 0.02 / scale;
    }
    sim.step(next - sim.time());
  }
  auto rms = [&](const std::vector<std::pair<double, double>>& ref) {
    double sum = 0;
    int n = 0;
    for (auto [T, z] : ref) {
      if (T > d.t_star_end || T <= 0) continue;
      const double e = (interpolate(d.front, T) - z) / z;
      sum += e * e;
      ++n;
    }
    return n ? std::sqrt(sum / n) : 0.0;
  };
  std::vector<std::pair<double, double>> pysph, lethe;
  for (auto& r : read_refdata_csv(d.refdata + "/dambreak/martin_moyce_1952_surge_front_pysph.csv"))
    if (std::abs(r[1] - 0.05715) < 1e-6) pysph.emplace_back(r[2], r[3]);
  for (auto& r : read_refdata_csv(d.refdata + "/dambreak/martin_moyce_1952_surge_front_lethe.csv"))
    lethe.emplace_back(r[0], r[1]);
  d.rms_pysph = rms(pysph);
  d.rms_lethe = rms(lethe);
  d.aligned_pysph = align_at_event(d.front, pysph, d.t_star_end);
  d.aligned_lethe = align_at_event(d.front, lethe, d.t_star_end);
  d.leaks = sim.leaks().size();
  d.steps = sim.step_count();
  d.wall_seconds = now_s() - t0;
}

double poiseuille_series(double y, double t, double L, double nu, double F) {
  double u = F * y * (L - y) / (2 * nu);
  for (int n = 1; n < 200; n += 2) {
    const double k = n * std::numbers::pi / L;
    u -= 4 * F * L * L / (nu * std::pow(std::numbers::pi, 3) * n * n * n) * std::sin(k * y) * std::exp(-k * k * nu * t);
  }
  return u;
}

void run(Poiseuille& p) {
  const double t0 = now_s();
  test::BoxCase box;
  box.dimension = 2;
  box.dx = p.dx;
  const double length = 10 * p.dx;
  box.hi = Vec3(length, p.width, 0);
  box.fluid_hi = box.hi;
  box.periodic_axis = 0;
  const double umax = p.force * p.width * p.width / (8 * p.nu);
  SolverSettings s = base_settings(2, p.dx, 1000.0, std::max(10 * umax, 1e-3), p.nu * 1000.0,
                                   Vec3(p.force, 0, 0), WallCondition::NoSlip);
  s.alpha = 0.0;
  s.viscosity_model = p.model;
  s.periodic_axis = 0;
  s.periodic_lo = 0;
  s.periodic_hi = length;
  box.support = 2 * s.h;
  PointCloud mesh = test::make_box_particles(box);
  ImageGrid cavity = test::make_box_cavity(box);
  Simulation sim(s, mesh, &cavity);
  const int rows = int(std::lround(p.width / p.dx));
  auto profile_error = [&](double t, Curve* out, Curve* exact) {
    std::vector<double> sum(size_t(rows), 0.0);
    std::vector<int> count(size_t(rows), 0);
    const auto& f = sim.fluid();
    for (size_t i = 0; i < f.size(); ++i) {
      int r = std::clamp(int(std::floor(f.x[i].y() / p.dx)), 0, rows - 1);
      sum[size_t(r)] += f.v[i].x();
      count[size_t(r)] += 1;
    }
    double num = 0, den = 0;
    for (int r = 0; r < rows; ++r) {
      const double y = (r + 0.5) * p.dx;
      const double u = count[size_t(r)] ? sum[size_t(r)] / count[size_t(r)] : 0.0;
      const double ue = poiseuille_series(y, t, p.width, p.nu, p.force);
      num += (u - ue) * (u - ue);
      den += ue * ue;
      if (out) {
        out->x.push_back(y);
        out->y.push_back(u);
        exact->x.push_back(y);
        exact->y.push_back(ue);
      }
    }
    return std::sqrt(num / den);
  };
  const double tau = p.width * p.width / p.nu;
  p.startup_times = {0.01 * tau, 0.02 * tau, 0.05 * tau, 0.1 * tau};
  size_t next = 0;
  while (sim.time() < p.t_end) {
    double target = next < p.startup_times.size() ? p.startup_times[next] : p.t_end;
    sim.step(target - sim.time());
    if (next < p.startup_times.size() && sim.time() >= p.startup_times[next] - 1e-12) {
      p.startup_worst_l2 = std::max(p.startup_worst_l2, profile_error(sim.time(), nullptr, nullptr));
      ++next;
    }
  }
  p.l2_error = profile_error(sim.time(), &p.profile, &p.exact);
  p.leaks = sim.leaks().size();
  p.steps = sim.step_count();
  p.wall_seconds = now_s() - t0;
}

void run(Lobovsky& l) {
  const double t0 = now_s();
  test::BoxCase box;
  box.dimension = 2;
  box.dx = l.dx;
  box.hi = Vec3(1.61, 0.6, 0);
  box.fluid_hi = Vec3(0.6, l.H, 0);
  const double rho0 = 997.0;
  SolverSettings s = base_settings(2, l.dx, rho0, 10 * 2 * std::sqrt(kG * l.H), 1e-3, Vec3(0, -kG, 0), l.wall);
  s.alpha = 0.02;
  box.support = 2 * s.h;
  open_top(s, box);
  PointCloud mesh = test::make_box_particles(box);
  ImageGrid cavity = test::make_box_cavity(box);
  Simulation sim(s, mesh, &cavity);
  const double scale = std::sqrt(kG / l.H);
  const double t_end = l.t_star_end / scale;
  // Sensors 1-3 at 3, 15 and 30 mm above the floor on the right wall. Each reads the fluid's
  // Shepard pressure h inside the wall at 9 points across its face, averaged (the transducer
  // integrates over its face); sensor 2's centre point alone is kept for comparison.
  const std::array<double, 3> heights = {0.003, 0.015, 0.030};
  constexpr int kFacePoints = 9;
  CubicSpline kernel(s.h, 2);
  std::vector<size_t> near;  // the fluid within reach of the sensors, gathered once per sample
  auto gather_near = [&] {
    near.clear();
    const auto& f = sim.fluid();
    for (size_t i = 0; i < f.size(); ++i)
      if (f.x[i].x() > 1.61 - 3 * s.h && f.x[i].y() < heights.back() + l.sensor_diameter + 2 * s.h) near.push_back(i);
  };
  auto shepard_pressure = [&](const Vec3& q, double& weight) {
    double wsum = 0, psum = 0;
    const auto& f = sim.fluid();
    for (size_t i : near) {
      const double r = (f.x[i] - q).norm();
      if (r >= 2 * s.h) continue;
      const double w = f.m[i] / f.rho[i] * kernel.w(r);
      wsum += w;
      psum += w * f.p[i];
    }
    weight = wsum;
    return wsum > 0.05 ? psum / wsum : 0.0;
  };
  Curve centre;
  std::array<Curve*, 3> curves = {&l.sensor1, &l.pressure, &l.sensor3};
  double next = 0;
  const double interval = 0.002 / scale * 0.5;
  const double p_scale = rho0 * kG * l.H;
  while (sim.time() < t_end) {
    sim.step(next - sim.time() > 0 ? next - sim.time() : 1e300);
    if (sim.time() >= next - 1e-12) {
      const double t_star = sim.time() * scale;
      gather_near();
      for (size_t k = 0; k < heights.size(); ++k) {
        double sum = 0, weight = 0;
        for (int q = 0; q < kFacePoints; ++q) {
          const double y = heights[k] + l.sensor_diameter * (double(q) / (kFacePoints - 1) - 0.5);
          sum += shepard_pressure(Vec3(1.61 - s.h, y, 0), weight);
        }
        curves[k]->x.push_back(t_star);
        curves[k]->y.push_back(sum / kFacePoints / p_scale);
      }
      double weight = 0;
      centre.x.push_back(t_star);
      centre.y.push_back(shepard_pressure(Vec3(1.61 - s.h, heights[1], 0), weight) / p_scale);
      next += interval;
    }
  }
  // First impact: the largest value within 0.4 of the first rise above 0.3.
  auto first_peak = [](const std::vector<double>& t, const std::vector<double>& p, double& tp, double& pp) {
    size_t start = 0;
    while (start < p.size() && p[start] < 0.3) ++start;
    tp = 0;
    pp = 0;
    for (size_t k = start; k < p.size() && t[k] < (start < t.size() ? t[start] : 0) + 0.4; ++k)
      if (p[k] > pp) {
        pp = p[k];
        tp = t[k];
      }
  };
  first_peak(l.pressure.x, l.pressure.y, l.peak_time, l.peak_pressure);
  double t_dummy;
  first_peak(l.sensor1.x, l.sensor1.y, t_dummy, l.peak1);
  first_peak(l.sensor3.x, l.sensor3.y, t_dummy, l.peak3);
  first_peak(centre.x, centre.y, t_dummy, l.point_peak);
  std::vector<double> rt, rmed, rlo, rhi;
  for (auto& r : read_refdata_csv(l.refdata + "/dambreak/lobovsky_2014_H300_sensor2_pressure_percentiles.csv")) {
    rt.push_back(r[0]);
    rlo.push_back(r[1]);
    rmed.push_back(r[2]);
    rhi.push_back(r[3]);
  }
  first_peak(rt, rmed, l.ref_peak_time, l.ref_peak_median);
  // The band at the median's peak: the 2.5 % and 97.5 % peaks within the same window.
  first_peak(rt, rlo, t_dummy, l.ref_band_low);
  first_peak(rt, rhi, t_dummy, l.ref_band_high);
  l.leaks = sim.leaks().size();
  l.steps = sim.step_count();
  l.wall_seconds = now_s() - t0;
}

void run(Fluidity& r) {
  const double t0 = now_s();
  CaseConfig c = read_case(r.case_file);
  c.dx *= r.dx_scale;
  r.dx = c.dx;
  ThermalSettings& t = c.thermal;
  t.pour_temperature = t.initial_temperature = t.liquidus + r.superheat;
  MeshResult mesh = build_mesh(c);
  SolverSettings settings = SolverSettings::from_case(c);
  if (r.heat_interval >= 0) settings.thermal.heat_interval = r.heat_interval;
  // The precision gate covers the pours too (they read their case file, not base_settings).
  if (const auto precision = pair_precision_from_environment()) settings.pair_precision = *precision;
  Simulation sim(settings, mesh.particles, &mesh.cavity);
  const EnthalpyCurve& curve = *sim.domain().enthalpy_curve;
  const double half_thickness = 0.004;  // m: data/molds/fluidity_channel.stl, y [0, 8] mm
  r.flemings_time = half_thickness * c.density * (t.coherency * t.latent_heat + t.specific_heat * r.superheat) /
                    (t.heat_transfer_coefficient * (t.liquidus - t.mold_temperature));
  r.bound_time = r.flemings_time * (t.liquidus - t.mold_temperature) / (t.pour_temperature - t.mold_temperature);
  const double sample = 0.01, still_for = 0.15;
  const size_t window = size_t(still_for / sample + 0.5);
  std::vector<double>& front = r.front.y;
  while (sim.time() < c.end_time - 1e-12) {
    const double next = sample * double(front.size() + 1);
    while (sim.time() < next - 1e-12) sim.step(next - sim.time());
    double x_max = 0;
    for (const Vec3& x : sim.fluid().x) x_max = std::max(x_max, double(x.x()));
    r.front.x.push_back(sim.time());
    front.push_back(x_max);
    if (front.size() % 10 == 0)
      std::fprintf(stderr, "  fluidity %.0f K: t %.2f s, front %.1f mm\n", r.superheat, sim.time(), x_max * 1e3);
    if (front.size() > window && front.back() - front[front.size() - 1 - window] < 0.5 * c.dx && front.back() > 0.05) {
      r.stopped = true;
      break;
    }
  }
  r.length = front.back() + 0.5 * c.dx;
  for (size_t k = 0; k < front.size(); ++k)
    if (front[k] >= front.back() - c.dx) {
      r.stop_time = r.front.x[k];
      break;
    }
  size_t in_channel = 0, held = 0;
  const FluidParticles& f = sim.fluid();
  for (size_t i = 0; i < f.size(); ++i) {
    if (f.x[i].x() <= 0) continue;
    ++in_channel;
    held += curve.held(curve.solid_fraction(f.enthalpy[i])) ? 1 : 0;
  }
  r.held_share = double(held) / double(std::max<size_t>(in_channel, 1));
  r.steps = sim.step_count();
  r.wall_seconds = now_s() - t0;
}

}  // namespace ladle::validation
