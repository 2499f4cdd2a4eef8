// SPDX-License-Identifier: MIT
// The air model (air/air_model.hpp) against Boyle's law and p A:
//  - a flat water surface under a bubble at +10 kPa: the push on the water sums to p A
//    (Eq. (A3)), away from the bubble; a bubble at p_atm pushes nothing; one below pulls;
//  - a closed box filled from below through a gate, no vent, kappa = 1.4 and 1, up to a gauge of
//    20 kPa: the air keeps its mass, its volume stays within 2 % of ladle-post's dry volume of
//    the cavity (an independent measure), and p = p_atm (V0 / V)^kappa;
//  - air in a closed tank of still water stays near p_atm (below the water's head) and whole.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "ladle/geometry/mesher.hpp"
#include "ladle/integrate/simulation.hpp"
#include "support/box_case.hpp"

using namespace ladle;
namespace fs = std::filesystem;

namespace {

SolverSettings tank_settings(double dx, double c) {
  SolverSettings s;
  s.dimension = 2;
  s.dx = dx;
  s.h = 1.3 * dx;
  s.lj_r0 = 0.25 * dx;
  s.sound_speed = c;
  return s;
}

/// Sets bubble `b`'s air so that it is at `pressure` (Pa, absolute) at its current volume.
void set_pressure(AirModel& air, size_t b, double pressure) {
  Bubble& bub = air.tracker().bubbles()[b];
  const double p_atm = air.settings().atmospheric_pressure;
  bub.air_mass = air.tracker().atmospheric_density() * bub.volume * std::pow(pressure / p_atm, 1.0 / air.settings().kappa);
}

/// The bubble's push on the fluid, sum_i m_i a_i of Eq. (A3) alone.
Vec3 push_on_fluid(Simulation& sim) {
  FluidParticles& f = sim.fluid();
  std::vector<Vec3> a(f.size(), Vec3::Zero());
  sim.air()->push_fluid(f.x.data(), f.m.data(), f.rho.data(), a.data(), f.size());
  Vec3 total = Vec3::Zero();
  for (size_t i = 0; i < f.size(); ++i) total += f.m[i] * a[i];
  return total;
}

/// A 2D box 0.1 m wide, water in its lower half, no gravity, dx = 2 mm, c0 = 40 m/s.
struct FlatSurface {
  static constexpr double dx = 0.002, width = 0.1;
  SolverSettings s = weightless(tank_settings(dx, 40));
  test::BoxCase box = supported(test::tank_2d(dx, Vec3(width, 0.1, 0), Vec3(0, 0, 0), Vec3(width, 0.05, 0)), s);
  PointCloud mesh = test::make_box_particles(box);
  ImageGrid cavity = test::make_box_cavity(box);
  Simulation sim{s, mesh, &cavity};

  static SolverSettings weightless(SolverSettings s) {
    s.gravity = Vec3::Zero();
    return s;
  }
  static test::BoxCase supported(test::BoxCase b, const SolverSettings& s) {
    b.support = 2 * s.h;
    return b;
  }
};

}  // namespace

TEST(AirModel, PushOnAFlatSurfaceIsPressureTimesArea) {
  FlatSurface flat;
  const double width = FlatSurface::width;
  Simulation& sim = flat.sim;
  sim.step();  // detects the air above the water: one bubble, closed at p_atm
  ASSERT_NE(sim.air(), nullptr);
  ASSERT_EQ(sim.air()->bubbles().size(), 1u);
  const double p_atm = sim.air()->settings().atmospheric_pressure;
  EXPECT_NEAR(sim.air()->bubbles()[0].pressure, p_atm, 1.0);
  // The grid of cavity.vti is not aligned with the box here: its air is 0.1 x (0.05 - 0.0004) m2.
  EXPECT_NEAR(sim.air()->bubbles()[0].volume, width * 0.05, 0.02 * width * 0.05);

  set_pressure(*sim.air(), 0, p_atm);
  EXPECT_LT(push_on_fluid(sim).norm(), 1e-9) << "a bubble at p_atm pushes nothing";
  const double gauge = 1e4;
  set_pressure(*sim.air(), 0, p_atm + gauge);
  const Vec3 push = push_on_fluid(sim);
  EXPECT_NEAR(sim.air()->bubbles()[0].pressure, p_atm + gauge, 1e-6 * gauge);
  std::printf("push %.6g N/m against p A = %.6g N/m (%+.3f %%), sideways %.3g\n", -push.y(), gauge * width,
              100 * (-push.y() / (gauge * width) - 1), push.x());
  EXPECT_LT(push.y(), 0) << "a compressed bubble pushes the water away (down)";
  EXPECT_NEAR(-push.y(), gauge * width, 0.02 * gauge * width);
  // Sideways: the cavity grid of make_box_cavity is not centred on the box (0.6 mm off).
  EXPECT_LT(std::abs(push.x()), 1e-2 * gauge * width);
  // The water's acceleration: p A / m (per unit depth).
  double mass = 0;
  for (double m : sim.fluid().m) mass += m;
  EXPECT_NEAR(-push.y() / mass, gauge * width / mass, 0.02 * gauge * width / mass);
  set_pressure(*sim.air(), 0, p_atm - gauge);
  EXPECT_GT(push_on_fluid(sim).y(), 0) << "a bubble below p_atm pulls the water in";
}

