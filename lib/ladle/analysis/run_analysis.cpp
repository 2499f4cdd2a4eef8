// SPDX-License-Identifier: MIT
#include "ladle/analysis/run_analysis.hpp"

#include "ladle/core/text.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <cstdio>
#include <limits>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "ladle/analysis/gate_velocity.hpp"
#include "ladle/analysis/raster.hpp"
#include "ladle/analysis/report.hpp"
#include "ladle/core/atomic_file.hpp"
#include "ladle/core/error.hpp"
#include "ladle/core/progress.hpp"
#include "ladle/io/point_cloud.hpp"

namespace ladle::analysis {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Occupancy picture of one snapshot: mold grey, metal blue, vented air light, pores red.
Raster render_occupancy(const CavityMask& mask, const std::vector<std::uint8_t>& wet, const AirRegions& air,
                        const std::vector<int>& ids) {
  std::vector<Marker> markers;
  for (size_t r = 0; r < air.regions.size(); ++r)
    if (ids[r] > 0) markers.push_back({air.regions[r].bbox_min, air.regions[r].bbox_max, {200, 0, 0}, "P" + std::to_string(ids[r])});
  return render_cells(
      mask,
      [&](Index c) -> Rgb {
        if (!mask.inside[size_t(c)]) return {110, 110, 110};
        if (wet[size_t(c)]) return {45, 110, 200};
        const int l = air.label[size_t(c)];
        if (l < 0) return {235, 235, 235};
        switch (air.regions[size_t(l)].kind) {
          case AirKind::Pore: return {230, 40, 40};
          case AirKind::BelowResolution: return {255, 165, 0};
          case AirKind::Vented: return {235, 235, 235};
        }
        return {235, 235, 235};
      },
      markers);
}

}  // namespace

double GateSeries::max_speed() const {
  double m = kNaN;
  for (double v : speed)
    if (std::isfinite(v)) m = std::isnan(m) ? v : std::max(m, v);
  return m;
}

double GateSeries::time_above(const std::vector<double>& times, double critical) const {
  double t = 0;
  for (size_t i = 1; i < speed.size() && i < times.size(); ++i)
    if (std::isfinite(speed[i]) && speed[i] > critical) t += times[i] - times[i - 1];
  return t;
}

std::vector<const TrackedPore*> RunAnalysis::trapped() const {
  std::vector<const TrackedPore*> out;
  for (const auto& p : tracker.pores())
    if (p.open) out.push_back(&p);
  return out;
}

Real RunAnalysis::trapped_volume() const {
  Real v = 0;
  for (const auto* p : trapped()) v += p->last().region.volume;
  return v;
}

double RunAnalysis::gate_excess() const {
  double e = 0;
  for (const auto& g : gates) {
    const double m = g.max_speed();
    if (std::isfinite(m)) e = std::max(e, m - critical_gate_velocity);
  }
  return e;
}

int RunAnalysis::cold_shuts() const {
  return int(std::count_if(meetings.begin(), meetings.end(), [](const ColdShut& m) { return m.cold; }));
}

Real RunAnalysis::misrun_volume() const {
  Real v = 0;
  for (const Misrun& m : misruns) v += m.volume;
  return v;
}

struct RunAnalyzer::State {
  CaseConfig config;
  PostOptions options;
  std::vector<std::uint8_t> open_cells;  ///< where air is vented (voids/regions.hpp), once per run
  std::vector<GatePatch> gates;
  RunAnalysis run;
  FillTimeField fill_time;
  std::vector<float> reference;
  std::vector<double> picture_levels = {0.25, 0.5, 0.75};
  size_t next_level = 0;
  std::vector<std::uint8_t> last_wet;
  AirRegions last_air;
  std::vector<int> last_ids;
  double last_wet_fraction = 0;
  std::vector<std::pair<double, std::string>> pvd;
  int frame = 0;
  std::unique_ptr<HotMetalTracker> hot;
  State(const CaseConfig& c, CavityMask m, PostOptions o) : config(c), options(std::move(o)), fill_time(m) {
    run.mask = std::move(m);
  }
  /// Hands the snapshot just analysed (frame - 1) to PostOptions::on_snapshot, if set.
  void tell(double time, double wet_fraction, int picture, bool final, const std::vector<std::uint8_t>& wet,
            const AirRegions& air, const std::vector<int>& ids) const {
    if (!options.on_snapshot) return;
    SnapshotView v;
    v.index = frame - 1;
    v.time = time;
    v.wet_fraction = wet_fraction;
    v.picture = picture;
    v.final = final;
    v.mask = &run.mask;
    v.wet = &wet;
    v.air = &air;
    v.pore_ids = &ids;
    options.on_snapshot(v);
  }
};

