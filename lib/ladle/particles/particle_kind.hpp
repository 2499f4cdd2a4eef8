// SPDX-License-Identifier: MIT
#pragma once
/// Particle kinds as stored in files (`kind` field) and in the ParticleStore.
#include <cstdint>
#include <string_view>

namespace ladle {

enum class ParticleKind : std::uint8_t {
  Fluid = 0,  ///< SPH fluid
  Wall = 1,   ///< Type I: on the mold surface at dx/2 spacing, Lennard-Jones repulsion, Eq. (16)
  Ghost = 2,  ///< Type II: lattice points inside the mold, values from detecting points, Eqs. (13)-(15)
  Inlet = 3,  ///< moving inlet layers behind a gate plane (section 2.4)
};

constexpr std::string_view kind_name(ParticleKind k) {
  switch (k) {
    case ParticleKind::Fluid: return "fluid";
    case ParticleKind::Wall: return "wall";
    case ParticleKind::Ghost: return "ghost";
    case ParticleKind::Inlet: return "inlet";
  }
  return "?";
}

}  // namespace ladle
