// SPDX-License-Identifier: MIT
// The Stepper is built once for the settings: the rate loop it chooses, and that the two
// loops compute the same physics (the two-pass loop taken for an artificial-viscosity eta a
// hair off the fused loop's shared 0.1 h gives the same step to rounding).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ladle/integrate/simulation.hpp"
#include "ladle/physics/eos_tait.hpp"
#include "support/box_case.hpp"

using namespace ladle;

namespace {

struct Tank {
  test::BoxCase box;
  SolverSettings s;
  PointCloud mesh;
  ImageGrid cavity;
};

Tank dam_break(int dimension) {
  Tank t;
  t.box.dimension = dimension;
  t.box.dx = dimension == 2 ? 0.005 : 0.02;
  const double depth = dimension == 3 ? 0.1 : 0.0;
  t.box.hi = Vec3(0.3, 0.2, depth);
  t.box.fluid_hi = Vec3(0.1, 0.1, depth);
  t.s.dimension = dimension;
  t.s.dx = t.box.dx;
  t.s.h = 1.3 * t.box.dx;
  t.s.sound_speed = 15;
  t.s.gravity = Vec3(0, -9.81, 0);
  t.s.lj_r0 = 0.25 * t.box.dx;
  t.box.support = 2 * t.s.h;
  t.mesh = test::make_box_particles(t.box);
  t.cavity = test::make_box_cavity(t.box);
  return t;
}

}  // namespace

TEST(Stepper, ChoosesTheRateLoopOnceFromTheSettings) {
  Tank t = dam_break(2);
  EXPECT_EQ(Simulation(t.s, t.mesh, &t.cavity).rate_loop(), "fused");
  SolverSettings other_eta = t.s;
  other_eta.eta_ratio = 0.2;
  EXPECT_EQ(Simulation(other_eta, t.mesh, &t.cavity).rate_loop(), "two_pass");
  SolverSettings strain = t.s;
  strain.viscosity_model = ViscosityModel::StrainRate;
  EXPECT_EQ(Simulation(strain, t.mesh, &t.cavity).rate_loop(), "two_pass");
  SolverSettings no_diffusion = t.s;
  no_diffusion.density_diffusion = 0.0;
  EXPECT_EQ(Simulation(no_diffusion, t.mesh, &t.cavity).rate_loop(), "fused");
}

TEST(Stepper, FusedAndTwoPassLoopsAgree) {
  for (int dimension : {2, 3}) {
    Tank t = dam_break(dimension);
    SolverSettings hair = t.s;
    hair.eta_ratio = 0.1 * (1 + 1e-9);
    Simulation fused(t.s, t.mesh, &t.cavity), two_pass(hair, t.mesh, &t.cavity);
    ASSERT_EQ(two_pass.rate_loop(), "two_pass");
    for (int k = 0; k < 20; ++k) {
      fused.step();
      two_pass.step();
    }
    ASSERT_EQ(fused.fluid().size(), two_pass.fluid().size());
    double worst = 0.0;
    for (size_t i = 0; i < fused.fluid().size(); ++i)
      worst = std::max(worst, (fused.fluid().x[i] - two_pass.fluid().x[i]).norm());
    EXPECT_LT(worst, 1e-9 * t.s.dx) << dimension << "D";
    EXPECT_NEAR(fused.time(), two_pass.time(), 1e-15);
  }
}