RunAnalyzer::RunAnalyzer(const CaseConfig& config, CavityMask mask, PostOptions options)
    : s_(std::make_unique<State>(config, std::move(mask), std::move(options))) {
  RunAnalysis& r = s_->run;
  r.case_name = config.name;
  r.case_file = config.case_file.string();
  r.mold_file = config.mold_file.string();
  r.run_dir = config.run_dir().string();
  r.dimension = config.dimension;
  r.dx = config.dx;
  r.h = config.h();
  r.rho0 = config.density;
  r.critical_gate_velocity = config.critical_gate_velocity;
  r.atmospheric_pressure = config.air.atmospheric_pressure;
  r.vents = int(config.vents.size());
  r.fill_threshold = s_->options.fill_threshold >= 0 ? s_->options.fill_threshold : 0.98 * config.stop_fill_fraction;
  r.late_fraction = s_->options.late_fraction;
  r.tracker = PoreTracker(config.dimension);
  r.mask.dimension = config.dimension;
  // Open vents only: the air at an orifice vent (one with an area) is a bubble in the solver
  // (air/air_model.hpp, Eq. (A5)), so a pore here.
  const std::vector<Box> boxes = config.run_vent_boxes();
  std::vector<Box> open_vents;
  for (size_t v = 0; v < boxes.size(); ++v)
    if (!(config.vents[v].area > 0)) open_vents.push_back(boxes[v]);
  s_->open_cells = open_cells(r.mask, open_vents);
  s_->gates = gate_patches_in_run(config);
  if (config.thermal.enabled()) {
    r.hot_metal = true;
    r.cold_shut_temperature = config.cold_shut_temperature;
    s_->hot = std::make_unique<HotMetalTracker>(r.mask, config.cold_shut_temperature, config.thermal.coherency);
  }
  for (const auto& g : s_->gates) {
    r.gate_names.push_back(g.name);
    r.gates.push_back({g.name, {}, {}});
  }
}

RunAnalyzer::~RunAnalyzer() = default;

