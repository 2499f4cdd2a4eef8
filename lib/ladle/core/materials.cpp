// SPDX-License-Identifier: MIT
#include "ladle/core/materials.hpp"

#include <stdexcept>
#include <vector>

namespace ladle {

std::span<const MaterialProperties> material_presets() {
  constexpr Real kC = 273.15;  // 0 degC in K
  // Sources: docs/case-format.md, "Materials".
  static const std::vector<MaterialProperties> presets = {
      {.preset = MaterialPreset::Water, .word = "water", .density = 1000.0, .viscosity = 1.0e-3,
       .thermal = ThermalModel::None, .specific_heat = 4182.0, .conductivity_liquid = 0.598,
       .conductivity_solid = 2.22, .latent_heat = 333.6e3, .liquidus = kC, .solidus = kC, .coherency = 0.5,
       .pour_temperature = kC + 20.0},
      {.preset = MaterialPreset::A356, .word = "A356", .density = 2400.0, .viscosity = 1.3e-3,
       .thermal = ThermalModel::Enthalpy, .specific_heat = 963.0, .conductivity_liquid = 80.0,
       .conductivity_solid = 151.0, .latent_heat = 389e3, .liquidus = kC + 613.0, .solidus = kC + 557.0,
       .coherency = 0.5, .pour_temperature = kC + 700.0},
      {.preset = MaterialPreset::CastIron, .word = "cast_iron", .density = 6700.0, .viscosity = 6.0e-3,
       .thermal = ThermalModel::Enthalpy, .specific_heat = 750.0, .conductivity_liquid = 30.0,
       .conductivity_solid = 46.0, .latent_heat = 270e3, .liquidus = kC + 1230.0, .solidus = kC + 1150.0,
       .coherency = 0.5, .pour_temperature = kC + 1400.0},
  };
  return presets;
}

const MaterialProperties& material_properties(MaterialPreset preset) {
  for (const auto& m : material_presets())
    if (m.preset == preset) return m;
  throw std::logic_error("no material preset " + std::to_string(int(preset)));
}

void set_metal(ThermalSettings& t, const MaterialProperties& m) {
  t.model = m.thermal;
  t.specific_heat = m.specific_heat;
  t.conductivity_liquid = m.conductivity_liquid;
  t.conductivity_solid = m.conductivity_solid;
  t.latent_heat = m.latent_heat;
  t.liquidus = m.liquidus;
  t.solidus = m.solidus;
  t.coherency = m.coherency;
}

}  // namespace ladle
