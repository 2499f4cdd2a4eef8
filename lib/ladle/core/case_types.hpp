// SPDX-License-Identifier: MIT
#pragma once
/// The case's shared vocabulary: the string choices of the case file as enums, the gate and
/// its pour schedule, vents, fluid blocks and the 2D slice plane. Every module may use these;
/// only io/ reads them from TOML (io/case_config.hpp), so physics, boundary and inlet need not
/// see the parser.
#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ladle/core/types.hpp"

namespace ladle {

/// y(x) of a table of (x, y) rows, x not decreasing: linear in between, constant outside.
Real piecewise_linear(const std::vector<std::pair<Real, Real>>& table, Real x);

/// 2D runs cut the 3D mold with an axis-aligned plane. The cut's in-plane coordinates become
/// the run's (x, y): plane normal z -> (x, y); normal y -> (x, z); normal x -> (y, z).
struct SlicePlane {
  int normal_axis = 2;  ///< 0 = x, 1 = y, 2 = z
  Real offset = 0.0;    ///< m, position of the plane along its normal axis

  /// In-plane axes (u, v) of the 3D coordinates for this plane.
  std::array<int, 2> in_plane_axes() const {
    if (normal_axis == 2) return {0, 1};
    if (normal_axis == 1) return {0, 2};
    return {1, 2};
  }
  /// 3D point -> 2D run coordinates (u, v, 0).
  Vec3 project(const Vec3& p) const {
    auto a = in_plane_axes();
    return Vec3(p[a[0]], p[a[1]], 0.0);
  }
  /// 2D run coordinates -> 3D point on the plane.
  Vec3 lift(const Vec3& q) const {
    auto a = in_plane_axes();
    Vec3 p = Vec3::Zero();
    p[a[0]] = q.x();
    p[a[1]] = q.y();
    p[normal_axis] = offset;
    return p;
  }
};

enum class KernelChoice { CubicSpline, WendlandC2 };
enum class WallCondition { FreeSlip, NoSlip };
/// Particle shifting after the drift (physics/particle_shifting.hpp).
enum class ShiftingChoice {
  None,     ///< the paper's scheme: particles move with their velocity only
  Fickian,  ///< Lind et al. (2012), with Skillen et al.'s (2013) coefficient A h |v| dt
};
/// The precision of the fused rate loop's pair terms (physics/fluid_rates.hpp, issue 18).
enum class PairPrecision {
  Double,  ///< every pair term in double
  Mixed,   ///< pair terms in float from differences taken in double; sums, positions, time double
};
/// How MPI ranks measure their work to decide a new decomposition (parallel/mpi_exchange.hpp).
enum class BalanceBy {
  StepTime,       ///< each rank's wall time of its steps, less the time spent waiting for the others
  ParticleCount,  ///< own fluid plus ghosts: the same decisions on every run (resume bit-identical)
};
/// Where the initial fluid blocks start (integrate/relaxed_start.hpp).
enum class InitialPacking {
  Relaxed,  ///< the mesher's lattice, relaxed to a packing with grad C = 0 before the first step
  Lattice,  ///< the mesher's square lattice as it is
};
enum class GateShape { Rectangle, Circle };
enum class ScheduleKind { Velocity, FlowRate, Table };

/// How Type II ghosts get their pressure from the detecting point A'.
enum class GhostPressure {
  Mirror,       ///< p_A = p_A', Eq. (13) of the seed paper as printed
  Hydrostatic,  ///< p_A = p_A' + rho_A' g . (x_A - x_A'): keeps still water still near floors
};

/// Laminar viscous term of Eq. (7). Morris is the default: the strain-rate form nests two first
/// derivatives and decouples odd and even particle rows (12 % L2 error on plane Poiseuille flow
/// at 16 particles across, against 1.7 % for Morris; docs/validation.md).
enum class ViscosityModel {
  StrainRate,  ///< mu eps^{ab} / rho^2 pair sum with the shear strain rate (Eq. (7), Liu & Liu 2003)
  Morris,      ///< Morris, Fox & Zhu (1997) Eq. (8): one pass, the usual choice for channel flows
};

/// A pour schedule: the gate's normal speed over time.
struct FlowSchedule {
  ScheduleKind kind = ScheduleKind::Velocity;
  Real velocity = 0.0;    ///< m/s, for kind Velocity
  Real flow_rate = 0.0;   ///< m3/s (3D) or m2/s (2D, per unit depth), for kind FlowRate
  std::vector<std::pair<Real, Real>> table;  ///< (time s, velocity m/s), linear in between, for Table