void RunAnalyzer::add(double time, const Particles& particles) {
  State& s = *s_;
  RunAnalysis& r = s.run;
  const CavityMask& mask = r.mask;
  const auto colour = colour_field(mask, particles, r.h);
  if (s.reference.empty()) s.reference = reference_colour(mask, r.h);
  auto wet = wet_cells(mask, colour, 0.5, &s.reference);
  AirRegions air = find_air_regions_with_open_cells(mask, wet, s.open_cells, r.dx);
  std::vector<int> ids = r.tracker.update(time, air);
  s.fill_time.add(time, wet);
  if (s.hot) s.hot->add(time, wet, metal_cells(mask, particles, r.h, wet));
  r.min_pore_cells = air.min_pore_cells;
  r.resolution_volume = air.resolution_volume;

  FillRow row;
  row.time = time;
  Index nwet = 0;
  for (auto w : wet) nwet += w;
  const Real cav = mask.cavity_volume();
  row.wet_volume = Real(nwet) * mask.cell_volume();
  row.wet_fraction = row.wet_volume / cav;
  row.fluid_mass = particles.fluid_mass();
  row.mass_fraction = row.fluid_mass / r.rho0 / cav;
  for (size_t i = 0; i < particles.size(); ++i) row.particles += particles.kind[i] == 0 ? 1 : 0;
  row.pores = air.count(AirKind::Pore);
  row.pore_volume = air.volume(AirKind::Pore);
  row.vented_volume = air.volume(AirKind::Vented);
  row.below_resolution = air.count(AirKind::BelowResolution);
  row.below_resolution_volume = air.volume(AirKind::BelowResolution);
  r.fill.push_back(row);
  r.times.push_back(time);
  if (r.time_filled < 0 && row.wet_fraction >= r.fill_threshold) r.time_filled = time;

  for (size_t g = 0; g < s.gates.size(); ++g) {
    const GateSample gs = gate_normal_speed(s.gates[g], particles, s.options.gate_depth_dx * r.dx);
    r.gates[g].speed.push_back(gs.speed);
    r.gates[g].particles.push_back(gs.particles);
  }

  if (!s.options.snapshot_dir.empty()) {
    ImageGrid img = empty_image(mask);
    img.add_field("occupancy", 1, true);
    img.add_field("pore_label", 1, true);
    img.add_field("colour", 1, false);
    auto& occ = img.fields[0];
    auto& lab = img.fields[1];
    auto& col = img.fields[2];  // references taken after every add_field (the vector may move)
    occ.values.resize(size_t(mask.n_cells()));
    lab.values.resize(size_t(mask.n_cells()));
    col.values.assign(colour.begin(), colour.end());
    for (Index c = 0; c < mask.n_cells(); ++c) {
      occ.values[size_t(c)] = !mask.inside[size_t(c)] ? -1 : wet[size_t(c)] ? 1 : 0;
      const int l = air.label[size_t(c)];
      double v = 0;
      if (l >= 0) {
        const AirKind k = air.regions[size_t(l)].kind;
        v = k == AirKind::Pore ? ids[size_t(l)] : k == AirKind::Vented ? -1 : -2;
      }
      lab.values[size_t(c)] = v;
    }
    img.metadata["time"] = printf_string("%.9g", time);
    img.metadata["dimension"] = std::to_string(r.dimension);
    img.metadata["dx"] = printf_string("%.9g", r.dx);
    char name[64];
    std::snprintf(name, sizeof name, "occupancy_%06d.vti", s.frame);
    if (s.pvd.empty()) ensure_writable_directory(s.options.snapshot_dir, "post directory");
    write_vti(s.options.snapshot_dir / name, img);
    s.pvd.emplace_back(time, name);
  }
  ++s.frame;

  int picture = -1;
  while (s.next_level < s.picture_levels.size() && row.wet_fraction >= s.picture_levels[s.next_level]) {
    Picture p;
    p.id = "img-fill-" + std::to_string(r.pictures.size() + 1);
    p.time = time;
    p.caption =
        "t = " + printf_string("%.4g", time) + " s, fill " + printf_string("%.1f", 100 * row.wet_fraction) + " %";
    p.png = encode_png(render_occupancy(mask, wet, air, ids));
    r.pictures.push_back(std::move(p));
    picture = int(r.pictures.size()) - 1;
    // Skip levels passed by the same snapshot.
    while (s.next_level < s.picture_levels.size() && row.wet_fraction >= s.picture_levels[s.next_level]) ++s.next_level;
  }
  s.tell(time, row.wet_fraction, picture, false, wet, air, ids);
  s.last_wet_fraction = row.wet_fraction;
  s.last_wet = std::move(wet);
  s.last_air = std::move(air);
  s.last_ids = std::move(ids);
}

namespace {
/// A value per cell in viridis from its least to its greatest finite value (white: NaN, never;
/// grey: mold), with `markers` and a colour bar whose ends `label` writes; [lo, hi] the range.
Raster cell_value_picture(const CavityMask& mask, const std::vector<double>& value, const std::vector<Marker>& markers,
                          const std::function<std::string(double)>& label, double& lo, double& hi) {
  lo = 1e300, hi = -1e300;
  for (Index c = 0; c < mask.n_cells(); ++c)
    if (mask.inside[size_t(c)] && std::isfinite(value[size_t(c)])) lo = std::min(lo, value[size_t(c)]), hi = std::max(hi, value[size_t(c)]);
  if (lo > hi) lo = 0, hi = 1;
  Raster field = render_cells(
      mask,
      [&](Index c) -> Rgb {
        if (!mask.inside[size_t(c)]) return {110, 110, 110};
        const double v = value[size_t(c)];
        if (!std::isfinite(v)) return {255, 255, 255};
        return colour_map(hi > lo ? (v - lo) / (hi - lo) : 1.0);
      },
      markers);
  const int bw = std::max(160, std::min(field.width(), 400));
  Raster bar = colour_bar(bw, label(lo), label(hi));
  Raster pic(std::max(field.width(), bw), field.height() + 8 + bar.height(), {255, 255, 255});
  pic.blit(field, 0, 0);
  pic.blit(bar, 0, field.height() + 8);
  return pic;
}

/// The metal's temperature as each cell filled, with the misruns (M) and cold-shut candidates (C).
Picture fill_temperature_picture(const RunAnalysis& r) {
  std::vector<Marker> markers;
  for (size_t k = 0; k < r.misruns.size() && k < 5; ++k)
    markers.push_back({r.misruns[k].bbox_min, r.misruns[k].bbox_max, {0, 160, 0}, "M" + std::to_string(k + 1)});
  int n = 0;
  for (const auto& m : r.meetings)
    if (m.cold && n < 5) {
      const Vec3 half = Vec3::Constant(2 * r.dx);
      markers.push_back({m.centroid - half, m.centroid + half, {0, 0, 0}, "C" + std::to_string(++n)});
    }
  double t0, t1;
  const Raster pic = cell_value_picture(r.mask, r.fill_temperature, markers,
                                        [](double t) { return printf_string("%.1f", t - 273.15); }, t0, t1);  // degC
  Picture p;
  p.id = "img-fill-temperature";
  p.time = r.times.empty() ? 0 : r.times.back();
  p.caption = "Metal temperature as each cell filled, " + printf_string("%.1f", t0 - 273.15) + " to " +
              printf_string("%.1f", t1 - 273.15) + " °C; white: never filled; M: misruns; C: cold-shut candidates";
  p.png = encode_png(pic);
  return p;
}
}  // namespace

