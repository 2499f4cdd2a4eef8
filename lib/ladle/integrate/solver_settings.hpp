// SPDX-License-Identifier: MIT
#pragma once
/// The solver's view of a case: everything in SI and in run coordinates (2D: x-y plane).
#include <string>
#include <vector>

#include "ladle/io/case_config.hpp"

namespace ladle {

struct SolverSettings {
  int dimension = 2;
  Real dx = 1e-3;
  Real h = 1.3e-3;
  KernelChoice kernel = KernelChoice::CubicSpline;
  Real rho0 = 1000.0;
  Real sound_speed = 40.0;
  Real viscosity = 1e-3;  ///< dynamic, Pa s
  Vec3 gravity = Vec3(0, -9.81, 0);
  WallCondition wall = WallCondition::FreeSlip;
  GhostPressure ghost_pressure = GhostPressure::Hydrostatic;
  ViscosityModel viscosity_model = ViscosityModel::Morris;
  Real lj_r0 = 0.25e-3, lj_b0 = 20.0, lj_a = 12.0, lj_b = 4.0;
  Real alpha = 0.01, beta = 0.0, eta_ratio = 0.1;
  Real tension_limit = 0.1;  ///< largest fluid tension as a fraction of p0 = rho0 c^2 / 7; inf = none
  Real density_diffusion = 0.1;  ///< delta of Molteni & Colagrossi (2009); 0 = the paper's scheme alone
  Real cfl = 0.2;
  int periodic_axis = -1;
  Real periodic_lo = 0.0, periodic_hi = 0.0;  ///< m, along periodic_axis
  Real start_time = 0.0;
  Real end_time = 1.0;
  Real max_density_deviation = 0.3;
  Real min_time_step = 1e-9;
  std::vector<Gate> gates;  ///< in 3D coordinates, as in the case

  /// From a case: projects gravity to the slice plane in 2D, converts ratios to lengths.
  static SolverSettings from_case(const CaseConfig& c);
};

}  // namespace ladle