  /// Normal speed at time t for a gate of the given open area (m2 in 3D, m in 2D).
  Real speed(Real t, Real gate_area) const;
  /// Integral of speed from 0 to t (m), exact for the piecewise-linear table.
  Real distance(Real t, Real gate_area) const;
};

/// A gate (inlet): a planar patch on the mold surface, through which the metal enters.
struct Gate {
  std::string name;
  Vec3 centre = Vec3::Zero();         ///< m, on the mold surface (3D coordinates)
  Vec3 normal = Vec3::UnitZ();        ///< unit, pointing into the cavity
  GateShape shape = GateShape::Rectangle;
  Real width = 0.0;                   ///< m, rectangle side along `width_direction`, or circle diameter
  Real length = 0.0;                  ///< m, rectangle side along normal x width_direction
  Vec3 width_direction = Vec3::UnitX();  ///< unit, in the gate plane
  FlowSchedule schedule;
};

/// Axis-aligned box (vents in run coordinates).
struct Box {
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();
};

/// A vent: air in a dry region touching this box escapes, so it is not an entrapped pore.
struct Vent {
  std::string name;
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();  ///< m, 3D coordinates
  /// The vent's flow area, m2 (2D: m per metre of depth); 0: open, the air it touches is at
  /// the atmosphere's pressure. Otherwise the air flows through it as through an orifice.
  Real area = 0;
};

/// A block of fluid at rest at the start (dam breaks, still water).
struct FluidBlock {
  std::string name;
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();  ///< m, 3D coordinates
};

/// A camera of ladle-post's rendered pictures ([post] views): the isometric view, or one looking
/// along an axis of the run, with "up" against gravity and "front" facing the viewer.
enum class PictureView { Isometric, Top, Bottom, Front, Back, Left, Right };

/// The views' words: the picture files' names, and [post] views (which takes all but
/// "isometric", always drawn).
inline constexpr std::pair<std::string_view, PictureView> kPictureViewWords[] = {
    {"isometric", PictureView::Isometric}, {"top", PictureView::Top},   {"bottom", PictureView::Bottom},
    {"front", PictureView::Front},         {"back", PictureView::Back}, {"left", PictureView::Left},
    {"right", PictureView::Right}};

inline std::string picture_view_word(PictureView v) {
  for (const auto& [word, view] : kPictureViewWords)
    if (view == v) return std::string(word);
  return "isometric";
}

enum class AirModelChoice {
  Bubbles,  ///< every closed dry region is a bubble of air with a uniform pressure (air/air_model.hpp)
  None,     ///< dry regions are vacuum: the metal fills them freely (the model before issue 15)
};

/// Entrapped air, [air] and the air keys of [mold] (air/air_model.hpp has the equations).
struct AirSettings {
  AirModelChoice model = AirModelChoice::Bubbles;
  Real kappa = 1.4;                     ///< p V^kappa = const: 1.4 adiabatic, 1 isothermal
  int period = 100;                     ///< steps between two detections of the dry regions
  Real atmospheric_pressure = 101325.0; ///< Pa, the vented air's pressure
  Real temperature = 293.15;            ///< K, of the air at closure (its density p_atm / (R T))
  Real permeability = 0.0;              ///< m2, Darcy permeability of the mold wall (sand); 0 = tight
  Real wall_thickness = 0.02;           ///< m, the air's path through a permeable wall
  std::vector<Box> vents;               ///< run coordinates (set from the case's [[vent]] boxes)
  std::vector<Real> vent_areas;         ///< per vent: Vent::area (0: open); empty: all open
  Real discharge_coefficient = 0.61;    ///< C_d of the vents' orifice flow, Eq. (A5)