RunAnalysis RunAnalyzer::finish() {
  State& s = *s_;
  RunAnalysis& r = s.run;
  const CavityMask& mask = r.mask;
  if (!s.options.snapshot_dir.empty() && !s.pvd.empty()) write_pvd(s.options.snapshot_dir / "occupancy.pvd", s.pvd);
  if (!r.times.empty()) {
    Picture p;
    p.id = "img-fill-" + std::to_string(r.pictures.size() + 1);
    p.time = r.times.back();
    p.caption = "t = " + printf_string("%.4g", p.time) + " s (last snapshot), fill " +
                printf_string("%.1f", 100 * r.final_fill()) + " %";
    p.png = encode_png(render_occupancy(mask, s.last_wet, s.last_air, s.last_ids));
    r.pictures.push_back(std::move(p));
    s.tell(r.times.back(), s.last_wet_fraction, int(r.pictures.size()) - 1, true, s.last_wet, s.last_air, s.last_ids);
  }
  r.fill_time = s.fill_time.times();
  if (s.hot) {
    r.fill_temperature = s.hot->fill_temperature();
    r.meetings = s.hot->meetings();
    r.misruns = s.hot->misruns();
  }
  r.late = last_to_fill(mask, r.fill_time, r.late_fraction, &r.late_label);
  // Fill-time picture with the trapped pores and the largest last-to-fill regions.
  std::vector<Marker> markers;
  for (size_t k = 0; k < r.late.size() && k < 5; ++k)
    markers.push_back({r.late[k].bbox_min, r.late[k].bbox_max, {230, 0, 230}, "L" + std::to_string(k + 1)});
  for (const auto* p : r.trapped())
    markers.push_back({p->last().region.bbox_min, p->last().region.bbox_max, {200, 0, 0}, "P" + std::to_string(p->id)});
  double t0, t1;
  const Raster pic = cell_value_picture(mask, r.fill_time, markers, [](double t) { return printf_string("%.3g", t); },
                                        t0, t1);  // seconds
  r.fill_time_picture.id = "img-fill-time";
  r.fill_time_picture.time = r.times.empty() ? 0 : r.times.back();
  r.fill_time_picture.caption = "Fill time (first time wet), " + printf_string("%.3g", t0) + " s to " +
                                printf_string("%.3g", t1) + " s; white: never filled; L: last to fill; P: trapped pores";
  r.fill_time_picture.png = encode_png(pic);
  if (r.hot_metal) r.fill_temperature_picture = fill_temperature_picture(r);
  return std::move(s.run);
}