TEST(AirModel, APullIsBoundedByTheLiquidsTensionFloor) {
  // Eq. (A6): a bubble below p_atm pulls the water in at its gauge pressure, but never harder
  // than the Tait floor lets the water itself pull (tension_limit x rho0 c0^2/7, 22.9 kPa here).
  FlatSurface flat;
  const double width = FlatSurface::width;
  const SolverSettings& s = flat.s;
  Simulation& sim = flat.sim;
  sim.step();
  ASSERT_EQ(sim.air()->bubbles().size(), 1u);
  const double p_atm = sim.air()->settings().atmospheric_pressure;
  const double floor = s.tension_limit * s.rho0 * s.sound_speed * s.sound_speed / 7.0;
  set_pressure(*sim.air(), 0, p_atm - 1e4);  // inside the floor: the whole gauge pressure
  const double inside = push_on_fluid(sim).y();
  EXPECT_NEAR(inside, 1e4 * width, 0.02 * 1e4 * width);
  set_pressure(*sim.air(), 0, p_atm - 6e4);  // past it: the floor's
  const double past = push_on_fluid(sim).y();
  std::printf("pull at -60 kPa gauge %.6g N/m against the floor's %.6g N/m (%+.3f %%)\n", past, floor * width,
              100 * (past / (floor * width) - 1));
  EXPECT_NEAR(past, floor * width, 0.02 * floor * width);
  EXPECT_NEAR(sim.air()->bubbles()[0].pressure, p_atm - 6e4, 1e-6 * p_atm) << "the air's own state is kept";
}

TEST(AirModel, PushOnAFlatSurfaceIsPressureTimesAreaIn3D) {
  test::BoxCase box;
  box.dimension = 3;
  box.dx = 0.005;
  box.hi = Vec3(0.1, 0.1, 0.04);
  box.fluid_hi = Vec3(0.1, 0.05, 0.04);
  SolverSettings s = tank_settings(box.dx, 40);
  s.dimension = 3;
  s.gravity = Vec3::Zero();
  box.support = 2 * s.h;
  const PointCloud mesh = test::make_box_particles(box);
  const ImageGrid cavity = test::make_box_cavity(box);
  Simulation sim(s, mesh, &cavity);
  sim.step();
  ASSERT_EQ(sim.air()->bubbles().size(), 1u);
  const double p_atm = sim.air()->settings().atmospheric_pressure, gauge = 1e4, area = 0.1 * 0.04;
  set_pressure(*sim.air(), 0, p_atm + gauge);
  const Vec3 push = push_on_fluid(sim);
  std::printf("3D: push %.6g N against p A = %.6g N (%+.3f %%)\n", -push.y(), gauge * area,
              100 * (-push.y() / (gauge * area) - 1));
  EXPECT_NEAR(-push.y(), gauge * area, 0.02 * gauge * area);
}