// Liquid torn apart: a free block thrown outwards at 2 m/s from its centre. Its density falls
// under Eq. (6) alone; with the tension floor it stops at the floor's density
// (physics/eos_tait.hpp), and with tension_limit = "none" it goes on falling.
TEST(Stepper, TornLiquidIsCarriedAtTheFloorsDensity) {
  Tank t = dam_break(2);
  t.box.fluid_lo = Vec3(0.1, 0.05, 0);
  t.box.fluid_hi = Vec3(0.2, 0.15, 0);
  t.mesh = test::make_box_particles(t.box);
  t.s.gravity = Vec3::Zero();
  auto lowest_density = [&](const SolverSettings& s) {
    Simulation sim(s, t.mesh, &t.cavity);
    FluidParticles& f = sim.fluid();
    const Vec3 centre(0.15, 0.1, 0);
    for (size_t i = 0; i < f.size(); ++i) f.v[i] = f.v_half[i] = (2.0 / 0.05) * (f.x[i] - centre);
    for (int k = 0; k < 60; ++k) sim.step();
    double lowest = s.rho0;
    for (size_t i = 0; i < f.size(); ++i) lowest = std::min(lowest, f.rho_half[i]);
    return lowest;
  };
  const TaitEos eos(t.s.rho0, t.s.sound_speed, t.s.tension_limit);
  ASSERT_NEAR(eos.min_density, t.s.rho0 * std::pow(0.9, 1.0 / 7.0), 1e-9);
  EXPECT_DOUBLE_EQ(lowest_density(t.s), eos.min_density);
  SolverSettings unbounded = t.s;
  unbounded.tension_limit = std::numeric_limits<double>::infinity();
  EXPECT_LT(lowest_density(unbounded), 0.97 * t.s.rho0);
}

// A lone droplet that rattles between the walls of an 8 mm channel at a third of c0, as one
// thrown from the fluidity channel's front did (tests/validation/test_fluidity.cpp): each
// bounce compresses it by a quarter, where Eq. (11)'s sound speed c0 (rho/rho0)^3 is twice c0.
// With the CFL step on c0 each bounce gained energy, 7 % in 10 ms, and the guard stopped the
// run within 15 ms; on the largest local sound speed the bounces lose energy, as they should.
TEST(Stepper, ALoneDropletRattlingBetweenWallsGainsNoEnergy) {
  Tank t;
  t.box.dimension = 2;
  t.box.dx = 0.002;
  t.box.hi = Vec3(0.4, 0.008, 0);
  t.box.fluid_lo = Vec3(0.2, 0.004, 0);
  t.box.fluid_hi = Vec3(0.202, 0.006, 0);
  t.s.dimension = 2;
  t.s.dx = t.box.dx;
  t.s.h = 1.3 * t.box.dx;
  t.s.rho0 = 2400;  // A356, as the fluidity channel
  t.s.viscosity = 1.3e-3;
  t.s.sound_speed = 21;
  t.s.gravity = Vec3(0, -9.81, 0);
  t.s.lj_r0 = 0.25 * t.box.dx;
  t.s.air.model = AirModelChoice::None;
  t.box.support = 2 * t.s.h;
  t.mesh = test::make_box_particles(t.box);
  t.cavity = test::make_box_cavity(t.box);
  Simulation sim(t.s, t.mesh, &t.cavity);
  FluidParticles& f = sim.fluid();
  ASSERT_EQ(f.size(), 1u);
  // Thrown across the channel at the tension floor's density, as the fluidity droplet flew.
  const TaitEos eos(t.s.rho0, t.s.sound_speed, t.s.tension_limit);
  f.v[0] = f.v_half[0] = Vec3(-2.2, 6.8, 0);
  f.rho[0] = f.rho_half[0] = eos.min_density;
  // Its energy per unit mass whenever it crosses the channel's middle, clear of both walls'
  // supports (no ghost acts there, so no compression energy is hidden in it).
  auto energy = [&] { return 0.5 * f.v[0].squaredNorm() + 9.81 * f.x[0].y(); };
  const double start = energy();
  double highest = 0;
  int crossings = 0;
  while (sim.time() < 0.05) {
    ASSERT_NO_THROW(sim.step());
    ASSERT_EQ(f.size(), 1u);
    if (std::abs(f.x[0].y() - 0.004) < 2e-4) {
      highest = std::max(highest, energy());
      ++crossings;
    }
  }
  EXPECT_GT(crossings, 20);  // it did rattle: ~10 bounces
  EXPECT_LE(highest, start) << "start " << start << " J/kg";
}
