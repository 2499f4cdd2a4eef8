// SPDX-License-Identifier: MIT
#include "ladle/core/units.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <string>

namespace ladle {
namespace {

struct UnitTable {
  Quantity q;
  std::map<std::string, double, std::less<>> scale;
};

const UnitTable& table(Quantity q) {
  static const UnitTable tables[] = {
      {Quantity::Length, {{"m", 1.0}, {"cm", 1e-2}, {"mm", 1e-3}, {"um", 1e-6}, {"in", 0.0254}}},
      {Quantity::Time, {{"s", 1.0}, {"ms", 1e-3}, {"min", 60.0}}},
      {Quantity::Velocity, {{"m/s", 1.0}, {"cm/s", 1e-2}, {"mm/s", 1e-3}}},
      {Quantity::Density, {{"kg/m3", 1.0}, {"g/cm3", 1e3}}},
      {Quantity::Viscosity, {{"Pa s", 1.0}, {"Pa.s", 1.0}, {"mPa s", 1e-3}, {"mPa.s", 1e-3}, {"cP", 1e-3}}},
      {Quantity::Acceleration, {{"m/s2", 1.0}, {"m/s^2", 1.0}, {"mm/s2", 1e-3}, {"g", 9.80665}}},
      // 3D flow rates in volume per time; 2D runs take area per time (per unit depth).
      {Quantity::FlowRate, {{"m3/s", 1.0}, {"l/s", 1e-3}, {"cm3/s", 1e-6}, {"mm3/s", 1e-9},
                            {"m2/s", 1.0}, {"cm2/s", 1e-4}, {"mm2/s", 1e-6}}},
      {Quantity::Pressure, {{"Pa", 1.0}, {"kPa", 1e3}, {"MPa", 1e6}, {"bar", 1e5}}},
      // 3D openings as areas; 2D runs take an opening per unit depth, a length.
      {Quantity::Area, {{"m2", 1.0}, {"cm2", 1e-4}, {"mm2", 1e-6}, {"m", 1.0}, {"cm", 1e-2}, {"mm", 1e-3}}},
      {Quantity::Dimensionless, {{"", 1.0}}},
  };
  for (const auto& t : tables)
    if (t.q == q) return t;
  return tables[0];
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string si_unit(Quantity q) {
  switch (q) {
    case Quantity::Length: return "m";
    case Quantity::Time: return "s";
    case Quantity::Velocity: return "m/s";
    case Quantity::Density: return "kg/m3";
    case Quantity::Viscosity: return "Pa s";
    case Quantity::Acceleration: return "m/s2";
    case Quantity::FlowRate: return "m3/s (3D) or m2/s (2D)";
    case Quantity::Pressure: return "Pa";
    case Quantity::Area: return "m2 (3D) or m (2D)";
    case Quantity::Dimensionless: return "";
  }
  return "";
}

std::optional<double> parse_quantity(std::string_view text, Quantity q, std::string* why) {
  std::string_view s = trim(text);
  double value = 0.0;
  const char* first = s.data();
  const char* last = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr == first) {
    if (why) *why = "'" + std::string(text) + "' does not start with a number";
    return std::nullopt;
  }
  if (!std::isfinite(value)) {
    if (why) *why = "'" + std::string(text) + "' is not a finite number";
    return std::nullopt;
  }
  std::string_view unit = trim(std::string_view(ptr, static_cast<size_t>(last - ptr)));
  const auto& t = table(q);
  auto it = t.scale.find(unit);
  if (it == t.scale.end()) {
    if (why) {
      std::string known;
      for (const auto& [name, _] : t.scale) known += (known.empty() ? "" : ", ") + name;
      *why = "unknown unit '" + std::string(unit) + "' (known: " + known + ")";
    }
    return std::nullopt;
  }
  return value * it->second;
}

std::optional<double> length_unit_scale(std::string_view unit) {
  const auto& t = table(Quantity::Length);
  auto it = t.scale.find(trim(unit));
  if (it == t.scale.end()) return std::nullopt;
  return it->second;
}

}  // namespace ladle
