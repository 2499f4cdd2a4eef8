// SPDX-License-Identifier: MIT
#include "ladle/io/case_keys.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "ladle/core/materials.hpp"
#include "ladle/io/case_config.hpp"

namespace ladle {
namespace {

// ---- Binding a key to a CaseConfig member ----

template <class T>
KeyValue to_value(const T& v) {
  if constexpr (std::is_enum_v<T> || std::is_same_v<T, int>) return static_cast<long>(v);
  else if constexpr (std::is_same_v<T, std::filesystem::path>) return v.string();
  else return v;
}

template <class T>
void from_value(const KeyValue& v, T& out) {
  if constexpr (std::is_enum_v<T> || std::is_same_v<T, int>) out = static_cast<T>(std::get<long>(v));
  else if constexpr (std::is_same_v<T, std::filesystem::path>) out = std::get<std::string>(v);
  else out = std::get<T>(v);
}

template <auto Member>
constexpr KeyBinding member() {
  return {[](const CaseConfig& c) { return to_value(c.*Member); },
          [](CaseConfig& c, const KeyValue& v) { from_value(v, c.*Member); }};
}

/// A member of a member: CaseConfig::air's keys.
template <auto Outer, auto Inner>
constexpr KeyBinding nested() {
  return {[](const CaseConfig& c) { return to_value(c.*Outer.*Inner); },
          [](CaseConfig& c, const KeyValue& v) { from_value(v, c.*Outer.*Inner); }};
}

/// [mold] units sets both the name and the scale.
KeyBinding mold_units() {
  return {[](const CaseConfig& c) -> KeyValue { return c.mold_units; },
          [](CaseConfig& c, const KeyValue& v) {
            c.mold_units = std::get<std::string>(v);
            c.mold_unit_scale = length_unit_scale(c.mold_units).value();
          }};
}

/// The slice plane exists in 2D only; its keys fill it in.
KeyBinding slice_normal() {
  return {[](const CaseConfig& c) -> KeyValue { return long(c.slice.value_or(SlicePlane{}).normal_axis); },
          [](CaseConfig& c, const KeyValue& v) {
            if (!c.slice) c.slice.emplace();
            c.slice->normal_axis = static_cast<int>(std::get<long>(v));
          }};
}

KeyBinding slice_offset() {
  return {[](const CaseConfig& c) -> KeyValue { return c.slice.value_or(SlicePlane{}).offset; },
          [](CaseConfig& c, const KeyValue& v) {
            if (!c.slice) c.slice.emplace();
            c.slice->offset = std::get<Real>(v);
          }};
}

// ---- Ranges ----

constexpr Real kInf = std::numeric_limits<Real>::infinity();
constexpr KeyRange kPositive{.lo = 0, .lo_open = true};
constexpr KeyRange kNotNegative{.lo = 0};
constexpr KeyRange kUnitOpenClosed{.lo = 0, .hi = 1, .lo_open = true};  // (0, 1]

const std::vector<KeyChoice> kAxes = {{"x", 0}, {"y", 1}, {"z", 2}};

std::vector<KeyChoice> material_choices() {
  std::vector<KeyChoice> words;
  for (const auto& m : material_presets()) words.push_back({m.word, long(m.preset)});
  return words;
}

/// A [thermal] key whose default is the material's `Field`.
template <auto Field>
KeyValue (*from_material())(const CaseConfig&) {
  return [](const CaseConfig& c) -> KeyValue {
    const auto v = material_properties(c.material).*Field;
    if constexpr (std::is_enum_v<decltype(v)>) return long(v);
    else return v;
  };
}

constexpr KeyRange kAboveAbsoluteZero{.lo = 0, .lo_open = true, .message = "must lie above absolute zero"};

std::vector<CaseKey> case_and_mold_keys() {
  using T = KeyType;
  using N = KeyNeed;
  return {
      {.section = "case", .name = "name", .type = T::Text, .need = N::Computed,
       .meaning = "case name in reports", .default_doc = "file name", .bind = member<&CaseConfig::name>(),
       .fallback = [](const CaseConfig& c) -> KeyValue { return c.case_file.stem().string(); }},
      {.section = "case", .name = "dimension", .type = T::Integer, .need = N::Required,
       .range = KeyRange{.lo = 2, .hi = 3, .message = "must be 2 or 3"},
       .meaning = "`2` (a slice of the CAD) or `3`", .allowed_doc = "`2`, `3`",
       .bind = member<&CaseConfig::dimension>()},
      {.section = "case", .name = "output", .type = T::Path, .need = N::Required,
       .meaning = "output folder; the programs write `mesh/`, `run/` and `post/` in it",
       .bind = member<&CaseConfig::output_dir>()},
      {.section = "mold", .name = "file", .type = T::Path, .need = N::Required,
       .meaning = "the mold cavity as STL (binary or ASCII) or OBJ; the surface bounds the cavity "
                  "(where the metal goes)",
       .bind = member<&CaseConfig::mold_file>()},
      {.section = "mold", .name = "units", .type = T::LengthUnit,
       .choices = {{"m"}, {"cm"}, {"mm"}, {"um"}, {"in"}},
       .meaning = "length unit of the CAD file and of every bare length in the case", .bind = mold_units()},
      {.section = "mold", .name = "slice_normal", .type = T::Axis, .choices = kAxes, .only_2d = true,
       .meaning = "2D only: normal axis of the cutting plane; in-plane axes become the run's (x, y): "
                  "`z` → (x, y), `y` → (x, z), `x` → (y, z)",
       .bind = slice_normal()},
      {.section = "mold", .name = "slice_offset", .type = T::Quantity, .quantity = Quantity::Length,
       .need = N::Required, .only_2d = true, .meaning = "2D only: position of the plane along its normal",
       .default_doc = "required in 2D", .bind = slice_offset()},
      {.section = "mold", .name = "permeability", .type = T::Number, .range = kNotNegative,
       .meaning = "Darcy permeability of the mold wall to air: a bubble against the wall loses air through it "
                  "(sand molds, roughly 1e-11 to 1e-12 m²); 0 = a tight die or transparent mold",
       .unit_doc = "m²", .bind = nested<&CaseConfig::air, &AirSettings::permeability>()},
      {.section = "mold", .name = "wall_thickness", .type = T::Quantity, .quantity = Quantity::Length,
       .range = kPositive, .meaning = "the air's path through a permeable mold wall to the outside (Darcy's length)",
       .bind = nested<&CaseConfig::air, &AirSettings::wall_thickness>()},
  };
}

std::vector<CaseKey> material_keys() {
  using T = KeyType;
  using Q = Quantity;
  return {
      {.section = "particles", .name = "dx", .type = T::Quantity, .quantity = Q::Length, .need = KeyNeed::Required,
       .range = kPositive, .meaning = "initial particle spacing (fluid and Type II lattice; Type I at dx/2)",
       .bind = member<&CaseConfig::dx>()},
      {.section = "particles", .name = "h_ratio", .range = KeyRange{.lo = 1, .hi = 3},
       .meaning = "smoothing length h = h_ratio × dx. The default gives a 2.6 dx support (about 21 neighbours in "
                  "2D, 74 in 3D, three ghost layers): the usual choice for the cubic spline, and cheap",
       .bind = member<&CaseConfig::h_ratio>()},
      {.section = "particles", .name = "kernel", .type = T::Choice,
       .choices = {{"cubic_spline", long(KernelChoice::CubicSpline)}, {"wendland_c2", long(KernelChoice::WendlandC2)}},
       .meaning = "smoothing kernel: `cubic_spline` (Eq. 3 of the seed paper) or `wendland_c2` (no pairing "
                  "instability: at `h_ratio = 1.4`, with the relaxed packing, a still tank stays still; "
                  "docs/validation.md section 1)",
       .bind = member<&CaseConfig::kernel>()},
      {.section = "fluid", .name = "material", .type = T::Choice, .choices = material_choices(),
       .meaning = "the metal (or water): it gives the defaults of `density`, `viscosity` and of every "
                  "`[thermal]` key (docs/case-format.md, \"Materials\", cites their values)",
       .bind = member<&CaseConfig::material>()},
      {.section = "fluid", .name = "density", .type = T::Quantity, .quantity = Q::Density, .need = KeyNeed::Computed,
       .range = kPositive, .meaning = "reference density ρ0", .default_doc = "the material's (water: `1000 kg/m3`)",
       .bind = member<&CaseConfig::density>(),
       .fallback = [](const CaseConfig& c) -> KeyValue { return material_properties(c.material).density; }},
      {.section = "fluid", .name = "viscosity", .type = T::Quantity, .quantity = Q::Viscosity,
       .need = KeyNeed::Computed, .range = kNotNegative,
       .meaning = "dynamic viscosity μ of the liquid (with the energy equation it rises with the solid fraction)",
       .default_doc = "the material's (water: `0.001 Pa s`)", .bind = member<&CaseConfig::viscosity>(),
       .fallback = [](const CaseConfig& c) -> KeyValue { return material_properties(c.material).viscosity; }},
      {.section = "fluid", .name = "sound_speed", .type = T::QuantityOrAuto, .quantity = Q::Velocity,
       .range = kPositive,
       .meaning = "numerical sound speed c0 of the Tait EOS, Eq. (11). `\"auto\"`: ten times the fastest speed the "
                  "case can reach (each gate's speed plus its free fall to the mold's bottom, the initial fluid's "
                  "collapse 2√(gH) and free fall), printed and written to case.resolved.toml; a number below "
                  "that rule is a warning",
       .allowed_doc = "> 0, or `\"auto\"`", .bind = member<&CaseConfig::sound_speed>()},
      {.section = "fluid", .name = "gravity", .type = T::Vector, .quantity = Q::Acceleration,
       .meaning = "gravity vector in CAD coordinates `[gx, gy, gz]`; projected on the slice plane in 2D",
       .bind = member<&CaseConfig::gravity>()},
      {.section = "fluid", .name = "viscosity_model", .type = T::Choice,
       .choices = {{"strain_rate", long(ViscosityModel::StrainRate)}, {"morris", long(ViscosityModel::Morris)}},
       .meaning = "laminar term of Eq. (7): `morris` (Morris et al. 1997) or `strain_rate` (the paper's form; see "
                  "docs/architecture.md)",
       .bind = member<&CaseConfig::viscosity_model>()},
      {.section = "fluid", .name = "initial_packing", .type = T::Choice,
       .choices = {{"relaxed", long(InitialPacking::Relaxed)}, {"lattice", long(InitialPacking::Lattice)}},
       .meaning = "where the `[[fluid_block]]` particles start: `lattice` (the mesher's square lattice) or "
                  "`relaxed` (the lattice jittered, then shifted before the first step until the colour function's "
                  "gradient vanishes; its cost is printed; `--resume` takes the packing from the checkpoint). With the "
                  "cubic spline it does not give a still start, and in 3D it is worse than the lattice (a still "
                  "tank's speed grows with the disorder a start leaves); with `kernel = \"wendland_c2\"` and "
                  "`h_ratio = 1.4` it does (a still tank's largest speed 0.1 to 0.3 % of sqrt(gH)): see "
                  "docs/validation.md section 1",
       .bind = member<&CaseConfig::initial_packing>()},
      {.section = "wall", .name = "condition", .type = T::Choice,
       .choices = {{"free_slip", long(WallCondition::FreeSlip)}, {"no_slip", long(WallCondition::NoSlip)}},
       .meaning = "ghost velocity mirror: `free_slip` (v_t − v_n) or `no_slip` (−v_t − v_n)",
       .bind = member<&CaseConfig::wall>()},
      {.section = "wall", .name = "ghost_pressure", .type = T::Choice,
       .choices = {{"hydrostatic", long(GhostPressure::Hydrostatic)}, {"mirror", long(GhostPressure::Mirror)}},
       .meaning = "`hydrostatic` (Eq. 13 plus ρ g·(x_A − x_A'), clamped at zero: a wall never pulls) or `mirror` "
                  "(Eq. 13 as printed)",
       .bind = member<&CaseConfig::ghost_pressure>()},
      {.section = "wall", .name = "lj_r0_ratio", .range = kUnitOpenClosed,
       .meaning = "Lennard-Jones cut-off r0 = ratio × dx, Eq. (16)", .bind = member<&CaseConfig::lj_r0_ratio>()},
      {.section = "wall", .name = "lj_b0", .range = kNotNegative, .meaning = "B0 of Eq. (16)", .unit_doc = "m²/s²",
       .bind = member<&CaseConfig::lj_b0>()},
      {.section = "wall", .name = "lj_a", .meaning = "exponent a of Eq. (16)", .allowed_doc = "> `lj_b`",
       .bind = member<&CaseConfig::lj_a>()},
      {.section = "wall", .name = "lj_b",
       .check = KeyCheck{[](const CaseConfig& c) { return c.lj_a > c.lj_b && c.lj_b > 0; }, "lj_a",
                         "needs lj_a > lj_b > 0"},
       .meaning = "exponent b of Eq. (16)", .allowed_doc = "(0, `lj_a`)", .bind = member<&CaseConfig::lj_b>()},
  };
}

std::vector<CaseKey> solver_keys() {
  using T = KeyType;
  using Q = Quantity;
  return {
      {.section = "solver", .name = "start_time", .type = T::Quantity, .quantity = Q::Time,
       .meaning = "simulated start time", .bind = member<&CaseConfig::start_time>()},
      {.section = "solver", .name = "end_time", .type = T::Quantity, .quantity = Q::Time, .need = KeyNeed::Required,
       .check = KeyCheck{[](const CaseConfig& c) { return c.end_time > c.start_time; }, "",
                         "must be later than start_time"},
       .meaning = "simulated end time", .allowed_doc = "> `start_time`", .bind = member<&CaseConfig::end_time>()},
      {.section = "solver", .name = "output_interval", .type = T::Quantity, .quantity = Q::Time,
       .need = KeyNeed::Computed, .range = kPositive,
       .meaning = "time between snapshots (steps are shortened to land on them)", .default_doc = "(end − start)/50",
       .bind = member<&CaseConfig::output_interval>(),
       .fallback = [](const CaseConfig& c) -> KeyValue { return (c.end_time - c.start_time) / 50; }},
      {.section = "solver", .name = "cfl", .range = kUnitOpenClosed,
       .meaning = "Courant number on h / (c + max speed), c the largest local sound speed c0 (rho/rho0)^3 of Eq. (11), at least c0",
       .bind = member<&CaseConfig::cfl>()},
      {.section = "solver", .name = "artificial_viscosity_alpha", .meaning = "α_Π of Eq. (9)", .allowed_doc = "≥ 0",
       .bind = member<&CaseConfig::alpha_viscosity>()},
      {.section = "solver", .name = "artificial_viscosity_beta",
       .check = KeyCheck{[](const CaseConfig& c) { return !(c.alpha_viscosity < 0 || c.beta_viscosity < 0); },
                         "artificial_viscosity_alpha", "must not be negative"},
       .meaning = "β_Π of Eq. (9)", .allowed_doc = "≥ 0", .bind = member<&CaseConfig::beta_viscosity>()},
      {.section = "solver", .name = "artificial_viscosity_eta", .range = kPositive, .meaning = "η/h of Eq. (10)",
       .bind = member<&CaseConfig::eta_ratio>()},
      {.section = "solver", .name = "density_diffusion", .range = KeyRange{.lo = 0, .hi = 1},
       .meaning = "δ of Molteni & Colagrossi (2009); 0 = the paper's scheme alone",
       .bind = member<&CaseConfig::density_diffusion>()},
      {.section = "solver", .name = "shifting", .type = T::Choice,
       .choices = {{"none", long(ShiftingChoice::None)}, {"fickian", long(ShiftingChoice::Fickian)}},
       .meaning = "particle shifting after each drift: `none` (the paper's scheme) or `fickian` (Lind et al. 2012: "
                  "δr = −A h |v| dt ∇C, none at a free surface; see docs/architecture.md)",
       .bind = member<&CaseConfig::shifting>()},
      {.section = "solver", .name = "shifting_coefficient", .range = KeyRange{.lo = 0, .hi = 10},
       .meaning = "A of the Fickian shift (Skillen et al. 2013 use 1 to 6)",
       .bind = member<&CaseConfig::shifting_coefficient>()},
      {.section = "solver", .name = "pair_precision", .type = T::Choice,
       .choices = {{"double", long(PairPrecision::Double)}, {"mixed", long(PairPrecision::Mixed)}},
       .meaning = "precision of the pair terms of the rate loop: `double`, or `mixed`, experimental (float pair "
                  "terms from differences taken in double; sums, positions and time in double; 7 to 8 % faster than "
                  "`double` in 3D and 3 to 8 % in 2D on AVX2, docs/performance.md). `mixed` has not passed its "
                  "validation gate: two of seven draws of the seed fill stopped on the instability guard "
                  "(docs/seed-reproduction.md), and ladle-solve warns. On AVX-512 `mixed` is the slower, by 13 to 15 % "
                  "in 2D and 26 % in 3D (the 3D `double` loop is the span pair loop). The strain-rate viscosity's "
                  "loops are always double",
       .bind = member<&CaseConfig::pair_precision>()},
      {.section = "solver", .name = "tension_limit", .type = T::NumberOrNone,
       .range = KeyRange{.lo = 0, .hi = kInf, .hi_open = true, .message = "must be a number >= 0 or \"none\""},
       .meaning = "the largest tension the fluid holds, as a fraction of p0 = ρ0 c²/7 (Eq. (11) is floored at "
                  "−tension_limit · p0, and the density of Eq. (6) at the floor's: below it the liquid tears; "
                  "a bubble's pull on the metal is bounded by the same floor, Eq. (A6)); "
                  "`\"none\"` = all three unbounded. See docs/architecture.md",
       .allowed_doc = "≥ 0 or `\"none\"`", .bind = member<&CaseConfig::tension_limit>()},
      {.section = "solver", .name = "stop_fill_fraction", .range = kUnitOpenClosed,
       .meaning = "stop when fluid volume / cavity volume reaches this",
       .bind = member<&CaseConfig::stop_fill_fraction>()},
      {.section = "solver", .name = "periodic", .type = T::Axis,
       .choices = {{"none", -1}, {"x", 0}, {"y", 1}, {"z", 2}},
       .meaning = "a periodic axis (in run coordinates) or `none`; the period is the fluid lattice's extent, walls "
                  "across it are dropped",
       .bind = member<&CaseConfig::periodic_axis>()},
      {.section = "solver", .name = "threads", .type = T::Integer, .range = kNotNegative,
       .meaning = "OpenMP threads, 0 = all cores", .bind = member<&CaseConfig::threads>()},
      {.section = "solver", .name = "max_density_deviation", .range = kPositive,
       .meaning = "instability guard: stop when max abs(ρ − ρ0)/ρ0 exceeds it",
       .bind = member<&CaseConfig::max_density_deviation>()},
      {.section = "solver", .name = "min_time_step", .type = T::Quantity, .quantity = Q::Time,
       .meaning = "instability guard: stop when the step falls below it", .bind = member<&CaseConfig::min_time_step>()},
  };
}

std::vector<CaseKey> air_keys() {
  using T = KeyType;
  return {
      {.section = "air", .name = "model", .type = T::Choice,
       .choices = {{"bubbles", long(AirModelChoice::Bubbles)}, {"none", long(AirModelChoice::None)}},
       .meaning = "`bubbles`: every closed dry region of the cavity is a bubble whose air pushes back on the metal "
                  "(p V^κ = const); `none`: dry regions are vacuum and fill freely (for comparison)",
       .bind = nested<&CaseConfig::air, &AirSettings::model>()},
      {.section = "air", .name = "kappa", .range = KeyRange{.lo = 1, .hi = 1.67, .message = "must lie in [1, 1.67]"},
       .meaning = "exponent κ of p V^κ = const: 1.4 adiabatic (air), 1 isothermal",
       .bind = nested<&CaseConfig::air, &AirSettings::kappa>()},
      {.section = "air", .name = "period", .type = T::Integer,
       .range = KeyRange{.lo = 1, .message = "must be at least 1 (steps between detections)"},
       .meaning = "steps between two detections of the dry regions (labels, volumes, pressures)",
       .allowed_doc = "≥ 1",
       .bind = nested<&CaseConfig::air, &AirSettings::period>()},
      {.section = "air", .name = "atmospheric_pressure", .type = T::Quantity, .quantity = Quantity::Pressure,
       .range = kPositive, .meaning = "absolute pressure of vented air and of air when its bubble closes",
       .bind = nested<&CaseConfig::air, &AirSettings::atmospheric_pressure>()},
      {.section = "air", .name = "temperature", .type = T::Number, .range = kPositive,
       .meaning = "air temperature at closure: its density is p_atm / (R T), R = 287.05 J/(kg K)", .unit_doc = "K",
       .bind = nested<&CaseConfig::air, &AirSettings::temperature>()},
      {.section = "air", .name = "vent_discharge_coefficient",
       .range = KeyRange{.lo = 0, .hi = 1, .lo_open = true, .message = "must lie in (0, 1]"},
       .meaning = "C_d of the orifice flow through a `[[vent]]` with an `area` (0.61: a sharp-edged orifice)",
       .allowed_doc = "(0, 1]", .bind = nested<&CaseConfig::air, &AirSettings::discharge_coefficient>()},
  };
}

std::vector<CaseKey> thermal_keys() {
  using T = KeyType;
  using Q = Quantity;
  using N = KeyNeed;
  using S = ThermalSettings;
  constexpr std::string_view kMaterial = "the material's";
  auto temperature = [](std::string_view name, auto bind, auto fallback, std::string_view meaning,
                        std::string_view default_doc) {
    return CaseKey{.section = "thermal", .name = name, .type = T::Quantity, .quantity = Q::Temperature,
                   .need = N::Computed, .range = kAboveAbsoluteZero, .unit_required = true, .meaning = meaning,
                   .unit_doc = "temperature (`K`, `C` or `°C`, required)", .default_doc = default_doc, .bind = bind,
                   .fallback = fallback};
  };
  auto property = [&](std::string_view name, Quantity q, KeyRange range, auto bind, auto fallback,
                      std::string_view meaning) {
    return CaseKey{.section = "thermal", .name = name, .type = T::Quantity, .quantity = q, .need = N::Computed,
                   .range = range, .unit_required = true, .meaning = meaning, .default_doc = kMaterial,
                   .bind = bind, .fallback = fallback};
  };
  std::vector<CaseKey> keys = {
      {.section = "thermal", .name = "model", .type = T::Choice, .need = N::Computed,
       .choices = {{"none", long(ThermalModel::None)}, {"enthalpy", long(ThermalModel::Enthalpy)}},
       .check = KeyCheck{[](const CaseConfig& c) {
                           return !c.thermal.enabled() ||
                                  (c.viscosity_model == ViscosityModel::Morris && std::abs(c.eta_ratio - 0.1) < 1e-12);
                         },
                         "", "\"enthalpy\" needs [fluid] viscosity_model = \"morris\" and [solver] "
                             "artificial_viscosity_eta = 0.1 (its terms ride in the fused rate loop)"},
       .meaning = "`enthalpy`: each particle carries its specific enthalpy; heat conducts in the metal and leaves "
                  "it through the mold wall, the metal solidifies between liquidus and solidus and stops flowing "
                  "past `coherency` (docs/architecture.md, \"Hot metal\"); `none`: isothermal",
       .default_doc = "`enthalpy` for the metals, `none` for water", .bind = nested<&CaseConfig::thermal, &S::model>(),
       .fallback = from_material<&MaterialProperties::thermal>()},
      property("specific_heat", Q::SpecificHeat, kPositive, nested<&CaseConfig::thermal, &S::specific_heat>(),
               from_material<&MaterialProperties::specific_heat>(), "specific heat c, liquid and solid alike"),
      property("conductivity_liquid", Q::Conductivity, kPositive,
               nested<&CaseConfig::thermal, &S::conductivity_liquid>(),
               from_material<&MaterialProperties::conductivity_liquid>(), "thermal conductivity of the liquid"),
      property("conductivity_solid", Q::Conductivity, kPositive, nested<&CaseConfig::thermal, &S::conductivity_solid>(),
               from_material<&MaterialProperties::conductivity_solid>(),
               "thermal conductivity of the solid (the mush's is linear in the solid fraction)"),
      property("latent_heat", Q::SpecificEnergy, kNotNegative, nested<&CaseConfig::thermal, &S::latent_heat>(),
               from_material<&MaterialProperties::latent_heat>(), "latent heat of fusion L"),
      temperature("liquidus", nested<&CaseConfig::thermal, &S::liquidus>(),
                  from_material<&MaterialProperties::liquidus>(), "liquidus: the solid fraction is 0 above it",
                  kMaterial),
      temperature("solidus", nested<&CaseConfig::thermal, &S::solidus>(), from_material<&MaterialProperties::solidus>(),
                  "solidus: the solid fraction is 1 below it (equal to the liquidus: a pure metal)", kMaterial),
      {.section = "thermal", .name = "solid_fraction", .type = T::Schedule, .need = N::Computed,
       .meaning = "the solid fraction fs(T) as a table `[[\"600 C\", 0.3], …]`: temperatures increasing, fractions "
                  "from 1 (at or below the first) down to 0 (at or above the last), linear in between; the first "
                  "and last rows are the solidus and liquidus",
       .unit_doc = "temperature, —", .default_doc = "linear from the solidus to the liquidus"},
      {.section = "thermal", .name = "coherency", .need = N::Computed, .range = kUnitOpenClosed,
       .meaning = "solid fraction from which a particle is held fixed (it moves with the mold and still conducts); "
                  "below it the viscosity rises as μ (1 − fs/coherency)^(−2.5 coherency) (Krieger & Dougherty 1959), "
                  "at most 1000 μ",
       .default_doc = kMaterial, .bind = nested<&CaseConfig::thermal, &S::coherency>(),
       .fallback = from_material<&MaterialProperties::coherency>()},
      temperature("pour_temperature", nested<&CaseConfig::thermal, &S::pour_temperature>(),
                  from_material<&MaterialProperties::pour_temperature>(),
                  "temperature of the metal the gates let in (below the liquidus: a warning)", kMaterial),
      {.section = "thermal", .name = "pour_schedule", .type = T::Schedule, .need = N::Computed,
       .meaning = "pour temperature over time `[[time, temperature], …]`, linear in between, constant outside "
                  "(replaces `pour_temperature`)",
       .unit_doc = "time, temperature", .allowed_doc = "times increasing",
       .default_doc = "constant `pour_temperature`"},
      temperature("initial_temperature", nested<&CaseConfig::thermal, &S::initial_temperature>(),
                  [](const CaseConfig& c) -> KeyValue { return c.thermal.pour_temperature; },
                  "temperature of the `[[fluid_block]]` metal at the start", "`pour_temperature`"),
      {.section = "thermal", .name = "mold", .type = T::Choice,
       .choices = {{"fixed", long(MoldThermal::FixedTemperature)}, {"semi_infinite", long(MoldThermal::SemiInfinite)}},
       .meaning = "the mold behind each Type I particle: `fixed` at `mold_temperature`, or `semi_infinite`, a solid "
                  "of the `mold_*` properties that heats up where metal has lain long (a 1D column per particle)",
       .bind = nested<&CaseConfig::thermal, &S::mold_model>()},
      {.section = "thermal", .name = "mold_temperature", .type = T::Quantity, .quantity = Q::Temperature,
       .range = kAboveAbsoluteZero, .unit_required = true, .meaning = "the mold's initial temperature",
       .unit_doc = "temperature (`K`, `C` or `°C`, required)", .bind = nested<&CaseConfig::thermal, &S::mold_temperature>()},
      {.section = "thermal", .name = "heat_transfer_coefficient", .type = T::Quantity, .quantity = Q::HeatTransfer,
       .range = kPositive, .unit_required = true,
       .meaning = "h of the metal-mold interface: q = h (T_metal − T_mold) per unit of wetted wall",
       .bind = nested<&CaseConfig::thermal, &S::heat_transfer_coefficient>()},
      {.section = "thermal", .name = "mold_conductivity", .type = T::Quantity, .quantity = Q::Conductivity,
       .range = kPositive, .unit_required = true, .meaning = "the mold's conductivity (`semi_infinite`)",
       .bind = nested<&CaseConfig::thermal, &S::mold_conductivity>()},
      {.section = "thermal", .name = "mold_density", .type = T::Quantity, .quantity = Q::Density, .range = kPositive,
       .meaning = "the mold's density (`semi_infinite`)", .bind = nested<&CaseConfig::thermal, &S::mold_density>()},
      {.section = "thermal", .name = "mold_specific_heat", .type = T::Quantity, .quantity = Q::SpecificHeat,
       .range = kPositive, .unit_required = true, .meaning = "the mold's specific heat (`semi_infinite`)",
       .bind = nested<&CaseConfig::thermal, &S::mold_specific_heat>()},
  };
  // The solidus check sits on the solidus (read after the liquidus).
  for (auto& k : keys)
    if (k.name == "solidus")
      k.check = KeyCheck{[](const CaseConfig& c) { return c.thermal.solidus <= c.thermal.liquidus; }, "",
                         "lies above the liquidus"};
  return keys;
}

std::vector<CaseKey> output_keys() {
  using T = KeyType;
  using Q = Quantity;
  constexpr KeyRange kInterval{.lo = 0, .message = "must not be negative (0 turns it off)"};
  return {
      {.section = "checkpoint", .name = "wall_interval", .type = T::Quantity, .quantity = Q::Time, .range = kInterval,
       .meaning = "wall-clock time between checkpoints; 0 = none by wall clock",
       .bind = member<&CaseConfig::checkpoint_wall_interval>()},
      {.section = "checkpoint", .name = "time_interval", .type = T::Quantity, .quantity = Q::Time, .range = kInterval,
       .meaning = "simulated time between checkpoints; 0 = none by simulated time",
       .bind = member<&CaseConfig::checkpoint_time_interval>()},
      {.section = "parallel", .name = "balance", .type = T::Choice,
       .choices = {{"step_time", long(BalanceBy::StepTime)}, {"particle_count", long(BalanceBy::ParticleCount)}},
       .meaning = "with MPI ranks, how a rank's work is measured: `step_time` (its steps' wall time less the time it "
                  "waits for the others) or `particle_count` (own fluid and ghosts; the same decompositions on every "
                  "run, so `--resume` is bit-identical)",
       .bind = member<&CaseConfig::balance>()},
      {.section = "parallel", .name = "rebalance_threshold", .range = KeyRange{.lo = 0, .hi = 10},
       .meaning = "with MPI ranks, bisect again when the largest rank's work exceeds the mean by this fraction",
       .bind = member<&CaseConfig::rebalance_threshold>()},
      {.section = "parallel", .name = "rebalance_interval", .type = T::Integer, .range = KeyRange{.lo = 1},
       .meaning = "with MPI ranks, steps between the ranks' comparisons of their work",
       .bind = member<&CaseConfig::rebalance_interval>()},
      {.section = "post", .name = "critical_gate_velocity", .type = T::Quantity, .quantity = Q::Velocity,
       .meaning = "gate speeds above it are flagged (about 0.5 m/s for aluminium alloys, after Campbell)",
       .bind = member<&CaseConfig::critical_gate_velocity>()},
      {.section = "post", .name = "cold_shut_temperature", .type = T::Quantity, .quantity = Q::Temperature,
       .need = KeyNeed::Computed, .range = kAboveAbsoluteZero, .unit_required = true,
       .meaning = "with `[thermal]`: where two metal fronts meet with both below it, ladle-post reports a cold-shut "
                  "candidate",
       .unit_doc = "temperature (`K`, `C` or `°C`, required)", .default_doc = "`liquidus` + 10 K",
       .bind = member<&CaseConfig::cold_shut_temperature>(),
       .fallback = [](const CaseConfig& c) -> KeyValue { return c.thermal.liquidus + 10.0; }},
      {.section = "post", .name = "views", .type = T::Text,
       .meaning = "ladle-post's 3D pictures: the cameras besides the isometric one, comma-separated words of "
                  "top, bottom, front, back, left, right (up is against gravity); \"\" for none",
       .bind = member<&CaseConfig::post_views>()},
  };
}

/// [[gate]], [[vent]], [[fluid_block]]: read by hand (case_config.cpp), documented here.
std::vector<CaseKey> array_keys() {
  using T = KeyType;
  using Q = Quantity;
  using N = KeyNeed;
  std::vector<CaseKey> keys = {
      {.section = "gate", .name = "name", .type = T::Text, .need = N::Computed, .meaning = "gate name",
       .default_doc = "`gate0`, `gate1`, …"},
      {.section = "gate", .name = "centre", .type = T::Vector, .quantity = Q::Length, .need = N::Required,
       .meaning = "centre of the patch, CAD coordinates"},
      {.section = "gate", .name = "normal", .type = T::Vector, .need = N::Required,
       .meaning = "direction into the cavity (normalised)", .allowed_doc = "not zero"},
      {.section = "gate", .name = "shape", .type = T::Choice,
       .choices = {{"rectangle", long(GateShape::Rectangle)}, {"circle", long(GateShape::Circle)}},
       .meaning = "`rectangle` or `circle`",
       .fallback = [](const CaseConfig&) -> KeyValue { return long(Gate{}.shape); }},
      {.section = "gate", .name = "width", .type = T::Quantity, .quantity = Q::Length, .need = N::Required,
       .range = kPositive, .meaning = "rectangle side along `width_direction`",
       .default_doc = "required for rectangles"},
      {.section = "gate", .name = "length", .type = T::Quantity, .quantity = Q::Length, .need = N::Required,
       .range = kPositive, .meaning = "rectangle side along normal × width_direction",
       .default_doc = "required for rectangles"},
      {.section = "gate", .name = "width_direction", .type = T::Vector, .need = N::Computed,
       .meaning = "rectangles: in-plane direction of `width` (its part along the normal is dropped)",
       .allowed_doc = "not parallel to the normal", .default_doc = "x (or y if the normal is along x)"},
      {.section = "gate", .name = "diameter", .type = T::Quantity, .quantity = Q::Length, .need = N::Required,
       .range = kPositive, .meaning = "circle diameter", .default_doc = "required for circles"},
      {.section = "gate", .name = "velocity", .type = T::Quantity, .quantity = Q::Velocity, .need = N::Required,
       .range = KeyRange{.lo = 0, .lo_open = true, .message = "must be positive (metal flows into the cavity)"},
       .meaning = "constant normal speed", .default_doc = "one of the three"},
      {.section = "gate", .name = "flow_rate", .type = T::Quantity, .quantity = Q::FlowRate, .need = N::Required,
       .range = kPositive,
       .meaning = "constant flow rate, divided by the gate's open area (particles per layer × dx^(d−1))",
       .default_doc = "one of the three"},
      {.section = "gate", .name = "schedule", .type = T::Schedule, .need = N::Required,
       .meaning = "pour curve `[[time, velocity], …]`, linear in between, constant outside",
       .unit_doc = "time, velocity",
       .allowed_doc = "times increasing, velocities ≥ 0, not all zero", .default_doc = "one of the three"},
  };
  for (std::string_view section : {"vent", "fluid_block"}) {
    bool vent = section == "vent";
    keys.push_back({.section = section, .name = "name", .type = T::Text, .need = N::Computed,
                    .meaning = vent ? "vent name" : "block name",
                    .default_doc = vent ? "`vent0`, `vent1`, …" : "`block0`, `block1`, …"});
    keys.push_back({.section = section, .name = "min", .type = T::Vector, .quantity = Q::Length, .need = N::Required,
                    .meaning = "lowest corner of the box, CAD coordinates"});
    keys.push_back({.section = section, .name = "max", .type = T::Vector, .quantity = Q::Length, .need = N::Required,
                    .meaning = "highest corner of the box, CAD coordinates",
                    .allowed_doc = "> `min` in every coordinate"});
    if (vent)
      keys.push_back({.section = "vent", .name = "area", .type = T::Quantity, .quantity = Q::Area, .need = N::Computed,
                  .range = kPositive,
                  .meaning = "the vent's flow area: the air flows out (or in) through it as through an orifice, "
                             "choked past the critical pressure ratio, so a small vent holds pressure for a while "
                             "(docs/architecture.md, Eq. (A5)); in 2D its opening per metre of depth, a length",
                  .default_doc = "none: open, the air it touches is at the atmosphere's pressure"});
  }
  return keys;
}

std::vector<CaseKey> all_keys() {
  std::vector<CaseKey> keys;
  for (auto part : {case_and_mold_keys, material_keys, solver_keys, air_keys, thermal_keys, output_keys, array_keys})
    for (auto& k : part()) keys.push_back(std::move(k));
  return keys;
}

// ---- Documentation ----

std::string doc_number(double v) {
  std::string s = toml_number(v);
  auto e = s.find("e-0");
  if (e == std::string::npos) e = s.find("e+0");
  if (e != std::string::npos) s.erase(e + 2, 1);  // 1e-09 -> 1e-9
  return s;
}

std::string quantity_doc(Quantity q) {
  switch (q) {
    case Quantity::Length: return "length";
    case Quantity::Time: return "time";
    case Quantity::Velocity: return "velocity";
    case Quantity::Density: return "density";
    case Quantity::Viscosity: return "viscosity";
    case Quantity::Acceleration: return "acceleration";
    case Quantity::FlowRate: return "flow rate";
    case Quantity::Pressure: return "pressure";
    case Quantity::Area: return "area";
    case Quantity::Temperature: return "temperature";
    case Quantity::SpecificHeat: return "specific heat";
    case Quantity::Conductivity: return "conductivity";
    case Quantity::HeatTransfer: return "heat transfer coefficient";
    case Quantity::SpecificEnergy: return "specific energy";
    case Quantity::Dimensionless: return "—";
  }
  return "—";
}

std::string unit_column(const CaseKey& k) {
  if (!k.unit_doc.empty()) return std::string(k.unit_doc);
  if (k.type == KeyType::Path) return "path";
  if (k.type == KeyType::Quantity || k.type == KeyType::QuantityOrAuto || k.type == KeyType::Vector)
    return quantity_doc(k.quantity);
  return "—";
}

std::string allowed_column(const CaseKey& k) {
  if (!k.allowed_doc.empty()) return std::string(k.allowed_doc);
  std::string s;
  for (const auto& c : k.choices) s += (s.empty() ? "`" : ", `") + std::string(c.word) + "`";
  if (k.range) s += k.range->doc();
  return s;
}

std::string default_column(const CaseKey& k) {
  if (!k.default_doc.empty()) return std::string(k.default_doc);
  if (k.need == KeyNeed::Required) return "required";
  auto v = k.default_value(CaseConfig{});
  if (!v) throw std::logic_error("case key " + std::string(k.section) + "." + std::string(k.name) + " has no default");
  const bool auto_default = k.type == KeyType::QuantityOrAuto && std::get<Real>(*v) == kAutoValue;
  if (auto_default) return "`\"auto\"`";
  std::string unit =
      (k.type == KeyType::Quantity || k.type == KeyType::QuantityOrAuto || k.type == KeyType::Vector) ? si_unit(k.quantity) : "";
  std::string text;
  if (const Real* r = std::get_if<Real>(&*v))
    text = (k.type == KeyType::NumberOrNone && std::isinf(*r)) ? "\"none\"" : doc_number(*r);
  else if (const Vec3* p = std::get_if<Vec3>(&*v))
    text = "[" + doc_number(p->x()) + ", " + doc_number(p->y()) + ", " + doc_number(p->z()) + "]";
  else if (const long* n = std::get_if<long>(&*v))
    text = (k.type == KeyType::Choice || k.type == KeyType::Axis) ? std::string(k.word(*n)) : std::to_string(*n);
  else text = std::get<std::string>(*v);
  return "`" + text + (unit.empty() ? "" : " " + unit) + "`";
}

}  // namespace

std::string KeyRange::error() const {
  if (!message.empty()) return std::string(message);
  if (lo == 0 && hi == kInf && !hi_open) return lo_open ? "must be positive" : "must not be negative";
  return "must lie in " + doc();
}

std::string KeyRange::doc() const {
  if (lo == 0 && hi == kInf && !hi_open) return lo_open ? "> 0" : "≥ 0";
  return (lo_open ? "(" : "[") + doc_number(lo) + ", " + doc_number(hi) + (hi_open ? ")" : "]");
}

std::optional<KeyValue> CaseKey::default_value(const CaseConfig& read_so_far) const {
  if (need == KeyNeed::Required) return std::nullopt;
  if (fallback) return fallback(read_so_far);
  if (need == KeyNeed::Computed || !bound()) return std::nullopt;
  static const CaseConfig defaults;
  return bind.get(defaults);
}

std::string_view CaseKey::word(long value) const {
  for (const auto& c : choices)
    if (c.value == value) return c.word;
  throw std::logic_error("case key " + std::string(name) + ": no word for value " + std::to_string(value));
}

std::string CaseKey::toml(const KeyValue& v) const {
  auto quoted = [](std::string_view s) { return "\"" + std::string(s) + "\""; };
  auto scalar = [&](Real x) {
    if (quantity == Quantity::Length) return quoted(toml_number(x) + " m");
    return unit_required ? quoted(toml_number(x) + " " + si_unit(quantity)) : toml_number(x);
  };
  switch (type) {
    case KeyType::Choice:
    case KeyType::Axis: return quoted(word(std::get<long>(v)));
    case KeyType::Integer: return std::to_string(std::get<long>(v));
    case KeyType::NumberOrNone: return std::isinf(std::get<Real>(v)) ? quoted("none") : toml_number(std::get<Real>(v));
    case KeyType::QuantityOrAuto: return std::get<Real>(v) == kAutoValue ? quoted("auto") : scalar(std::get<Real>(v));
    case KeyType::Number:
    case KeyType::Quantity: return scalar(std::get<Real>(v));
    case KeyType::Vector: {
      const Vec3& p = std::get<Vec3>(v);
      return "[" + scalar(p.x()) + ", " + scalar(p.y()) + ", " + scalar(p.z()) + "]";
    }
    case KeyType::Text:
    case KeyType::Path:
    case KeyType::LengthUnit: return quoted(std::get<std::string>(v));
    case KeyType::Schedule: break;
  }
  throw std::logic_error("case key " + std::string(name) + " is written by hand");
}

std::span<const CaseKey> case_keys() {
  static const std::vector<CaseKey> keys = all_keys();
  return keys;
}

const CaseKey& case_key(std::string_view section, std::string_view name) {
  for (const auto& k : case_keys())
    if (k.section == section && k.name == name) return k;
  throw std::logic_error("no case key " + std::string(section) + "." + std::string(name));
}

std::vector<std::string_view> case_key_sections() {
  std::vector<std::string_view> sections;
  for (const auto& k : case_keys())
    if (sections.empty() || sections.back() != k.section) sections.push_back(k.section);
  return sections;
}

bool is_array_section(std::string_view section) {
  return section == "gate" || section == "vent" || section == "fluid_block";
}

std::string toml_number(double v) {
  std::ostringstream o;
  o.precision(12);
  o << v;
  return o.str();
}

std::string case_keys_markdown(std::string_view section) {
  std::string md = "| key | meaning | unit | allowed | default |\n|---|---|---|---|---|\n";
  for (const auto& k : case_keys()) {
    if (k.section != section) continue;
    md += "| `" + std::string(k.name) + "` | " + std::string(k.meaning) + " | " + unit_column(k) + " | " +
          allowed_column(k) + " | " + default_column(k) + " |\n";
  }
  return md;
}

std::string with_case_key_tables(std::string_view doc) {
  static constexpr std::string_view kOpen = "<!-- keys:", kOpenEnd = " -->\n", kClose = "<!-- /keys -->";
  std::string out;
  size_t at = 0;
  for (size_t open; (open = doc.find(kOpen, at)) != std::string_view::npos;) {
    size_t name_end = doc.find(kOpenEnd, open);
    if (name_end == std::string_view::npos) throw std::runtime_error("unterminated " + std::string(kOpen) + " marker");
    std::string_view section = doc.substr(open + kOpen.size(), name_end - open - kOpen.size());
    size_t close = doc.find(kClose, name_end);
    if (close == std::string_view::npos)
      throw std::runtime_error("keys block '" + std::string(section) + "' is not closed");
    auto sections = case_key_sections();
    if (std::find(sections.begin(), sections.end(), section) == sections.end())
      throw std::runtime_error("keys block for an unknown section '" + std::string(section) + "'");
    out += doc.substr(at, name_end + kOpenEnd.size() - at);
    out += case_keys_markdown(section);
    at = close;
  }
  out += doc.substr(at);
  return out;
}

}  // namespace ladle
