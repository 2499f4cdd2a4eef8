// SPDX-License-Identifier: MIT
#include "post_app.hpp"

#include <cmath>

#include "ladle/analysis/particle_picture.hpp"
#include "ladle/analysis/raster.hpp"
#include "ladle/core/atomic_file.hpp"
#include "ladle/io/point_cloud.hpp"

#include "ladle/analysis/report.hpp"
#include "ladle/analysis/run_analysis.hpp"
#include "ladle/core/atomic_file.hpp"
#include "ladle/core/error.hpp"
#include "ladle/io/case_config.hpp"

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
/// post/pictures/particles_{speed,pressure}_t<time>.png of the snapshots nearest the asked times.
void write_particle_pictures(const CaseConfig& config, const PostAppOptions& options, std::FILE* out) {
  const auto series = read_pvd(config.run_dir() / "particles.pvd");
  const analysis::CavityMask mask = analysis::cavity_mask_from_grid(
      read_vti(config.mesh_dir() / "cavity.vti"), config.dimension, (config.mesh_dir() / "cavity.vti").string());
  const auto dir = config.post_dir() / "pictures";
  ensure_writable_directory(dir, "pictures");
  for (double t : options.picture_times) {
    size_t best = 0;
    for (size_t k = 0; k < series.size(); ++k)
      if (std::abs(series[k].first - t) < std::abs(series[best].first - t)) best = k;
    if (series.empty()) break;
    const PointCloud snap = read_vtp(series[best].second);
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "t%.3f", series[best].first);
    for (auto field : {analysis::ParticleField::Speed, analysis::ParticleField::Pressure}) {
      analysis::ParticlePictureOptions po;
      po.field = field;
      po.title = std::string("T ") + (stamp + 1) + " S";
      const std::string name = std::string("particles_") +
                               (field == analysis::ParticleField::Speed ? "speed_" : "pressure_") + stamp + ".png";
      const auto png = analysis::encode_png(analysis::render_particles(mask, snap, po));
      write_atomically(dir / name, [&](const std::filesystem::path& tmp) {
        std::FILE* f = std::fopen(tmp.c_str(), "wb");
        if (!f || std::fwrite(png.data(), 1, png.size(), f) != png.size()) throw std::runtime_error("cannot write " + name);
        std::fclose(f);
      });
    }
    if (!options.quiet) std::fprintf(out, "  pictures at t = %.3f s  %s\n", series[best].first, dir.c_str());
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
  const analysis::RunAnalysis run = analysis::analyze_case(config, p);
  analysis::write_run_outputs(run, dir);
  if (!options.picture_times.empty()) write_particle_pictures(config, options, out);
  if (!options.quiet) {
    std::fputs(analysis::summary_table(run).c_str(), out);
    std::fprintf(out, "  outputs               %s (report.html, pores.json, pores.csv, fill.csv, gates.csv, fill_time.vti%s)\n",
                 dir.string().c_str(), options.write_snapshots ? ", occupancy.pvd" : "");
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
                 "ladle-post: %zu of %zu runs ranked at fill fraction %.4f (%s): entrapped air there, then the time "
                 "to get there, then gate-velocity excess\n",
                 comparison.ranked(), runs.size(), comparison.fill_fraction,
                 comparison.named ? "--at-fill" : "the last that every run reaches");
    const double vs = runs[0].dimension == 2 ? 1e6 : 1e9;
    const char* vu = runs[0].dimension == 2 ? "mm2" : "mm3";
    for (size_t k = 0; k < comparison.entries.size(); ++k) {
      const analysis::CompareEntry& e = comparison.entries[k];
      const auto& r = runs[e.run];
      if (e.reaches)
        std::fprintf(out, "  %zu. %-24s at t = %.4g s: %d pore(s) %.4g %s; at the end %zu pore(s) %.4g %s, fill time %s\n",
                     k + 1, r.case_name.c_str(), e.time, e.pores, e.pore_volume * vs, vu, r.trapped().size(),
                     r.trapped_volume() * vs, vu,
                     r.time_filled >= 0 ? (std::to_string(r.time_filled) + " s").c_str() : "not reached");
      else
        std::fprintf(out, "  -. %-24s never reaches it (ends at %.4f)\n", r.case_name.c_str(), r.final_fill());
    }
    for (const std::string& w : comparison.warnings) std::fprintf(out, "  not comparable: %s\n", w.c_str());
    std::fprintf(out, "  report                %s\n", (output_dir / "compare.html").string().c_str());
  }
  return 0;
}

}  // namespace ladle
