// SPDX-License-Identifier: MIT
#include "ladle/io/case_config.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "ladle/core/error.hpp"
#include "ladle/core/units.hpp"

namespace ladle {
namespace {

/// Walks one TOML table, remembering which keys were read so the rest can be reported.
class Section {
 public:
  Section(const toml::table* table, std::string path, const std::string& file, Real length_scale)
      : table_(table), path_(std::move(path)), file_(file), length_scale_(length_scale) {}

  bool has(const std::string& key) const { return table_ && table_->contains(key); }

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    const toml::node* n = table_ ? table_->get(key) : nullptr;
    std::string place = key.empty() ? path_ : (path_.empty() ? key : path_ + "." + key);
    if (n && n->source().begin.line > 0) place += " (line " + std::to_string(n->source().begin.line) + ")";
    throw InputError(file_, place, problem);
  }

  const toml::node* node(const std::string& key) {
    used_.insert(key);
    return table_ ? table_->get(key) : nullptr;
  }

  std::string string(const std::string& key, std::optional<std::string> fallback = std::nullopt) {
    const toml::node* n = node(key);
    if (!n) {
      if (fallback) return *fallback;
      fail(key, "is required");
    }
    if (auto s = n->value<std::string>()) return *s;
    fail(key, "must be a string");
  }

  /// A string that must be one of `choices`.
  std::string choice(const std::string& key, const std::vector<std::string>& choices, const std::string& fallback) {
    std::string s = string(key, fallback);
    if (std::find(choices.begin(), choices.end(), s) == choices.end()) {
      std::string list;
      for (const auto& c : choices) list += (list.empty() ? "'" : ", '") + c + "'";
      fail(key, "'" + s + "' is not one of " + list);
    }
    return s;
  }

  Real number(const std::string& key, std::optional<Real> fallback = std::nullopt) {
    const toml::node* n = node(key);
    if (!n) {
      if (fallback) return *fallback;
      fail(key, "is required");
    }
    if (auto v = n->value<double>()) {
      if (!std::isfinite(*v)) fail(key, "must be finite");
      return *v;
    }
    fail(key, "must be a number");
  }

  long integer(const std::string& key, std::optional<long> fallback = std::nullopt) {
    const toml::node* n = node(key);
    if (!n) {
      if (fallback) return *fallback;
      fail(key, "is required");
    }
    if (n->is_integer()) return static_cast<long>(*n->value<int64_t>());
    fail(key, "must be an integer");
  }

  /// A physical quantity: a bare number is SI (lengths: the mold's units), a string carries its unit.
  Real quantity_of(const toml::node* n, Quantity q, const std::string& key) {
    if (n->is_number()) {
      double v = *n->value<double>();
      if (!std::isfinite(v)) fail(key, "must be finite");
      return q == Quantity::Length ? v * length_scale_ : v;
    }
    if (auto s = n->value<std::string>()) {
      std::string why;
      auto v = parse_quantity(*s, q, &why);
      if (!v) fail(key, why);
      return *v;
    }
    fail(key, "must be a number or a string with a unit (" + si_unit(q) + ")");
  }

  Real quantity(const std::string& key, Quantity q, std::optional<Real> fallback = std::nullopt) {
    const toml::node* n = node(key);
    if (!n) {
      if (fallback) return *fallback;
      fail(key, "is required");
    }
    return quantity_of(n, q, key);
  }

  Vec3 vector(const std::string& key, Quantity q, std::optional<Vec3> fallback = std::nullopt) {
    const toml::node* n = node(key);
    if (!n) {
      if (fallback) return *fallback;
      fail(key, "is required");
    }
    const toml::array* a = n->as_array();
    if (!a || a->size() != 3) fail(key, "must be an array of three values [x, y, z]");
    Vec3 v;
    for (int k = 0; k < 3; ++k) v[k] = quantity_of(a->get(static_cast<size_t>(k)), q, key);
    return v;
  }

  const toml::table* table() const { return table_; }
  const std::string& path() const { return path_; }

  /// Every key not read is an error: misspelt keys must not be silently ignored.
  void finish() const {
    if (!table_) return;
    for (const auto& [k, v] : *table_) {
      std::string key(k.str());
      if (!used_.count(key)) {
        std::string place = path_.empty() ? key : path_ + "." + key;
        if (v.source().begin.line > 0) place += " (line " + std::to_string(v.source().begin.line) + ")";
        throw InputError(file_, place, "unknown key");
      }
    }
  }

