// SPDX-License-Identifier: MIT
#include "post_app.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "ladle/analysis/bubble_table.hpp"
#include "ladle/analysis/particle_picture.hpp"
#include "ladle/analysis/raster.hpp"
#include "ladle/core/atomic_file.hpp"
#include "ladle/io/point_cloud.hpp"

#include "ladle/analysis/report.hpp"
#include "ladle/analysis/run_analysis.hpp"
#include "ladle/core/error.hpp"
#include "ladle/core/text.hpp"
#include "ladle/io/case_config.hpp"
#include "ladle/render/headless.hpp"
#include "ladle/render/paraview_state.hpp"
#include "ladle/render/post_pictures.hpp"
#include "ladle/render/scene.hpp"

namespace ladle {
namespace {

analysis::PostOptions to_options(const PostAppOptions& o) {
  analysis::PostOptions p;
  p.fill_threshold = o.fill_threshold;
  p.late_fraction = o.late_fraction;
  p.progress = !o.quiet;
  return p;
}

void check_options(const PostAppOptions& o) {
  if (o.fill_threshold > 1.0) throw InputError("--fill-threshold", "", "must lie in [0, 1]");
  if (!(o.late_fraction > 0.0 && o.late_fraction <= 1.0)) throw InputError("--late-fraction", "", "must lie in (0, 1]");
  if (o.at_fill && !(*o.at_fill > 0.0 && *o.at_fill <= 1.0)) throw InputError("--at-fill", "", "must lie in (0, 1]");
}

}  // namespace

namespace {

/// The rendered pictures' camera "up": against gravity (z when there is none).
Vec3 picture_up(const CaseConfig& config) {
  const Vec3 g = config.run_gravity();
  return g.norm() > 0 ? Vec3(-g.normalized()) : Vec3(Vec3::UnitZ());
}

/// The snapshot of `series` nearest to time t.
size_t nearest_snapshot(const std::vector<std::pair<double, std::filesystem::path>>& series, double t) {
  size_t best = 0;
  for (size_t k = 0; k < series.size(); ++k)
    if (std::abs(series[k].first - t) < std::abs(series[best].first - t)) best = k;
  return best;
}

/// post/pictures/particles_{speed,pressure}_t<time>.png of the snapshots nearest the asked times,
/// and particles_temperature_t<time>.png where the snapshots carry temperatures: rendered (discs
/// or balls of the particles' size) when `display` is there, else the plain ones. The temperature
/// has one scale for every picture and run of a metal, from its solidus to 100 K over its
/// liquidus (or to the hottest pour or start), so that a warm and a cold pour read alike.
void write_particle_pictures(const CaseConfig& config, const PostAppOptions& options, bool rendered, std::FILE* out) {
  const auto series = read_pvd(config.run_dir() / "particles.pvd");
  if (series.empty()) return;
  const analysis::CavityMask mask = analysis::cavity_mask_from_grid(
      read_vti(config.mesh_dir() / "cavity.vti"), config.dimension, (config.mesh_dir() / "cavity.vti").string());
  const auto dir = config.post_dir() / "pictures";
  ensure_writable_directory(dir, "pictures");
  std::unique_ptr<render::Renderer> renderer;
  if (rendered) renderer = std::make_unique<render::Renderer>(mask);
  const ThermalSettings& th = config.thermal;
  double hottest = std::max(th.pour_temperature, th.initial_temperature);
  for (const auto& row : th.pour_schedule) hottest = std::max(hottest, double(row.second));
  const double temperature_low = th.solidus - 273.15, temperature_high = std::max(hottest, th.liquidus + 100.0) - 273.15;
  for (double t : options.picture_times) {
    const auto& [time, file] = series[nearest_snapshot(series, t)];
    const PointCloud snap = read_vtp(file);
    const std::string stamp = printf_string("t%.3f", time);
    std::vector<analysis::ParticleField> fields = {analysis::ParticleField::Speed, analysis::ParticleField::Pressure};
    if (snap.find("temperature")) fields.push_back(analysis::ParticleField::Temperature);
    for (auto field : fields) {
      const bool speed = field == analysis::ParticleField::Speed, hot = field == analysis::ParticleField::Temperature;
      const std::string name =
          std::string("particles_") + (speed ? "speed_" : hot ? "temperature_" : "pressure_") + stamp + ".png";
      analysis::ParticlePictureOptions po;
      po.field = field;
      if (hot) po.low = temperature_low, po.high = temperature_high;
      if (!renderer) {
        po.title = "T " + stamp.substr(1) + " S";
        write_bytes_atomically(dir / name, analysis::encode_png(analysis::render_particles(mask, snap, po)));
        continue;
      }
      render::ParticleScene scene;
      const analysis::ParticleValues values = analysis::particle_values(snap, po);
      for (size_t i : values.fluid) scene.position.push_back(snap.points[i]);
      scene.value = values.value;
      scene.low = values.low;
      scene.high = values.high;
      scene.value_name = speed ? "speed, m/s" : hot ? "temperature, deg C" : "pressure, Pa";
      scene.radius = 0.5 * config.dx;
      scene.title = printf_string("t = %.3f s", time);
      const render::Frame frame = render::cavity_frame(mask, render::picture_side(mask), picture_up(config));
      write_bytes_atomically(dir / name, analysis::encode_png(renderer->particles(scene, frame)));
    }
    if (!options.quiet) std::fprintf(out, "  pictures at t = %.3f s  %s\n", time, dir.c_str());
  }
}

/// post/open_in_paraview.py, once the files it opens are written.
void write_paraview_script(const CaseConfig& config, const PostAppOptions& options) {
  render::ParaviewInputs in;
  in.case_name = config.name;
  in.dimension = config.dimension;
  in.dx = config.dx;
  in.script = config.post_dir() / "open_in_paraview.py";
  in.particles_pvd = config.run_dir() / "particles.pvd";
  in.cavity_vti = config.mesh_dir() / "cavity.vti";
  in.fill_time_vti = config.post_dir() / "fill_time.vti";
  if (options.write_snapshots) in.occupancy_pvd = config.post_dir() / "occupancy.pvd";
  write_text_atomically(in.script, render::paraview_state_script(in));
}

/// The display for the rendered pictures, or null with the reason printed (the report then
/// keeps its plain pictures).
std::unique_ptr<render::HeadlessDisplay> open_display(const PostAppOptions& options, std::string* note) {
  if (!options.render_pictures) {
    *note = "Rendered pictures were turned off (--no-pictures).";
    return nullptr;
  }
  try {
    return std::make_unique<render::HeadlessDisplay>();
  } catch (const render::RenderUnavailable& e) {
    std::fprintf(stderr, "ladle-post: warning: %s; the report keeps its plain pictures\n", e.what());
    *note = e.what();
    return nullptr;
  }
}

}  // namespace

int run_post_app(const std::filesystem::path& case_file, const PostAppOptions& options, std::FILE* out) {
  check_options(options);
  const CaseConfig config = read_case(case_file);
  const auto dir = config.post_dir();  // created once the inputs are known to exist
  check_output_directory(dir, config.case_file.string(), "case.output");  // but refused before any work
  analysis::PostOptions p = to_options(options);
  if (options.write_snapshots) p.snapshot_dir = dir;
  std::string note;
  const std::unique_ptr<render::HeadlessDisplay> display = open_display(options, &note);
  std::unique_ptr<render::PostPictures> pictures;
  if (display) {
    render::PicturePlan plan;
    plan.views = config.picture_views;
    plan.up = picture_up(config);
    plan.atmospheric_pressure = config.air.atmospheric_pressure;
    if (!options.picture_times.empty() && std::filesystem::exists(config.run_dir() / "particles.pvd")) {
      // the metal at the particle pictures' snapshots
      const auto series = read_pvd(config.run_dir() / "particles.pvd");
      for (double t : options.picture_times)
        if (!series.empty()) plan.timed_snapshots.push_back(int(nearest_snapshot(series, t)));
    }
    auto bubbles = analysis::read_bubbles_csv(config.run_dir() / "bubbles.csv");
    p.on_snapshot = [&pictures, plan, bubbles = std::move(bubbles)](const analysis::SnapshotView& v) {
      if (!pictures) pictures = std::make_unique<render::PostPictures>(*v.mask, bubbles, plan);
      pictures->on_snapshot(v);
    };
  }
  analysis::RunAnalysis run = analysis::analyze_case(config, p);
  if (pictures) pictures->finish(run, dir);
  else run.pictures_note = note;
  run.paraview_script = std::filesystem::absolute(dir / "open_in_paraview.py").lexically_normal().string();
  analysis::write_run_outputs(run, dir);
  write_paraview_script(config, options);
  if (!options.picture_times.empty()) write_particle_pictures(config, options, display != nullptr, out);
  if (!options.quiet) {
    std::fputs(analysis::summary_table(run).c_str(), out);
    std::fprintf(out, "  outputs               %s (report.html, pores.json, pores.csv, fill.csv, gates.csv, fill_time.vti%s%s)\n",
                 dir.string().c_str(), run.hot_metal ? ", fill_temperature.vti, hot_metal.json" : "",
                 options.write_snapshots ? ", occupancy.pvd" : "");
    if (pictures)
      std::fprintf(out, "  pictures              %s (rendered in %s; the fill: %s)\n", (dir / "pictures").string().c_str(),
                   pictures->timing().c_str(), run.animation.empty() ? "none" : (dir / run.animation).string().c_str());
    std::fprintf(out, "  in ParaView           paraview --script=%s\n", run.paraview_script.c_str());
  }
  return 0;
}

int run_compare_app(const std::vector<std::filesystem::path>& case_files, const std::filesystem::path& output_dir,
                    const PostAppOptions& options, std::FILE* out) {
  check_options(options);
  if (case_files.size() < 2) throw InputError("--compare", "", "needs at least two case files");
  if (output_dir.empty()) throw InputError("--compare", "", "needs --output DIR");
  std::vector<CaseConfig> configs;
  for (const auto& f : case_files) configs.push_back(read_case(f));
  ensure_writable_directory(output_dir, "compare output directory");
  std::vector<analysis::RunAnalysis> runs;
  for (const auto& c : configs) {
    if (c.dimension != configs[0].dimension)
      throw InputError(c.case_file.string(), "case.dimension", "differs from " + configs[0].case_file.string());
    runs.push_back(analysis::analyze_case(c, to_options(options)));
  }
  const analysis::Comparison comparison = analysis::compare_runs(runs, options.at_fill.value_or(0.0));
  write_text_atomically(output_dir / "compare.csv", analysis::compare_csv(runs, comparison));
  write_text_atomically(output_dir / "compare.html", analysis::render_compare_html(runs, comparison));
  if (!options.quiet) {
    std::fprintf(out,
                 "ladle-post: %zu of %zu runs ranked at fill fraction %.4f (%s): misruns at the end, then cold-shut "
                 "candidates there, then entrapped air there, then the time to get there, then gate-velocity excess\n",
                 comparison.ranked(), runs.size(), comparison.fill_fraction,
                 comparison.named ? "--at-fill" : "the last that every run reaches");
    const double vs = runs[0].dimension == 2 ? 1e6 : 1e9;
    const char* vu = runs[0].dimension == 2 ? "mm2" : "mm3";
    for (size_t k = 0; k < comparison.entries.size(); ++k) {
      const analysis::CompareEntry& e = comparison.entries[k];
      const auto& r = runs[e.run];
      const std::string hot =
          r.hot_metal ? printf_string("%d misrun(s) %.4g %s at the end; ", e.misruns, e.misrun_volume * vs, vu) : "";
      if (e.reaches)
        std::fprintf(out, "  %zu. %-24s %sat t = %.4g s: %s%d pore(s) %.4g %s; at the end %zu pore(s) %.4g %s, fill time %s\n",
                     k + 1, r.case_name.c_str(), hot.c_str(), e.time,
                     r.hot_metal ? printf_string("%d cold-shut candidate(s), ", e.cold_shuts).c_str() : "", e.pores,
                     e.pore_volume * vs, vu, r.trapped().size(), r.trapped_volume() * vs, vu,
                     r.time_filled >= 0 ? (std::to_string(r.time_filled) + " s").c_str() : "not reached");
      else
        std::fprintf(out, "  -. %-24s %snever reaches it (ends at %.4f)\n", r.case_name.c_str(), hot.c_str(),
                     r.final_fill());
    }
    for (const std::string& w : comparison.warnings) std::fprintf(out, "  not comparable: %s\n", w.c_str());
    std::fprintf(out, "  report                %s\n", (output_dir / "compare.html").string().c_str());
  }
  return 0;
}

}  // namespace ladle