RunAnalysis analyze_case(const CaseConfig& config, const PostOptions& options) {
  const auto cavity_path = config.mesh_dir() / "cavity.vti";
  const auto pvd_path = config.run_dir() / "particles.pvd";
  if (!std::filesystem::exists(cavity_path))
    throw InputError(cavity_path.string(), "", "missing (run ladle-mesh on the case first)");
  if (!std::filesystem::exists(pvd_path))
    throw InputError(pvd_path.string(), "", "missing (run ladle-solve on the case first)");
  CavityMask mask = cavity_mask_from_grid(read_vti(cavity_path), config.dimension, cavity_path.string());
  const auto entries = read_pvd(pvd_path);
  if (entries.empty()) throw InputError(pvd_path.string(), "", "lists no snapshot");
  RunAnalyzer analyzer(config, std::move(mask), options);
  Progress progress("ladle-post " + config.name, double(entries.size()));
  size_t done = 0;
  for (const auto& [time, file] : entries) {
    if (!std::filesystem::exists(file)) throw InputError(file.string(), "", "missing (listed in " + pvd_path.string() + ")");
    const PointCloud cloud = read_vtp(file);
    auto it = cloud.metadata.find("dimension");
    if (it != cloud.metadata.end() && it->second != std::to_string(config.dimension))
      throw InputError(file.string(), "dimension", "is " + it->second + ", the case says " + std::to_string(config.dimension));
    double t = time;
    if (auto tm = cloud.metadata.find("time"); tm != cloud.metadata.end()) {
      try {
        t = std::stod(tm->second);
      } catch (...) {
      }
    }
    analyzer.add(t, particles_from_cloud(cloud, file.string()));
    ++done;
    if (options.progress) progress.update(double(done), std::to_string(done) + "/" + std::to_string(entries.size()) + " snapshots");
  }
  if (options.progress) progress.finish(std::to_string(done) + " snapshots");
  RunAnalysis result = analyzer.finish();
  result.bubbles = read_bubbles_csv(config.run_dir() / "bubbles.csv");
  return result;
}

std::string fill_csv(const RunAnalysis& r) {
  const char* u = r.dimension == 2 ? "m2" : "m3";
  std::ostringstream o;
  o << "# ladle_format_version " << kFormatVersion << ", case " << r.case_name << ", dimension " << r.dimension << "\n";
  o << "time_s,fill_fraction,mass_fill_fraction,wet_volume_" << u << ",fluid_mass_kg,fluid_particles,pores,pore_volume_"
    << u << ",vented_air_volume_" << u << ",below_resolution,below_resolution_volume_" << u << "\n";
  for (const auto& f : r.fill) {
    char b[512];
    std::snprintf(b, sizeof b, "%.9g,%.6f,%.6f,%.9g,%.9g,%d,%d,%.9g,%.9g,%d,%.9g\n", f.time, f.wet_fraction,
                  f.mass_fraction, f.wet_volume, f.fluid_mass, f.particles, f.pores, f.pore_volume, f.vented_volume,
                  f.below_resolution, f.below_resolution_volume);
    o << b;
  }
  return o.str();
}

std::string gates_csv(const RunAnalysis& r) {
  std::ostringstream o;
  o << "# ladle_format_version " << kFormatVersion << ", case " << r.case_name << ", critical_gate_velocity "
    << r.critical_gate_velocity << " m/s\n";
  o << "time_s,gate,normal_speed_m_per_s,particles,over_critical\n";
  for (size_t i = 0; i < r.times.size(); ++i)
    for (const auto& g : r.gates) {
      const double v = g.speed[i];
      o << printf_string("%.9g", r.times[i]) << ',' << g.name << ','
        << (std::isfinite(v) ? printf_string("%.6g", v) : "") << ','
        << g.particles[i] << ',' << (std::isfinite(v) && v > r.critical_gate_velocity ? 1 : 0) << '\n';
    }
  return o.str();
}

std::string pores_csv(const RunAnalysis& r) {
  const char* u = r.dimension == 2 ? "m2" : "m3";
  std::ostringstream o;
  o << "# ladle_format_version " << kFormatVersion << ", case " << r.case_name << ", dimension " << r.dimension << "\n";
  o << "pore_id,time_s,volume_" << u
    << ",equivalent_diameter_m,centroid_x_m,centroid_y_m,centroid_z_m,bbox_min_x_m,bbox_min_y_m,bbox_min_z_m,"
       "bbox_max_x_m,bbox_max_y_m,bbox_max_z_m,cells,pressure_Pa,air_mass_kg,bubble_id\n";
  for (const auto& p : r.tracker.pores())
    for (const auto& s : p.history) {
      const Region& g = s.region;
      char b[640];
      std::snprintf(b, sizeof b, "%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%lld", p.id, s.time,
                    g.volume, s.equivalent_diameter, g.centroid.x(), g.centroid.y(), g.centroid.z(), g.bbox_min.x(),
                    g.bbox_min.y(), g.bbox_min.z(), g.bbox_max.x(), g.bbox_max.y(), g.bbox_max.z(),
                    static_cast<long long>(g.cells));
      o << b;
      // The solver's bubble in it (air/air_model.hpp); empty without one (vacuum, or no match).
      if (const SolverBubble* air = bubble_of_pore(r.bubbles, s.time, g))
        o << printf_string(",%.9g", air->pressure) << printf_string(",%.9g", air->air_mass) << ',' << air->id << '\n';
      else
        o << ",,\n";
    }
  return o.str();
}

