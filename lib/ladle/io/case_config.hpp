// SPDX-License-Identifier: MIT
#pragma once
/// The case file: one TOML file drives ladle-mesh, ladle-solve and ladle-post.
/// Everything is converted to SI on reading; docs/case-format.md documents every key.
/// Unknown keys, missing required keys and impossible values are InputErrors naming the key.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ladle/core/types.hpp"

namespace ladle {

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

/// A vent: air in a dry region touching this box escapes, so it is not an entrapped pore.
struct Vent {
  std::string name;
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();  ///< m, 3D coordinates
};

/// A block of fluid at rest at the start (dam breaks, still water).
struct FluidBlock {
  std::string name;
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();  ///< m, 3D coordinates
};

struct CaseConfig {
  std::filesystem::path case_file;   ///< as given
  std::string name;
  int dimension = 3;
  std::filesystem::path output_dir;  ///< absolute, from [case] output

  // [mold]
  std::filesystem::path mold_file;   ///< absolute
  Real mold_unit_scale = 1e-3;       ///< metres per mold unit
  std::string mold_units = "mm";     ///< as written in the case file
  std::optional<SlicePlane> slice;   ///< required in 2D

  // [particles]
  Real dx = 0.0;                     ///< m
  Real h_ratio = 1.3;                ///< h = h_ratio * dx
  KernelChoice kernel = KernelChoice::CubicSpline;

  // [fluid]
  Real density = 1000.0;             ///< kg/m3
  Real viscosity = 1.0e-3;           ///< Pa s
  Real sound_speed = 40.0;           ///< m/s
  Vec3 gravity = Vec3(0, 0, -9.81);  ///< m/s2, 3D coordinates
  ViscosityModel viscosity_model = ViscosityModel::Morris;

  // [wall]
  WallCondition wall = WallCondition::FreeSlip;
  GhostPressure ghost_pressure = GhostPressure::Hydrostatic;
  Real lj_r0_ratio = 0.25;           ///< r0 = ratio * dx, Eq. (16)
  Real lj_b0 = 20.0;                 ///< m2/s2
  Real lj_a = 12.0, lj_b = 4.0;

  // [solver]
  Real end_time = 1.0;               ///< s
  Real start_time = 0.0;             ///< s
  Real output_interval = 0.01;       ///< s
  Real cfl = 0.2;                    ///< Courant number on (c + |v|max)
  Real alpha_viscosity = 0.01;       ///< Monaghan alpha_Pi, Eq. (9)
  Real beta_viscosity = 0.0;         ///< Monaghan beta_Pi, Eq. (9)
  Real eta_ratio = 0.1;              ///< eta = eta_ratio * h, Eq. (10)
  Real density_diffusion = 0.1;      ///< delta of Molteni & Colagrossi (2009), 0 disables
  Real tension_limit = 0.1;          ///< largest fluid tension / (rho0 c^2 / 7); infinity = "none"
  Real stop_fill_fraction = 1.0;     ///< stop when the fluid volume reaches this share of the cavity
  int periodic_axis = -1;            ///< -1 none, else 0/1/2 in run coordinates
  int threads = 0;                   ///< 0 = OpenMP default
  Real max_density_deviation = 0.3;  ///< instability guard, fraction of rho0 (impacts spike locally)
  Real min_time_step = 1e-9;         ///< s, instability guard

  // [checkpoint]
  Real checkpoint_wall_interval = 600.0;  ///< s of wall-clock time between restart states, 0 = never
  Real checkpoint_time_interval = 0.0;    ///< s of simulated time between restart states, 0 = never

  // [post]
  Real critical_gate_velocity = 0.5; ///< m/s (Campbell, aluminium alloys)

  std::vector<Gate> gates;
  std::vector<Vent> vents;
  std::vector<FluidBlock> fluid_blocks;

  Real h() const { return h_ratio * dx; }
  /// Gravity in run coordinates (projected onto the slice plane in 2D).
  Vec3 run_gravity() const { return to_run(gravity, true); }
  /// 3D point or direction -> run coordinates. The slice planes are axis-aligned, so points and
  /// directions project alike; callers say `true` for a direction for the reader's sake.
  Vec3 to_run(const Vec3& p, bool /*direction*/ = false) const {
    return (dimension == 3 || !slice) ? p : slice->project(p);
  }
  std::filesystem::path mesh_dir() const { return output_dir / "mesh"; }
  std::filesystem::path run_dir() const { return output_dir / "run"; }
  std::filesystem::path post_dir() const { return output_dir / "post"; }
};

/// Reads and validates a case file. Throws InputError ("file: key: problem").
CaseConfig read_case(const std::filesystem::path& case_file);

/// Reads a case file from text (for tests and fuzzing); `name` stands for the file in messages,
/// relative paths resolve against `base_dir`.
CaseConfig parse_case(const std::string& text, const std::string& name, const std::filesystem::path& base_dir);

/// The case with every default filled in, as TOML (written by the solver as case.resolved.toml).
std::string resolved_case_toml(const CaseConfig& c);

}  // namespace ladle
