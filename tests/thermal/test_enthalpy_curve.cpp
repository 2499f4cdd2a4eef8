// SPDX-License-Identifier: MIT
// The enthalpy method's curve, Eqs. (T1), (T2): H(T) and its inverse over the solid, the mush
// and the liquid, a pure metal's latent heat at one temperature, a table fs(T).
#include <gtest/gtest.h>

#include "ladle/core/materials.hpp"
#include "ladle/thermal/enthalpy_curve.hpp"

using namespace ladle;

namespace {
ThermalSettings a356() {
  ThermalSettings t;
  set_metal(t, material_properties(MaterialPreset::A356));
  return t;
}
}  // namespace

TEST(EnthalpyCurve, InvertsEveryRangeAndHoldsTheLatentHeat) {
  const ThermalSettings t = a356();
  const EnthalpyCurve curve(t, 1.3e-3);
  for (double temp = 300.0; temp < 1200.0; temp += 7.3) {
    Real back, fs;
    curve.state(curve.enthalpy(temp), back, fs);
    EXPECT_NEAR(back, temp, 1e-9 * temp);
    const double expected_fs = std::clamp((t.liquidus - temp) / (t.liquidus - t.solidus), 0.0, 1.0);
    EXPECT_NEAR(fs, expected_fs, 1e-12) << temp;
  }
  // From solidus to liquidus the metal takes up c dT plus its whole latent heat.
  EXPECT_NEAR(curve.enthalpy(t.liquidus) - curve.enthalpy(t.solidus),
              t.specific_heat * (t.liquidus - t.solidus) + t.latent_heat, 1e-6);
  // Conductivity and viscosity of the mush: linear, and Krieger-Dougherty up to the cap.
  EXPECT_DOUBLE_EQ(curve.conductivity(0.25), 0.75 * t.conductivity_liquid + 0.25 * t.conductivity_solid);
  EXPECT_DOUBLE_EQ(curve.viscosity(0.0), 1.3e-3);
  EXPECT_NEAR(curve.viscosity(0.25), 1.3e-3 * std::pow(0.5, -1.25), 1e-15);
  EXPECT_DOUBLE_EQ(curve.viscosity(0.6), EnthalpyCurve::kMaxViscosityRatio * 1.3e-3);
  EXPECT_FALSE(curve.held(0.49));
  EXPECT_TRUE(curve.held(0.5));
}

TEST(EnthalpyCurve, PureMetalFreezesAtOneTemperature) {
  ThermalSettings t = a356();
  t.solidus = t.liquidus = 933.47;  // aluminium
  const EnthalpyCurve curve(t, 1e-3);
  const double h_solid = t.specific_heat * t.liquidus;
  EXPECT_DOUBLE_EQ(curve.enthalpy(t.liquidus), h_solid + t.latent_heat);  // at the melting point: liquid
  for (double share : {0.0, 0.3, 0.7, 1.0}) {
    Real temp, fs;
    curve.state(h_solid + share * t.latent_heat, temp, fs);
    EXPECT_DOUBLE_EQ(temp, t.liquidus);
    EXPECT_NEAR(fs, 1.0 - share, 1e-12);
  }
}

TEST(EnthalpyCurve, FollowsATableOfTheSolidFraction) {
  ThermalSettings t = a356();
  t.solid_fraction_table = {{830.0, 1.0}, {850.0, 0.5}, {886.0, 0.0}};
  const EnthalpyCurve curve(t, 1e-3);
  EXPECT_NEAR(curve.solid_fraction(curve.enthalpy(840.0)), 0.75, 1e-12);
  EXPECT_NEAR(curve.solid_fraction(curve.enthalpy(868.0)), 0.25, 1e-12);
  EXPECT_NEAR(curve.temperature(curve.enthalpy(868.0)), 868.0, 1e-9);
}