namespace {
nlohmann::json vec(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }
nlohmann::json num_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
nlohmann::json region_json(const Region& g) {
  return {{"volume", g.volume}, {"cells", g.cells}, {"centroid", vec(g.centroid)},
          {"bbox_min", vec(g.bbox_min)}, {"bbox_max", vec(g.bbox_max)}};
}
}  // namespace

std::string pores_json(const RunAnalysis& r) {
  using nlohmann::json;
  json j;
  j["ladle_format_version"] = kFormatVersion;
  j["case"] = r.case_name;
  j["case_file"] = r.case_file;
  j["dimension"] = r.dimension;
  j["units"] = r.dimension == 2 ? "SI: m, s; volumes are areas in m2 (2D, per unit depth)" : "SI: m, s, m3";
  j["resolution"] = {{"dx", r.dx}, {"cell_size", r.mask.spacing}, {"min_pore_cells", r.min_pore_cells},
                     {"min_pore_volume", r.resolution_volume}};
  j["summary"] = {{"snapshots", r.times.size()},
                  {"final_time", r.times.empty() ? json(nullptr) : json(r.times.back())},
                  {"final_fill_fraction", r.final_fill()},
                  {"final_mass_fill_fraction", r.fill.empty() ? 0.0 : r.fill.back().mass_fraction},
                  {"fill_threshold", r.fill_threshold},
                  {"fill_time", r.time_filled >= 0 ? json(r.time_filled) : json(nullptr)},
                  {"trapped_pores", r.trapped().size()},
                  {"trapped_volume", r.trapped_volume()},
                  {"below_resolution_final", r.fill.empty() ? 0 : r.fill.back().below_resolution},
                  {"gate_velocity_excess", r.gate_excess()}};
  json pores = json::array();
  for (const auto& p : r.tracker.pores()) {
    json q = {{"id", p.id},
              {"birth_time", p.birth_time},
              {"end_time", p.end_time >= 0 ? json(p.end_time) : json(nullptr)},
              {"trapped_at_end", p.open},
              {"closure", p.closure},
              {"split_from", p.split_from >= 0 ? json(p.split_from) : json(nullptr)},
              {"merged_into", p.merged_into >= 0 ? json(p.merged_into) : json(nullptr)},
              {"merged_from", p.merged_from},
              {"max_volume", p.max_volume},
              {"last", region_json(p.last().region)},
              {"last_equivalent_diameter", p.last().equivalent_diameter}};
    json h = json::array();
    for (const auto& s : p.history) {
      json e = region_json(s.region);
      e["time"] = s.time;
      e["equivalent_diameter"] = s.equivalent_diameter;
      h.push_back(e);
    }
    q["history"] = h;
    pores.push_back(q);
  }
  j["pores"] = pores;
  json events = json::array();
  for (const auto& e : r.tracker.events())
    events.push_back({{"time", e.time}, {"event", pore_event_name(e.kind)}, {"pore", e.pore}, {"others", e.others},
                      {"detail", e.detail}});
  j["events"] = events;
  json late = json::array();
  for (const auto& g : r.late) {
    json e = region_json(g);
    e["earliest_fill_time"] = num_or_null(g.earliest_time);
    e["never_filled_cells"] = g.never_filled_cells;
    late.push_back(e);
  }
  j["last_to_fill"] = {{"fraction", r.late_fraction}, {"regions", late}};
  json gates = json::array();
  for (const auto& g : r.gates)
    gates.push_back({{"name", g.name},
                     {"max_normal_speed", num_or_null(g.max_speed())},
                     {"critical", r.critical_gate_velocity},
                     {"time_above_critical", g.time_above(r.times, r.critical_gate_velocity)}});
  j["gates"] = gates;
  return j.dump(2) + "\n";
}