  void set_length_scale(Real s) { length_scale_ = s; }

 private:
  const toml::table* table_;
  std::string path_;
  const std::string& file_;
  Real length_scale_;
  std::set<std::string> used_;
};

int axis_from_name(Section& s, const std::string& key, const std::string& name, bool allow_none) {
  if (name == "x") return 0;
  if (name == "y") return 1;
  if (name == "z") return 2;
  if (allow_none && name == "none") return -1;
  s.fail(key, "'" + name + "' must be " + std::string(allow_none ? "'none', " : "") + "'x', 'y' or 'z'");
}

FlowSchedule read_schedule(Section& g) {
  FlowSchedule s;
  int given = int(g.has("velocity")) + int(g.has("flow_rate")) + int(g.has("schedule"));
  if (given != 1) g.fail("", "give exactly one of 'velocity', 'flow_rate' or 'schedule'");
  if (g.has("velocity")) {
    s.kind = ScheduleKind::Velocity;
    s.velocity = g.quantity("velocity", Quantity::Velocity);
    if (!(s.velocity > 0)) g.fail("velocity", "must be positive (metal flows into the cavity)");
  } else if (g.has("flow_rate")) {
    s.kind = ScheduleKind::FlowRate;
    s.flow_rate = g.quantity("flow_rate", Quantity::FlowRate);
    if (!(s.flow_rate > 0)) g.fail("flow_rate", "must be positive");
  } else {
    s.kind = ScheduleKind::Table;
    const toml::array* rows = g.node("schedule")->as_array();
    if (!rows || rows->empty()) g.fail("schedule", "must be an array of [time, velocity] pairs");
    Real last_t = -1;
    for (const auto& row : *rows) {
      const toml::array* r = row.as_array();
      if (!r || r->size() != 2) g.fail("schedule", "each entry must be [time, velocity]");
      Real t = g.quantity_of(r->get(0), Quantity::Time, "schedule");
      Real v = g.quantity_of(r->get(1), Quantity::Velocity, "schedule");
      if (t <= last_t) g.fail("schedule", "times must increase");
      if (v < 0) g.fail("schedule", "velocities must not be negative");
      s.table.emplace_back(t, v);
      last_t = t;
    }
    bool any_flow = std::any_of(s.table.begin(), s.table.end(), [](auto& p) { return p.second > 0; });
    if (!any_flow) g.fail("schedule", "every velocity is zero: the gate never pours");
  }
  return s;
}

void read_box(Section& s, Vec3& lo, Vec3& hi) {
  lo = s.vector("min", Quantity::Length);
  hi = s.vector("max", Quantity::Length);
  for (int k = 0; k < 3; ++k)
    if (!(hi[k] > lo[k])) s.fail("max", "must exceed 'min' in every coordinate");
}

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(12);
  o << v;
  return o.str();
}

}  // namespace

Real FlowSchedule::speed(Real t, Real gate_area) const {
  switch (kind) {
    case ScheduleKind::Velocity: return velocity;
    case ScheduleKind::FlowRate: return gate_area > 0 ? flow_rate / gate_area : 0.0;
    case ScheduleKind::Table: {
      if (t <= table.front().first) return table.front().second;
      if (t >= table.back().first) return table.back().second;
      for (size_t k = 1; k < table.size(); ++k)
        if (t <= table[k].first) {
          auto [t0, v0] = table[k - 1];
          auto [t1, v1] = table[k];
          return v0 + (v1 - v0) * (t - t0) / (t1 - t0);
        }
      return table.back().second;
    }
  }
  return 0.0;
}

Real FlowSchedule::distance(Real t, Real gate_area) const {
  if (kind != ScheduleKind::Table) return speed(0, gate_area) * t;
  // Piecewise-linear velocity: exact trapezoids, constant extension at both ends.
  Real d = 0.0;
  Real prev_t = 0.0;
  Real prev_v = speed(0.0, gate_area);
  std::vector<Real> knots;
  for (auto& [tk, _] : table)
    if (tk > 0 && tk < t) knots.push_back(tk);
  knots.push_back(t);
  for (Real tk : knots) {
    Real vk = speed(tk, gate_area);
    d += 0.5 * (prev_v + vk) * (tk - prev_t);
    prev_t = tk;
    prev_v = vk;
  }
  return d;
}