TEST(AirModel, AirAboveStillWaterInAClosedTankStaysAtAtmosphericPressure) {
  const double dx = 0.004;
  auto box = test::tank_2d(dx, Vec3(0.1, 0.12, 0), Vec3(0, 0, 0), Vec3(0.1, 0.1, 0));
  SolverSettings s = tank_settings(dx, 10);
  s.alpha = 0.05;
  box.support = 2 * s.h;
  const PointCloud mesh = test::make_box_particles(box);
  const ImageGrid cavity = test::make_box_cavity(box);
  Simulation sim(s, mesh, &cavity);
  double worst = 0;
  while (sim.time() < 1.0) {
    sim.step();
    ASSERT_EQ(sim.air()->bubbles().size(), 1u) << "at t = " << sim.time();
    worst = std::max(worst, std::abs(sim.air()->bubbles()[0].pressure - 101325.0));
  }
  // The tank settles from its lattice start; the volume of the thin air layer (5 dx) reads
  // within 0.4 %, which is 0.6 kPa here: less than the water's own hydrostatic head.
  std::printf("largest gauge pressure %.1f Pa (rho g H = %.1f Pa)\n", worst, 1000 * 9.81 * 0.1);
  EXPECT_LT(worst, 1000 * 9.81 * 0.1);
}