std::string summary_table(const RunAnalysis& r) {
  const bool d2 = r.dimension == 2;
  const double vscale = d2 ? 1e6 : 1e9;  // m2 -> mm2, m3 -> mm3
  const char* vu = d2 ? "mm2" : "mm3";
  std::ostringstream o;
  o << "ladle-post: " << r.case_name << " (" << r.dimension << "D, " << r.times.size() << " snapshots";
  if (!r.times.empty())
    o << ", t = " << printf_string("%.4g", r.times.front()) << " .. " << printf_string("%.4g", r.times.back()) << " s";
  o << ")\n";
  o << "  final fill fraction   " << printf_string("%.4f", r.final_fill()) << " (mass check "
    << printf_string("%.4f", r.fill.empty() ? 0.0 : r.fill.back().mass_fraction) << ")\n";
  o << "  fill time             "
    << (r.time_filled >= 0 ? printf_string("%.4g s", r.time_filled) : std::string("not reached"))
    << " (fill fraction >= " << printf_string("%.3g", r.fill_threshold) << ")\n";
  if (r.hot_metal) {
    double coldest = std::numeric_limits<double>::infinity();
    for (double t : r.fill_temperature)
      if (std::isfinite(t)) coldest = std::min(coldest, t);
    const int cold = r.cold_shuts();
    const Real misrun_volume = r.misrun_volume();
    o << "  coldest fill          "
      << (std::isfinite(coldest) ? printf_string("%.1f °C", coldest - 273.15) : std::string("none")) << "\n";
    o << "  cold-shut candidates  " << cold << " (fronts meeting below " << printf_string("%.1f", r.cold_shut_temperature - 273.15)
      << " °C; " << r.meetings.size() << " meetings in all)\n";
    o << "  misruns               " << r.misruns.size() << ", " << printf_string("%.4g ", misrun_volume * vscale) << vu
      << "\n";
  }
  const auto trapped = r.trapped();
  o << "  trapped pores         " << trapped.size() << ", " << printf_string("%.4g ", r.trapped_volume() * vscale) << vu
    << " (pores below " << printf_string("%.4g ", r.resolution_volume * vscale) << vu << " = (2 dx)^" << r.dimension
    << " are below resolution: " << (r.fill.empty() ? 0 : r.fill.back().below_resolution) << " at the end)\n";
  if (!trapped.empty()) {
    o << "    id  volume_" << vu << "  max_volume_" << vu << "  eq_diameter_mm  centroid_mm" << (d2 ? " (x, y)" : " (x, y, z)")
      << "  born_s\n";
    for (const auto* p : trapped) {
      const auto& g = p->last().region;
      char b[256];
      if (d2)
        std::snprintf(b, sizeof b, "    %2d  %10.3f  %14.3f  %14.3f  (%.2f, %.2f)  %.4g\n", p->id, g.volume * vscale,
                      p->max_volume * vscale, p->last().equivalent_diameter * 1e3, g.centroid.x() * 1e3,
                      g.centroid.y() * 1e3, p->birth_time);
      else
        std::snprintf(b, sizeof b, "    %2d  %10.3f  %14.3f  %14.3f  (%.2f, %.2f, %.2f)  %.4g\n", p->id, g.volume * vscale,
                      p->max_volume * vscale, p->last().equivalent_diameter * 1e3, g.centroid.x() * 1e3,
                      g.centroid.y() * 1e3, g.centroid.z() * 1e3, p->birth_time);
      o << b;
    }
  }
  for (const auto& g : r.gates) {
    const double m = g.max_speed();
    o << "  gate " << g.name << ": max normal speed "
      << (std::isfinite(m) ? printf_string("%.3g m/s", m) : std::string("n/a"))
      << " (critical " << printf_string("%.3g", r.critical_gate_velocity) << " m/s)";
    const double ta = g.time_above(r.times, r.critical_gate_velocity);
    if (std::isfinite(m) && m > r.critical_gate_velocity) o << " EXCEEDED, for " << printf_string("%.3g", ta) << " s";
    o << "\n";
  }
  if (!r.late.empty()) {
    const auto& g = r.late.front();
    o << "  last to fill          " << r.late.size() << " region(s); largest "
      << printf_string("%.4g ", g.volume * vscale) << vu
      << " at (" << printf_string("%.2f", g.centroid.x() * 1e3) << ", " << printf_string("%.2f", g.centroid.y() * 1e3);
    if (!d2) o << ", " << printf_string("%.2f", g.centroid.z() * 1e3);
    o << ") mm\n";
  }
  return o.str();
}