  bool enabled() const { return model == AirModelChoice::Bubbles; }
  /// kg/m3 of air at atmospheric pressure and `temperature` (ideal gas, R = 287.05 J/(kg K)).
  Real atmospheric_density() const { return atmospheric_pressure / (kAirGasConstant * temperature); }
  static constexpr Real kAirGasConstant = 287.05;  ///< J/(kg K), dry air
  static constexpr Real kAirViscosity = 1.81e-5;   ///< Pa s, air at 20 degC
};

/// The metal's material preset, [fluid] material (core/materials.hpp holds their values).
enum class MaterialPreset { Water, A356, CastIron };

enum class ThermalModel {
  None,      ///< isothermal: no temperature is carried (the default for water)
  Enthalpy,  ///< each particle carries its specific enthalpy: conduction, latent heat, loss to the mold
};

/// How the mold takes the heat the metal gives it ([thermal] mold).
enum class MoldThermal {
  FixedTemperature,  ///< the mold stays at its initial temperature (a chill, or a quick estimate)
  SemiInfinite,      ///< per Type I particle a 1D column of mold that heats up (thermal/mold_columns.hpp)
};

/// The energy equation's settings, [thermal] (the equations are
/// in thermal/enthalpy_curve.hpp, physics/heat_conduction.hpp and thermal/mold_columns.hpp).
struct ThermalSettings {
  ThermalModel model = ThermalModel::None;
  Real specific_heat = 4182.0;        ///< J/(kg K), one for liquid and solid
  Real conductivity_liquid = 0.6;     ///< W/(m K)
  Real conductivity_solid = 2.2;      ///< W/(m K)
  Real latent_heat = 334e3;           ///< J/kg
  Real liquidus = 273.15;             ///< K
  Real solidus = 273.15;              ///< K (equal to the liquidus: a pure substance)
  /// Optional fs(T): (T in K, solid fraction), T increasing, fs falling from 1 to 0; empty =
  /// linear between solidus and liquidus.
  std::vector<std::pair<Real, Real>> solid_fraction_table;
  Real coherency = 0.5;               ///< solid fraction from which a particle is held fixed
  Real initial_temperature = 293.15;  ///< K, of the [[fluid_block]] metal
  Real pour_temperature = 293.15;     ///< K, of the metal the gates let in
  std::vector<std::pair<Real, Real>> pour_schedule;  ///< (s, K), linear in between; empty: constant
  // The mold: silica sand by default (docs/case-format.md, "Materials").
  MoldThermal mold_model = MoldThermal::SemiInfinite;
  Real mold_temperature = 293.15;     ///< K, initial (and, fixed, always)
  Real heat_transfer_coefficient = 300.0;  ///< W/(m2 K), metal to mold
  Real mold_conductivity = 0.6;       ///< W/(m K)
  Real mold_density = 1520.0;         ///< kg/m3
  Real mold_specific_heat = 900.0;    ///< J/(kg K)
  /// s: the energy equation's rates (conduction, loss to the mold) are computed once per heat
  /// interval and held over its steps; 0 computes them every step. Not a case key: the
  /// solver's choice (capped at a tenth of rho c h^2 / k and of rho c dx / h), kept here so
  /// that the tests can compare it with every step (integrate/stepper.cpp, "heat steps").
  Real heat_interval = 1e-3;

  bool enabled() const { return model == ThermalModel::Enthalpy; }
  /// The pour temperature at time t (the schedule, constant outside it).
  Real pour_temperature_at(Real t) const;
};

}  // namespace ladle
