// SPDX-License-Identifier: MIT
#pragma once
/// Validation scenarios shared by the CI-size GoogleTests and the full-resolution
/// `ladle-validate` (scripts/validate). Each returns its measured curves and error figures.
#include <optional>
#include <string>
#include <vector>

#include "ladle/integrate/relaxed_start.hpp"
#include "ladle/io/case_config.hpp"

namespace ladle::validation {

/// The precision gate of issue 18: LADLE_PAIR_PRECISION = mixed | double runs every scenario
/// with that rate loop; unset, the solver's default. Another value throws std::invalid_argument.
std::optional<PairPrecision> pair_precision_from_environment();

/// Reference series read from data/refdata (columns as named in each file's header).
std::vector<std::vector<double>> read_refdata_csv(const std::string& path);

struct Curve {
  std::vector<double> x, y;
};

struct StillWater {
  int dimension = 2;
  double dx = 0.004, depth = 0.1, t_end = 1.0;
  WallCondition wall = WallCondition::FreeSlip;
  InitialPacking packing = InitialPacking::Lattice;
  ShiftingChoice shifting = ShiftingChoice::None;
  KernelChoice kernel = KernelChoice::CubicSpline;
  double h_ratio = 1.3;  ///< h / dx
  // results
  Curve pressure_profile;       ///< x: height z (m), y: time-averaged p (Pa)
  Curve exact_profile;          ///< rho g (H - z), H the settled free surface
  double settled_surface = 0;   ///< H: time-averaged height of the free surface (colour 1/2), m
  double worst_pressure_error = 0;  ///< max over depth bins below H - 3 dx, relative to rho g (H - z)
  double worst_pressure_error_fill_height = 0;  ///< the same against the fill height (depth) as H
  double max_speed_ratio = 0;   ///< max speed / sqrt(g H) at the end
  double window_max_speed_ratio = 0;  ///< the same, max over the averaging window (last 30 %)
  RelaxedStart relaxed;         ///< what the relaxed packing's pass did (zero for the lattice)
  size_t leaks = 0;
  long long steps = 0;
  double wall_seconds = 0;
};
void run(StillWater& s);

/// The simulated front aligned with an experiment at one event (issue 16): shifted in time so
/// that it reaches the experiment's first point above Z/a = 1.2 at that point's T; then the
/// relative RMS of Z/a over the experiment's later points up to T = t_end, and the front's speed
/// dZ/dT (least squares over 1.5 <= T <= 3) beside the experiment's over the same window.
struct FrontAlignment {
  double event_T = 0, event_z = 0;  ///< the experiment's point the fronts meet at
  double shift = 0;                 ///< dT added to the simulated T (positive: it ran ahead)
  double rms = 0;                   ///< after the shift, over the later points
  double slope = 0, slope_experiment = 0;
  bool reached = false;             ///< whether the simulated front reached event_z at all
};
FrontAlignment align_at_event(const Curve& front, const std::vector<std::pair<double, double>>& experiment,
                              double t_end);

struct DamBreak {
  int dimension = 2;
  double a = 0.05715;           ///< column width, m (Martin & Moyce 2.25 in); height 2a
  double dx = 0.05715 / 20;
  double t_star_end = 3.0;      ///< T = t sqrt(2 g / a)
  WallCondition wall = WallCondition::FreeSlip;
  ShiftingChoice shifting = ShiftingChoice::None;
  std::string refdata;          ///< folder data/refdata (the repository's copy)
  Curve front;                  ///< x: T, y: Z/a
  double rms_pysph = 0, rms_lethe = 0;  ///< relative RMS of Z/a against each digitisation, T <= t_star_end
  FrontAlignment aligned_pysph, aligned_lethe;  ///< the same after the alignment at one event
  size_t leaks = 0;
  long long steps = 0;
  double wall_seconds = 0;
};
void run(DamBreak& d);

struct Poiseuille {
  double width = 1e-3;          ///< channel width L, m
  double dx = 1e-3 / 20;
  double nu = 1e-6;             ///< kinematic viscosity, m2/s
  double force = 1e-4;          ///< body force, m/s2
  double t_end = 1.0;
  ViscosityModel model = ViscosityModel::Morris;
  Curve profile, exact;         ///< x: y (m), y: u (m/s) at t_end
  double l2_error = 0;          ///< steady profile, relative L2
  std::vector<double> startup_times;
  double startup_worst_l2 = 0;  ///< worst relative L2 against the Morris series at the start-up times
  size_t leaks = 0;
  long long steps = 0;
  double wall_seconds = 0;
};
/// Morris, Fox & Zhu (1997) Eq. (21): start-up of body-force-driven plane Poiseuille flow.
double poiseuille_series(double y, double t, double L, double nu, double F);
void run(Poiseuille& p);

/// Lobovsky et al. (2014), H = 300 mm. Each sensor's pressure is the average over its face, a
/// segment of the far wall `sensor_diameter` long centred at its height, of the fluid's Shepard
/// pressure h inside the wall (9 points across the face).
struct Lobovsky {
  double dx = 0.01;
  double H = 0.3;
  double t_star_end = 2.5;      ///< t sqrt(g / H); the first impact is near 2.4 here
  double sensor_diameter = 4.5e-3;  ///< m, the transducers' sensing face
  WallCondition wall = WallCondition::FreeSlip;
  std::string refdata;
  Curve pressure;               ///< x: t sqrt(g/H), y: p / (rho g H) at sensor 2
  Curve sensor1, sensor3;       ///< the same at sensors 1 (3 mm) and 3 (30 mm); no reference data here
  double peak1 = 0, peak3 = 0;  ///< their first peaks, p / (rho g H)
  double point_peak = 0;        ///< sensor 2's first peak from its centre point alone (the old sample)
  double peak_time = 0, peak_pressure = 0;        ///< first impact, simulation
  double ref_peak_time = 0, ref_peak_median = 0;  ///< experiment median
  double ref_band_low = 0, ref_band_high = 0;     ///< 2.5 % / 97.5 % at the median's peak
  size_t leaks = 0;
  long long steps = 0;
  double wall_seconds = 0;
};
void run(Lobovsky& l);

/// The head-fed fluidity channel (issue 20), data/cases/validation/fluidity-2d.toml through the
/// CAD pipeline, at a superheat and a multiple of the case's dx. The front (the farthest metal)
/// is taken every 10 ms until it has moved under dx/2 in 0.15 s, or the case's end time.
struct Fluidity {
  std::string case_file;    ///< data/cases/validation/fluidity-2d.toml
  double superheat = 50;    ///< K over the liquidus
  double dx_scale = 1;      ///< of the case's dx
  double heat_interval = -1;  ///< s, the solver's heat steps (ThermalSettings::heat_interval); < 0: its own
  // results
  double dx = 0;             ///< m
  double length = 0;         ///< m, the front's farthest reach along the channel
  double stop_time = 0;      ///< s, when the front came within dx of it
  double flemings_time = 0;  ///< s, Flemings' t_f = (A/S) rho (kappa L + c dT) / (h (T_l - T_0))
  double bound_time = 0;     ///< s, the wall's bound: t_f with T_pour for T_l in the divisor
  bool stopped = false;      ///< the front stood still before the end time
  double held_share = 0;     ///< of the metal in the channel, the share held (fs >= coherency)
  Curve front;               ///< x: time (s), y: the front (m)
  long long steps = 0;
  double wall_seconds = 0;
};
void run(Fluidity& f);

}  // namespace ladle::validation
