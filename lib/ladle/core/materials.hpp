// SPDX-License-Identifier: MIT
#pragma once
/// The metals a case names by [fluid] material, with the values every one of their keys takes
/// when the case does not give it. docs/case-format.md ("Materials") cites where each value
/// comes from; a case overrides any of them, with its unit.
#include <span>
#include <string_view>

#include "ladle/core/case_types.hpp"

namespace ladle {

struct MaterialProperties {
  MaterialPreset preset = MaterialPreset::Water;
  std::string_view word{};            ///< the case file's word: "water", "A356", "cast_iron"
  Real density = 1000.0;              ///< kg/m3, of the liquid near its pouring temperature
  Real viscosity = 1e-3;              ///< Pa s, of the liquid
  ThermalModel thermal = ThermalModel::None;  ///< the energy equation, on for the metals
  Real specific_heat = 4182.0;        ///< J/(kg K)
  Real conductivity_liquid = 0.6;     ///< W/(m K)
  Real conductivity_solid = 2.2;      ///< W/(m K)
  Real latent_heat = 334e3;           ///< J/kg
  Real liquidus = 273.15;             ///< K
  Real solidus = 273.15;              ///< K
  Real coherency = 0.5;               ///< solid fraction from which the metal stops flowing
  Real pour_temperature = 293.15;     ///< K, a usual pouring temperature
};

/// Every preset, water first (the default material).
std::span<const MaterialProperties> material_presets();
const MaterialProperties& material_properties(MaterialPreset preset);
/// The metal's own values into `t` (the energy equation's model, specific heat, conductivities,
/// latent heat, liquidus, solidus, coherency), for settings built in code (the benchmark, the
/// tests); the mold, the temperatures and the pour are left as they are.
void set_metal(ThermalSettings& t, const MaterialProperties& m);

}  // namespace ladle