void write_run_outputs(const RunAnalysis& r, const std::filesystem::path& dir) {
  ensure_writable_directory(dir, r.case_file);
  write_text_atomically(dir / "fill.csv", fill_csv(r));
  write_text_atomically(dir / "gates.csv", gates_csv(r));
  write_text_atomically(dir / "pores.csv", pores_csv(r));
  write_text_atomically(dir / "pores.json", pores_json(r));
  ImageGrid img = empty_image(r.mask);
  img.add_field("fill_time", 1, false);
  img.add_field("last_to_fill", 1, true);
  img.add_field("cavity", 1, true);
  auto& ft = img.fields[0];
  auto& late = img.fields[1];
  auto& cav = img.fields[2];
  ft.values.assign(r.fill_time.begin(), r.fill_time.end());
  for (auto& v : ft.values)
    if (!std::isfinite(v)) v = -1.0;
  late.values.resize(r.late_label.size());
  for (size_t c = 0; c < r.late_label.size(); ++c) late.values[c] = r.late_label[c] + 1;
  cav.values.assign(r.mask.inside.begin(), r.mask.inside.end());
  img.metadata["dimension"] = std::to_string(r.dimension);
  img.metadata["dx"] = printf_string("%.9g", r.dx);
  write_vti(dir / "fill_time.vti", img);
  write_atomically(dir / "fill_time.png", [&](const std::filesystem::path& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
    const auto& png = r.fill_time_picture.png;
    const bool ok = std::fwrite(png.data(), 1, png.size(), f) == png.size();
    if (std::fclose(f) != 0 || !ok) throw std::runtime_error("cannot write " + tmp.string() + " (disk full?)");
  });
  if (r.hot_metal) {
    ImageGrid t = empty_image(r.mask);
    auto& ft = t.add_field("fill_temperature", 1, false);
    ft.values.assign(r.fill_temperature.begin(), r.fill_temperature.end());
    for (auto& v : ft.values)
      if (!std::isfinite(v)) v = -1.0;  // never filled, or mold
    t.metadata["dimension"] = std::to_string(r.dimension);
    t.metadata["dx"] = printf_string("%.9g", r.dx);
    t.metadata["unit"] = "K";
    write_vti(dir / "fill_temperature.vti", t);
    write_text_atomically(dir / "hot_metal.json", hot_metal_json(r));
  }
  write_text_atomically(dir / "report.html", render_report_html(r));
}

std::string hot_metal_json(const RunAnalysis& r) {
  using json = nlohmann::json;
  json j;
  j["ladle_format_version"] = kFormatVersion;
  j["cold_shut_temperature_C"] = r.cold_shut_temperature - 273.15;
  double coldest = std::numeric_limits<double>::infinity();
  for (double t : r.fill_temperature)
    if (std::isfinite(t)) coldest = std::min(coldest, t);
  j["coldest_fill_temperature_C"] = std::isfinite(coldest) ? json(coldest - 273.15) : json(nullptr);
  auto vec = [](const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); };
  auto celsius = [](double t) { return std::isfinite(t) ? json(t - 273.15) : json(nullptr); };
  j["meetings"] = json::array();
  for (const auto& m : r.meetings)
    j["meetings"].push_back({{"time_s", m.time}, {"centroid_m", vec(m.centroid)}, {"area", m.area},
                             {"temperature_a_C", celsius(m.temperature_a)},
                             {"temperature_b_C", celsius(m.temperature_b)}, {"cold_shut", m.cold}});
  j["misruns"] = json::array();
  for (const auto& m : r.misruns)
    j["misruns"].push_back({{"volume", m.volume}, {"centroid_m", vec(m.centroid)}, {"bbox_min_m", vec(m.bbox_min)},
                            {"bbox_max_m", vec(m.bbox_max)}, {"frozen_share", m.frozen_share}});
  return j.dump(2) + "\n";
}

}  // namespace ladle::analysis