CaseConfig parse_case(const std::string& text, const std::string& name, const std::filesystem::path& base_dir) {
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    // toml++ says "Error while parsing key-value pair: ...": the program's own prefix already
    // says error, so keep what follows the first ": ".
    std::string what(e.description());
    if (what.rfind("Error while parsing ", 0) == 0 && what.find(": ") != std::string::npos)
      what = what.substr(what.find(": ") + 2);
    throw InputError(name,
                     "line " + std::to_string(e.source().begin.line) + ", column " + std::to_string(e.source().begin.column),
                     what);
  }
  CaseConfig c;
  c.case_file = name;
  auto resolve = [&](const std::string& p) {
    std::filesystem::path path(p);
    return (path.is_absolute() ? path : base_dir / path).lexically_normal();
  };
  auto sub = [&](const std::string& key) -> const toml::table* {
    const toml::node* n = root.get(key);
    if (!n) return nullptr;
    if (!n->is_table()) throw InputError(name, key, "must be a table [" + key + "]");
    return n->as_table();
  };

  // [mold] first: its units give bare lengths everywhere else their meaning.
  Section mold(sub("mold"), "mold", name, 1e-3);
  if (!mold.table()) throw InputError(name, "[mold]", "section is required");
  {
    std::string units = mold.string("units", "mm");
    auto scale = length_unit_scale(units);
    if (!scale) mold.fail("units", "unknown length unit '" + units + "' (m, cm, mm, um, in)");
    c.mold_unit_scale = *scale;
    c.mold_units = units;
    mold.set_length_scale(c.mold_unit_scale);
    c.mold_file = resolve(mold.string("file"));
  }
  const Real L = c.mold_unit_scale;

  Section cs(sub("case"), "case", name, L);
  if (!cs.table()) throw InputError(name, "[case]", "section is required");
  c.name = cs.string("name", std::filesystem::path(name).stem().string());
  c.dimension = static_cast<int>(cs.integer("dimension"));
  if (c.dimension != 2 && c.dimension != 3) cs.fail("dimension", "must be 2 or 3");
  c.output_dir = resolve(cs.string("output"));
  cs.finish();

  if (c.dimension == 2) {
    SlicePlane sp;
    sp.normal_axis = axis_from_name(mold, "slice_normal", mold.string("slice_normal", "z"), false);
    if (!mold.has("slice_offset")) mold.fail("slice_offset", "is required when dimension = 2");
    sp.offset = mold.quantity("slice_offset", Quantity::Length);
    c.slice = sp;
  } else if (mold.has("slice_normal") || mold.has("slice_offset")) {
    mold.fail(mold.has("slice_normal") ? "slice_normal" : "slice_offset", "only allowed when dimension = 2");
  }
  mold.finish();

  Section pt(sub("particles"), "particles", name, L);
  if (!pt.table()) throw InputError(name, "[particles]", "section is required");
  c.dx = pt.quantity("dx", Quantity::Length);
  if (!(c.dx > 0)) pt.fail("dx", "must be positive");
  c.h_ratio = pt.number("h_ratio", 1.3);
  if (!(c.h_ratio >= 1.0 && c.h_ratio <= 3.0)) pt.fail("h_ratio", "must lie in [1, 3]");
  c.kernel = pt.choice("kernel", {"cubic_spline", "wendland_c2"}, "cubic_spline") == "cubic_spline"
                 ? KernelChoice::CubicSpline
                 : KernelChoice::WendlandC2;
  pt.finish();

  Section fl(sub("fluid"), "fluid", name, L);
  c.density = fl.quantity("density", Quantity::Density, 1000.0);
  if (!(c.density > 0)) fl.fail("density", "must be positive");
  c.viscosity = fl.quantity("viscosity", Quantity::Viscosity, 1.0e-3);
  if (!(c.viscosity >= 0)) fl.fail("viscosity", "must not be negative");
  c.sound_speed = fl.quantity("sound_speed", Quantity::Velocity, 40.0);
  if (!(c.sound_speed > 0)) fl.fail("sound_speed", "must be positive");
  c.gravity = fl.vector("gravity", Quantity::Acceleration, Vec3(0, 0, -9.81));
  c.viscosity_model = fl.choice("viscosity_model", {"strain_rate", "morris"}, "morris") == "strain_rate"
                          ? ViscosityModel::StrainRate
                          : ViscosityModel::Morris;
  fl.finish();

  Section wl(sub("wall"), "wall", name, L);
  c.wall = wl.choice("condition", {"free_slip", "no_slip"}, "free_slip") == "free_slip" ? WallCondition::FreeSlip
                                                                                          : WallCondition::NoSlip;
  c.ghost_pressure = wl.choice("ghost_pressure", {"hydrostatic", "mirror"}, "hydrostatic") == "hydrostatic"
                         ? GhostPressure::Hydrostatic
                         : GhostPressure::Mirror;
  c.lj_r0_ratio = wl.number("lj_r0_ratio", 0.25);
  if (!(c.lj_r0_ratio > 0 && c.lj_r0_ratio <= 1)) wl.fail("lj_r0_ratio", "must lie in (0, 1]");
  c.lj_b0 = wl.number("lj_b0", 20.0);
  if (!(c.lj_b0 >= 0)) wl.fail("lj_b0", "must not be negative");
  c.lj_a = wl.number("lj_a", 12.0);
  c.lj_b = wl.number("lj_b", 4.0);
  if (!(c.lj_a > c.lj_b && c.lj_b > 0)) wl.fail("lj_a", "needs lj_a > lj_b > 0");
  wl.finish();

  Section so(sub("solver"), "solver", name, L);
  c.start_time = so.quantity("start_time", Quantity::Time, 0.0);
  c.end_time = so.quantity("end_time", Quantity::Time);
  if (!(c.end_time > c.start_time)) so.fail("end_time", "must be later than start_time");
  c.output_interval = so.quantity("output_interval", Quantity::Time, (c.end_time - c.start_time) / 50);
  if (!(c.output_interval > 0)) so.fail("output_interval", "must be positive");
  c.cfl = so.number("cfl", 0.2);
  if (!(c.cfl > 0 && c.cfl <= 1)) so.fail("cfl", "must lie in (0, 1]");
  c.alpha_viscosity = so.number("artificial_viscosity_alpha", 0.01);
  c.beta_viscosity = so.number("artificial_viscosity_beta", 0.0);
  c.eta_ratio = so.number("artificial_viscosity_eta", 0.1);
  c.density_diffusion = so.number("density_diffusion", 0.1);
  if (!(c.density_diffusion >= 0 && c.density_diffusion <= 1)) so.fail("density_diffusion", "must lie in [0, 1]");
  if (so.has("tension_limit") && so.node("tension_limit")->is_string()) {
    if (so.string("tension_limit") != "none") so.fail("tension_limit", "must be a number >= 0 or \"none\"");
    c.tension_limit = std::numeric_limits<Real>::infinity();
  } else {
    c.tension_limit = so.number("tension_limit", 0.1);
    if (!(c.tension_limit >= 0 && std::isfinite(c.tension_limit)))
      so.fail("tension_limit", "must be a number >= 0 or \"none\"");
  }
  if (c.alpha_viscosity < 0 || c.beta_viscosity < 0) so.fail("artificial_viscosity_alpha", "must not be negative");
  if (!(c.eta_ratio > 0)) so.fail("artificial_viscosity_eta", "must be positive");
  c.stop_fill_fraction = so.number("stop_fill_fraction", 1.0);
  if (!(c.stop_fill_fraction > 0 && c.stop_fill_fraction <= 1)) so.fail("stop_fill_fraction", "must lie in (0, 1]");
  c.periodic_axis = axis_from_name(so, "periodic", so.string("periodic", "none"), true);
  c.threads = static_cast<int>(so.integer("threads", 0));
  if (c.threads < 0) so.fail("threads", "must not be negative");
  c.max_density_deviation = so.number("max_density_deviation", 0.3);
  if (!(c.max_density_deviation > 0)) so.fail("max_density_deviation", "must be positive");
  c.min_time_step = so.quantity("min_time_step", Quantity::Time, 1e-9);
  so.finish();

  Section ck(sub("checkpoint"), "checkpoint", name, L);
  c.checkpoint_wall_interval = ck.quantity("wall_interval", Quantity::Time, 600.0);
  if (!(c.checkpoint_wall_interval >= 0)) ck.fail("wall_interval", "must not be negative (0 turns it off)");
  c.checkpoint_time_interval = ck.quantity("time_interval", Quantity::Time, 0.0);
  if (!(c.checkpoint_time_interval >= 0)) ck.fail("time_interval", "must not be negative (0 turns it off)");
  ck.finish();

  Section po(sub("post"), "post", name, L);
  c.critical_gate_velocity = po.quantity("critical_gate_velocity", Quantity::Velocity, 0.5);
  po.finish();

  auto array_of_tables = [&](const std::string& key, auto&& each) {
    const toml::node* n = root.get(key);
    if (!n) return;
    const toml::array* a = n->as_array();
    if (!a || !a->is_array_of_tables()) throw InputError(name, key, "must be written as [[" + key + "]] tables");
    size_t k = 0;
    for (const auto& t : *a) {
      Section s(t.as_table(), key + "[" + std::to_string(k++) + "]", name, L);
      each(s);
      s.finish();
    }
  };
  array_of_tables("gate", [&](Section& s) {
    Gate g;
    g.name = s.string("name", "gate" + std::to_string(c.gates.size()));
    g.centre = s.vector("centre", Quantity::Length);
    g.normal = s.vector("normal", Quantity::Dimensionless);
    if (g.normal.norm() < 1e-12) s.fail("normal", "must not be zero");
    g.normal.normalize();
    g.shape = s.choice("shape", {"rectangle", "circle"}, "rectangle") == "rectangle" ? GateShape::Rectangle
                                                                                       : GateShape::Circle;
    if (g.shape == GateShape::Rectangle) {
      g.width = s.quantity("width", Quantity::Length);
      g.length = s.quantity("length", Quantity::Length);
      if (!(g.width > 0)) s.fail("width", "must be positive");
      if (!(g.length > 0)) s.fail("length", "must be positive");
      Vec3 fallback = std::abs(g.normal.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
      g.width_direction = s.vector("width_direction", Quantity::Dimensionless, fallback);
      g.width_direction -= g.width_direction.dot(g.normal) * g.normal;
      if (g.width_direction.norm() < 1e-9) s.fail("width_direction", "must not be parallel to the normal");
      g.width_direction.normalize();
    } else {
      g.width = s.quantity("diameter", Quantity::Length);
      if (!(g.width > 0)) s.fail("diameter", "must be positive");
      g.length = g.width;
      g.width_direction = std::abs(g.normal.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
      g.width_direction = (g.width_direction - g.width_direction.dot(g.normal) * g.normal).normalized();
    }
    g.schedule = read_schedule(s);
    c.gates.push_back(g);
  });
  array_of_tables("vent", [&](Section& s) {
    Vent v;
    v.name = s.string("name", "vent" + std::to_string(c.vents.size()));
    read_box(s, v.min, v.max);
    c.vents.push_back(v);
  });
  array_of_tables("fluid_block", [&](Section& s) {
    FluidBlock b;
    b.name = s.string("name", "block" + std::to_string(c.fluid_blocks.size()));
    read_box(s, b.min, b.max);
    c.fluid_blocks.push_back(b);
  });

  static const std::set<std::string> known = {"case", "mold", "particles", "fluid", "wall", "solver", "checkpoint", "post",
                                              "gate", "vent", "fluid_block"};
  for (const auto& [k, v] : root) {
    if (!known.count(std::string(k.str()))) {
      std::string place(k.str());
      if (v.source().begin.line > 0) place += " (line " + std::to_string(v.source().begin.line) + ")";
      throw InputError(name, place, "unknown section");
    }
  }
  return c;
}

CaseConfig read_case(const std::filesystem::path& case_file) {
  std::error_code ec;
  if (std::filesystem::is_directory(case_file, ec))
    throw InputError(case_file.string(), "", "is a directory, expected a case file (.toml)");
  std::ifstream in(case_file, std::ios::binary);
  if (!in) throw InputError(case_file.string(), "", "cannot open the case file");
  std::stringstream ss;
  ss << in.rdbuf();
  std::filesystem::path base = std::filesystem::absolute(case_file).parent_path();
  CaseConfig c = parse_case(ss.str(), case_file.string(), base);
  c.case_file = case_file;
  return c;
}

std::string resolved_case_toml(const CaseConfig& c) {
  auto vec = [](const Vec3& v) { return "[" + fmt(v.x()) + ", " + fmt(v.y()) + ", " + fmt(v.z()) + "]"; };
  auto len = [](Real v) { return "\"" + fmt(v) + " m\""; };
  auto lvec = [&](const Vec3& v) { return "[" + len(v.x()) + ", " + len(v.y()) + ", " + len(v.z()) + "]"; };
  const char* axes[] = {"x", "y", "z"};
  std::ostringstream o;
  o << "# Every setting of this run in SI units, defaults filled in (ladle_format_version = " << kFormatVersion
    << ")\n";
  o << "[case]\nname = \"" << c.name << "\"\ndimension = " << c.dimension << "\noutput = \"" << c.output_dir.string()
    << "\"\n\n";
  o << "[mold]\nfile = \"" << c.mold_file.string() << "\"\nunits = \"" << c.mold_units << "\"\n";
  if (c.slice) o << "slice_normal = \"" << axes[c.slice->normal_axis] << "\"\nslice_offset = " << len(c.slice->offset) << "\n";
  o << "\n[particles]\ndx = " << len(c.dx) << "\nh_ratio = " << fmt(c.h_ratio) << "\nkernel = \""
    << (c.kernel == KernelChoice::CubicSpline ? "cubic_spline" : "wendland_c2") << "\"\n\n";
  o << "[fluid]\ndensity = " << fmt(c.density) << "\nviscosity = " << fmt(c.viscosity) << "\nsound_speed = "
    << fmt(c.sound_speed) << "\ngravity = " << vec(c.gravity) << "\nviscosity_model = \""
    << (c.viscosity_model == ViscosityModel::StrainRate ? "strain_rate" : "morris") << "\"\n\n";
  o << "[wall]\ncondition = \"" << (c.wall == WallCondition::FreeSlip ? "free_slip" : "no_slip")
    << "\"\nghost_pressure = \"" << (c.ghost_pressure == GhostPressure::Hydrostatic ? "hydrostatic" : "mirror")
    << "\"\nlj_r0_ratio = " << fmt(c.lj_r0_ratio) << "\nlj_b0 = " << fmt(c.lj_b0) << "\nlj_a = " << fmt(c.lj_a)
    << "\nlj_b = " << fmt(c.lj_b) << "\n\n";
  o << "[solver]\nstart_time = " << fmt(c.start_time) << "\nend_time = " << fmt(c.end_time)
    << "\noutput_interval = " << fmt(c.output_interval) << "\ncfl = " << fmt(c.cfl)
    << "\nartificial_viscosity_alpha = " << fmt(c.alpha_viscosity) << "\nartificial_viscosity_beta = "
    << fmt(c.beta_viscosity) << "\nartificial_viscosity_eta = " << fmt(c.eta_ratio)
    << "\ndensity_diffusion = " << fmt(c.density_diffusion) << "\ntension_limit = "
    << (std::isfinite(c.tension_limit) ? fmt(c.tension_limit) : std::string("\"none\""))
    << "\nstop_fill_fraction = " << fmt(c.stop_fill_fraction) << "\nperiodic = \""
    << (c.periodic_axis < 0 ? "none" : axes[c.periodic_axis]) << "\"\nthreads = " << c.threads
    << "\nmax_density_deviation = " << fmt(c.max_density_deviation) << "\nmin_time_step = " << fmt(c.min_time_step)
    << "\n\n[checkpoint]\nwall_interval = " << fmt(c.checkpoint_wall_interval)
    << "\ntime_interval = " << fmt(c.checkpoint_time_interval)
    << "\n\n[post]\ncritical_gate_velocity = " << fmt(c.critical_gate_velocity) << "\n";
  for (const auto& g : c.gates) {
    o << "\n[[gate]]\nname = \"" << g.name << "\"\ncentre = " << lvec(g.centre) << "\nnormal = " << vec(g.normal);
    if (g.shape == GateShape::Rectangle)
      o << "\nshape = \"rectangle\"\nwidth = " << len(g.width) << "\nlength = " << len(g.length)
        << "\nwidth_direction = " << vec(g.width_direction);
    else
      o << "\nshape = \"circle\"\ndiameter = " << len(g.width);
    if (g.schedule.kind == ScheduleKind::Velocity) o << "\nvelocity = " << fmt(g.schedule.velocity);
    if (g.schedule.kind == ScheduleKind::FlowRate) o << "\nflow_rate = " << fmt(g.schedule.flow_rate);
    if (g.schedule.kind == ScheduleKind::Table) {
      o << "\nschedule = [";
      for (size_t k = 0; k < g.schedule.table.size(); ++k)
        o << (k ? ", " : "") << "[" << fmt(g.schedule.table[k].first) << ", " << fmt(g.schedule.table[k].second) << "]";
      o << "]";
    }
    o << "\n";
  }
  for (const auto& v : c.vents)
    o << "\n[[vent]]\nname = \"" << v.name << "\"\nmin = " << lvec(v.min) << "\nmax = " << lvec(v.max) << "\n";
  for (const auto& b : c.fluid_blocks)
    o << "\n[[fluid_block]]\nname = \"" << b.name << "\"\nmin = " << lvec(b.min) << "\nmax = " << lvec(b.max) << "\n";
  return o.str();
}

}  // namespace ladle