namespace {

fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("ladle_test_air_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// A closed box [0, w] x [0, h] x [0, t] mm as ASCII STL, normals outward.
void write_box_stl(const fs::path& file, double w, double h, double t) {
  std::ofstream o(file);
  o << "solid box\n";
  const double v[8][3] = {{0, 0, 0}, {w, 0, 0}, {w, h, 0}, {0, h, 0}, {0, 0, t}, {w, 0, t}, {w, h, t}, {0, h, t}};
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  for (const auto& f : faces)
    for (int tri = 0; tri < 2; ++tri) {
      const int a = f[0], b = f[1 + tri], c = f[2 + tri];
      o << "facet normal 0 0 0\nouter loop\n";
      for (int k : {a, b, c}) o << "vertex " << v[k][0] << " " << v[k][1] << " " << v[k][2] << "\n";
      o << "endloop\nendfacet\n";
    }
  o << "endsolid box\n";
}

struct ClosedBoxFill {
  double worst_error = 0;        ///< |p - p_Boyle| / p_Boyle up to a gauge of 20 kPa
  double worst_gauge_error = 0;  ///< |p - p_Boyle| / (p_Boyle - p_atm) at gauges of 5 .. 20 kPa
  double worst_volume_error = 0; ///< |V - V_dry| / V_dry against ladle-post's dry volume
  double reached_gauge = 0;
  double air_mass_change = 0;    ///< relative, over the run
  double level_shortfall = 0;    ///< the liquid's sum m / rho over the width less its level, m
  double dx = 0;
  std::vector<std::pair<double, double>> gauge;  ///< (t, p - p_atm) every 100 steps
  std::vector<double> volume;                    ///< the bubble's volume at the same times
};

/// ladle-post's dry volume of the cavity (voids/cavity_grid.hpp: the wall-corrected colour of
/// the fluid and the inlet layers; dry fraction 1 - C summed over the cavity cells), independent
/// of the air model's volume, which follows the particles between detections.
double dry_volume(const Simulation& sim, double h) {
  const CavityMask& mask = sim.air()->mask();
  std::vector<Vec3> x(sim.fluid().x);
  std::vector<Real> v;
  for (size_t i = 0; i < sim.fluid().size(); ++i) v.push_back(sim.fluid().m[i] / sim.fluid().rho[i]);
  for (const Vec3& p : sim.inlet().x) {
    x.push_back(p);
    v.push_back(std::pow(sim.settings().dx, 2));
  }
  const auto colour = colour_field(mask, x, v, h);
  const auto ref = reference_colour(mask, h);
  double dry = 0;
  for (Index k = 0; k < mask.n_cells(); ++k) {
    if (!mask.inside[size_t(k)]) continue;
    double c = colour[size_t(k)];
    if (ref[size_t(k)] > 0.05 && ref[size_t(k)] < 1) c /= ref[size_t(k)];
    dry += mask.cell_volume() * (1 - std::min(1.0, c));
  }
  return dry;
}

/// A 2D box 40 x 60 mm filled through a gate as wide as its floor (0.5 m/s after a 5 ms ramp),
/// no vent (or an orifice vent of `vent_area` in its lid): the level rises flat, and no air is
/// trapped below it.
ClosedBoxFill fill_closed_box(double kappa, double vent_area = 0) {
  const fs::path dir = temp_dir("closed_box_" + std::to_string(int(kappa * 10)));
  write_box_stl(dir / "box.stl", 40, 60, 10);
  const std::string text = R"(
[case]
dimension = 2
output = "out"
[mold]
file = "box.stl"
units = "mm"
slice_normal = "z"
slice_offset = 5
[particles]
dx = 1
[fluid]
sound_speed = 40
gravity = [0, -9.81, 0]
[solver]
end_time = 0.1
[air]
kappa = )" + std::to_string(kappa) + R"(
[[gate]]
centre = [20, 0, 5]
normal = [0, 1, 0]
width = 40
length = 10
schedule = [[0, 0], [0.005, 0.5], [1, 0.5]]
)" + (vent_area > 0 ? "[[vent]]\nmin = [-1, 59, -1]\nmax = [41, 61, 11]\narea = " + std::to_string(vent_area) + "\n"
                     : std::string());
  const CaseConfig c = parse_case(text, (dir / "case.toml").string(), dir);
  MeshResult mesh = build_mesh(c);
  Simulation sim(SolverSettings::from_case(c), mesh.particles, &mesh.cavity);
  ClosedBoxFill r;
  r.dx = c.dx;
  const double p_atm = c.air.atmospheric_pressure, width = 0.040;
  double v0 = 0, m0 = 0;
  while (sim.time() < 0.1) {
    sim.step();
    const auto& bubbles = sim.air()->bubbles();
    EXPECT_EQ(bubbles.size(), 1u) << "t = " << sim.time();
    if (bubbles.size() != 1) break;
    if (v0 == 0) v0 = bubbles[0].volume, m0 = bubbles[0].air_mass;  // closed at t = 0, at p_atm
    if (sim.step_count() % 100 != 0) continue;
    // Boyle: the air closed at p_atm in V0 and has kept its mass.
    const double v = bubbles[0].volume, p = bubbles[0].pressure, boyle = p_atm * std::pow(v0 / v, kappa);
    r.reached_gauge = p - p_atm;
    r.gauge.push_back({sim.time(), p - p_atm});
    r.volume.push_back(v);
    if (vent_area > 0) continue;  // the air leaves: no Boyle
    r.air_mass_change = std::max(r.air_mass_change, std::abs(bubbles[0].air_mass / m0 - 1));
    r.worst_error = std::max(r.worst_error, std::abs(p - boyle) / boyle);
    if (boyle - p_atm > 5e3) r.worst_gauge_error = std::max(r.worst_gauge_error, std::abs(p - boyle) / (boyle - p_atm));
    const double dry = dry_volume(sim, c.h());
    r.worst_volume_error = std::max(r.worst_volume_error, std::abs(v - dry) / dry);
    if (std::getenv("LADLE_TEST_VERBOSE"))
      std::printf("t %.5f p %.1f V %.6g dry %.6g\n", sim.time(), p, v, dry);
    if (p - p_atm >= 2e4) {
      // The level: the mean height of the top particle of each column plus dx/2, against the
      // liquid's volume sum m / rho over the width.
      const auto& f = sim.fluid();
      std::vector<double> column_top(40, 0.0);
      double liquid = 0;
      for (size_t i = 0; i < f.size(); ++i) {
        const int col = std::clamp(int(f.x[i].x() / 1e-3), 0, 39);
        column_top[size_t(col)] = std::max(column_top[size_t(col)], f.x[i].y());
        liquid += f.m[i] / f.rho[i];
      }
      double top = 0;
      for (double y : column_top) top += y / 40;
      r.level_shortfall = liquid / width - (top + 0.5 * r.dx);
      break;
    }
  }
  fs::remove_all(dir);
  return r;
}

void report(const char* name, const ClosedBoxFill& r) {
  std::printf("%s: V against ladle-post's dry volume within %.2f %%; p against p_atm (V0/V)^kappa within %.2g %% "
              "(%.2g %% of the gauge) up to %.1f kPa; air mass kept to %.1e; level %.2f mm below the liquid's "
              "sum m / rho\n",
              name, 100 * r.worst_volume_error, 100 * r.worst_error, 100 * r.worst_gauge_error, r.reached_gauge / 1e3,
              r.air_mass_change, r.level_shortfall * 1e3);
}

}  // namespace

class ClosedBoxTest : public ::testing::TestWithParam<double> {};

TEST_P(ClosedBoxTest, FilledFromBelowTheAirFollowsBoyle) {
  const double kappa = GetParam();
  const ClosedBoxFill r = fill_closed_box(kappa);
  report(kappa > 1 ? "kappa 1.4" : "kappa 1", r);
  EXPECT_GE(r.reached_gauge, 2e4);
  EXPECT_LT(r.worst_volume_error, 0.02);
  EXPECT_LT(r.worst_gauge_error, 0.02);
  EXPECT_LT(r.air_mass_change, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(AirModel, ClosedBoxTest, ::testing::Values(1.4, 1.0),
                         [](const auto& info) { return info.param > 1 ? "Adiabatic" : "Isothermal"; });

// Eq. (A5), the orifice: Bernoulli's C_d A sqrt(2 rho dp) at a small pressure difference,
// the choked flow C_d A sqrt(gamma p rho (2/(gamma+1))^((gamma+1)/(gamma-1))) past the
// critical ratio whatever the pressure behind, and nothing without a difference.
TEST(AirModel, OrificeFlowFromBernoulliToChoked) {
  const double cd_area = 0.61e-6, p = 101325.0, rho = 1.204;
  const double small = orifice_flow(cd_area, p + 100.0, rho, p);
  EXPECT_NEAR(small / (cd_area * std::sqrt(2.0 * rho * 100.0)), 1.0, 2e-3);
  const double g = 1.4, up = 3e5, rho_up = rho * std::pow(up / p, 1 / g);
  const double choked = cd_area * std::sqrt(g * up * rho_up * std::pow(2 / (g + 1), (g + 1) / (g - 1)));
  EXPECT_NEAR(orifice_flow(cd_area, up, rho_up, p), choked, 1e-9 * choked);
  EXPECT_NEAR(orifice_flow(cd_area, up, rho_up, 0.5 * p), choked, 1e-9 * choked);
  EXPECT_LT(orifice_flow(cd_area, up, rho_up, 0.6 * up), choked);  // below the critical ratio 0.528
  EXPECT_EQ(orifice_flow(cd_area, p, rho, p), 0.0);
}

// The air over still water in a closed tank, pressed to +1 kPa, drains through an orifice vent
// in the lid (2D: 1 mm of opening per metre of depth) with the water held still. At a small
// gauge pressure Eq. (A5) is Bernoulli's, so sqrt(p - p_atm) falls linearly:
//   d sqrt(dp)/dt = -kappa p_atm C_d w sqrt(2 rho_atm) / (2 rho_atm V),
// and the bubble empties at t_e = sqrt(dp0) / that rate; at t_e / 2 a quarter of dp0 is left.
// An open vent would leave none at once; the air never drops below p_atm.
TEST(AirModel, AirDrainsThroughAnOrificeVentAsBernoulliSays) {
  const double dx = 0.004;
  auto box = test::tank_2d(dx, Vec3(0.1, 0.12, 0), Vec3(0, 0, 0), Vec3(0.1, 0.1, 0));
  SolverSettings s = tank_settings(dx, 10);
  box.support = 2 * s.h;
  const double width = 1e-3;
  s.air.vents = {Box{Vec3(-0.01, 0.118, -1), Vec3(0.11, 0.13, 1)}};
  s.air.vent_areas = {width};
  const PointCloud mesh = test::make_box_particles(box);
  const ImageGrid cavity = test::make_box_cavity(box);
  Simulation sim(s, mesh, &cavity);
  sim.step();  // the first detection finds the air: one bubble, touching the orifice
  AirModel& air = *sim.air();
  ASSERT_EQ(air.bubbles().size(), 1u);
  ASSERT_NEAR(air.bubbles()[0].vent_area, width, 1e-15);
  const double p_atm = s.air.atmospheric_pressure, rho_atm = air.tracker().atmospheric_density();
  const double dp0 = 1000.0;
  set_pressure(air, 0, p_atm + dp0);
  const double volume = air.bubbles()[0].volume;
  const double rate = s.air.kappa * p_atm * s.air.discharge_coefficient * width * std::sqrt(2 * rho_atm) /
                      (2 * rho_atm * volume);
  const double t_empty = std::sqrt(dp0) / rate, dt = t_empty / 4000;
  double t = 0, lowest = 1e300;
  air.tracker().bubbles()[0].pressure = p_atm + dp0;
  while (t < 0.5 * t_empty - 0.5 * dt) {
    air.flow_through_vents(dt);
    t += dt;
  }
  const double half = air.bubbles()[0].pressure - p_atm;
  while (t < 1.5 * t_empty) {
    air.flow_through_vents(dt);
    t += dt;
    lowest = std::min(lowest, air.bubbles()[0].pressure);
  }
  std::printf("t_e %.3f ms: gauge at t_e/2 %.2f Pa (Bernoulli %.2f), air out %.3g kg/m\n", 1e3 * t_empty, half,
              0.25 * dp0, air.orifice_mass());
  EXPECT_NEAR(half / (0.25 * dp0), 1.0, 0.01);
  EXPECT_GE(lowest, p_atm * (1 - 1e-12));
  EXPECT_NEAR(air.bubbles()[0].pressure, p_atm, 1e-6 * p_atm);
  EXPECT_NEAR(air.orifice_mass(), (std::pow((p_atm + dp0) / p_atm, 1 / s.air.kappa) - 1) * rho_atm * volume,
              1e-3 * rho_atm * volume * dp0 / p_atm);
}

// The closed box filled from below with an orifice in its lid (2D: 0.4 mm of opening per metre
// of depth): over the late run the air leaves as fast as the metal takes its room, Bernoulli's
// C_d w sqrt(2 dp / rho_b) = Q on the mean, with Q = -dV/dt of the bubble (least squares) and
// rho_b the air's density at p. The gauge rings about its mean (the water column on the air's
// spring), so the mean of sqrt(dp), which the flow follows, is compared. The air expands through
// the nozzle: ISO 5167-3's expansibility for a small nozzle (beta -> 0),
//   Y^2 = kappa/(kappa-1) r^(2/kappa) (1 - r^((kappa-1)/kappa)) / (1 - r),  r = p_atm / p,
// about 0.965 here, divides Bernoulli's dp.
TEST(AirModel, AnOrificeVentHoldsTheSteadyPressureOfItsFlow) {
  const double width = 0.4e-3;
  const ClosedBoxFill r = fill_closed_box(1.4, width);
  ASSERT_GT(r.gauge.size(), 10u);
  const double p_atm = 101325, rho_atm = p_atm / (287.05 * 293.15), cd = 0.61;
  double n = 0, st = 0, sv = 0, stt = 0, stv = 0, late = 0, peak = 0;
  for (size_t k = 0; k < r.gauge.size(); ++k) {
    const auto [t, g] = r.gauge[k];
    peak = std::max(peak, g);
    if (t < 0.06) continue;
    n += 1, st += t, sv += r.volume[k], stt += t * t, stv += t * r.volume[k], late += std::sqrt(std::max(g, 0.0));
  }
  late = std::pow(late / n, 2);
  const double q = -(n * stv - st * sv) / (n * stt - st * st);
  const double rho_b = rho_atm * std::pow(1 + late / p_atm, 1 / 1.4);
  const double ratio = p_atm / (p_atm + late), k = 1.4;
  const double y2 = k / (k - 1) * std::pow(ratio, 2 / k) * (1 - std::pow(ratio, (k - 1) / k)) / (1 - ratio);
  const double dp = 0.5 * rho_b * std::pow(q / (cd * width), 2) / y2;
  std::printf("steady gauge (mean sqrt)^2 %.0f Pa over 0.06..0.1 s at Q = %.4g m2/s (the gate's 0.02), Bernoulli %.0f Pa (Y^2 %.4f); at "
              "most %.0f Pa on the way\n", late, q, dp, y2, peak);
  // The ringing has not died out by 0.06 s, and its phase in the window moves with the last bits
  // of the arithmetic: +2.2 % in the Release build, +3.1 % in the sanitizer build (2026-12-18).
  EXPECT_NEAR(late / dp, 1.0, 0.05);
  EXPECT_GT(q, 0.015);  // the metal keeps coming
}
