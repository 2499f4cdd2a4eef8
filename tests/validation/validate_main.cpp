// SPDX-License-Identifier: MIT
// ladle-validate OUT_DIR REFDATA [--quick] [--only FAMILY]: the full-resolution validation runs
// of scripts/validate. Writes one CSV per curve and validation.json with the error figures.
// --only runs one family of scenarios (still_water, dam_break, lobovsky, poiseuille, fluidity),
// for a figure's rerun, into validation_FAMILY.json; scripts/validate runs them all.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios.hpp"

using namespace ladle;
using namespace ladle::validation;

namespace {
void write_curves(const std::filesystem::path& path, const std::string& header,
                  const std::vector<const Curve*>& curves) {
  std::ofstream out(path);
  out << header << "\n";
  size_t n = 0;
  for (auto* c : curves) n = std::max(n, c->x.size());
  for (size_t k = 0; k < n; ++k) {
    for (size_t c = 0; c < curves.size(); ++c) {
      if (c) out << ",";
      if (k < curves[c]->x.size()) out << curves[c]->x[k] << "," << curves[c]->y[k];
      else out << ",";
    }
    out << "\n";
  }
}
const char* wall_name(WallCondition w) { return w == WallCondition::FreeSlip ? "free_slip" : "no_slip"; }
}  // namespace

int main(int argc, char** argv) {
  const char* usage = "usage: ladle-validate OUT_DIR REFDATA_DIR [--quick] [--only FAMILY]\n";
  if (argc < 3) {
    std::fprintf(stderr, "%s", usage);
    return 2;
  }
  const std::filesystem::path out = argv[1];
  const std::string refdata = argv[2];
  bool quick = false;
  std::string only;
  const std::vector<std::string> families = {"still_water", "dam_break", "lobovsky", "poiseuille", "fluidity"};
  for (int a = 3; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--quick") {
      quick = true;
    } else if (arg == "--only" && a + 1 < argc &&
               std::find(families.begin(), families.end(), argv[a + 1]) != families.end()) {
      only = argv[++a];
    } else {
      std::string names;
      for (const std::string& f : families) names += (names.empty() ? "" : ", ") + f;
      std::fprintf(stderr, "ladle-validate: bad argument '%s' (families: %s)\n%s", arg.c_str(), names.c_str(), usage);
      return 2;
    }
  }
  auto wanted = [&](const char* family) { return only.empty() || only == family; };
  try {
    pair_precision_from_environment();  // refused before an hour of runs, not in the first one
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "ladle-validate: %s\n", e.what());
    return 2;
  }
  std::filesystem::create_directories(out);
  nlohmann::json j;
  // A scenario that stops (the instability guard, say) is recorded under its key with the
  // reason, and the others still run; the exit status says that one did not run through.
  bool all_ran = true;
  auto ran = [&](const std::string& key, auto& scenario) {
    try {
      run(scenario);
      return true;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "ladle-validate: %s did not run through: %s\n", key.c_str(), e.what());
      j[key] = {{"error", e.what()}};
      all_ran = false;
      return false;
    }
  };
  for (WallCondition wall : {WallCondition::FreeSlip, WallCondition::NoSlip}) {
    const std::string wn = wall_name(wall);
    // Variant 0: the defaults; 1: the relaxed packing; 2: particle shifting (2D free slip only);
    // 3: the relaxed packing with the Wendland C2 kernel at h = 1.4 dx (issue 16's still start),
    // in 3D settled for 1.2 s: at 0.6 s its tank still rings from the start.
    for (int dim : {2, 3})
      for (int variant : {0, 1, 2, 3}) {
        if (!wanted("still_water")) continue;
        if (variant == 2 && (dim != 2 || wall != WallCondition::FreeSlip)) continue;
        const InitialPacking packing = variant == 1 || variant == 3 ? InitialPacking::Relaxed : InitialPacking::Lattice;
        StillWater w;
        w.dimension = dim;
        w.wall = wall;
        w.packing = packing;
        if (variant == 2) w.shifting = ShiftingChoice::Fickian;
        if (variant == 3) w.kernel = KernelChoice::WendlandC2, w.h_ratio = 1.4;
        w.dx = dim == 2 ? (quick ? 0.004 : 0.002) : (quick ? 0.005 : 0.004);
        w.depth = dim == 2 ? 0.1 : 0.08;
        w.t_end = dim == 2 ? 1.5 : variant == 3 ? 1.2 : 0.6;
        const char* suffix = variant == 1 ? "_relaxed" : variant == 2 ? "_shifting" : variant == 3 ? "_relaxed_wendland" : "";
        const std::string key = "still_water_" + std::to_string(dim) + "d_" + wn + suffix;
        if (!ran(key, w)) continue;
        std::fprintf(stderr,
                     "still water %dD %s%s: surface %.5f m, worst pressure error %.4f (against the fill height %.4f), "
                     "max speed ratio %.5f (window %.5f), leaks %zu (%.0f s)\n",
                     dim, wn.c_str(), suffix, w.settled_surface, w.worst_pressure_error,
                     w.worst_pressure_error_fill_height, w.max_speed_ratio, w.window_max_speed_ratio, w.leaks,
                     w.wall_seconds);
        j[key] = {{"dx", w.dx}, {"depth", w.depth}, {"t_end", w.t_end}, {"h_ratio", w.h_ratio},
                  {"kernel", w.kernel == KernelChoice::WendlandC2 ? "wendland_c2" : "cubic_spline"},
                  {"settled_surface", w.settled_surface},
                  {"worst_pressure_error", w.worst_pressure_error},
                  {"worst_pressure_error_fill_height", w.worst_pressure_error_fill_height},
                  {"max_speed_ratio", w.max_speed_ratio}, {"window_max_speed_ratio", w.window_max_speed_ratio},
                  {"relax_sweeps", w.relaxed.sweeps}, {"relax_seconds", w.relaxed.seconds},
                  {"relax_residual_jittered", w.relaxed.residual_jittered}, {"relax_residual", w.relaxed.residual},
                  {"leaks", w.leaks}, {"steps", w.steps}, {"wall_seconds", w.wall_seconds}};
        write_curves(out / (key + ".csv"), "z_m,p_sim_Pa,z_m,p_exact_Pa", {&w.pressure_profile, &w.exact_profile});
      }
    for (int dim : {2, 3})
      for (bool shifting : {false, true}) {  // shifting: free slip only
        if (!wanted("dam_break") || (shifting && wall != WallCondition::FreeSlip)) continue;
        DamBreak d;
        d.refdata = refdata;
        d.wall = wall;
        d.dimension = dim;
        if (shifting) d.shifting = ShiftingChoice::Fickian;
        d.dx = d.a / (dim == 2 ? (quick ? 16 : 40) : (quick ? 8 : 16));
        const std::string key = "dam_break_" + std::to_string(dim) + "d_" + wn + (shifting ? "_shifting" : "");
        if (!ran(key, d)) continue;
        std::fprintf(stderr,
                     "dam break %dD %s%s: RMS vs PySPH %.4f, vs Lethe %.4f; aligned at one event %.4f, %.4f; leaks %zu "
                     "(%.0f s)\n",
                     dim, wn.c_str(), shifting ? " shifting" : "", d.rms_pysph, d.rms_lethe, d.aligned_pysph.rms,
                     d.aligned_lethe.rms, d.leaks, d.wall_seconds);
        auto aligned = [](const FrontAlignment& a) {
          return nlohmann::json{{"event_T", a.event_T}, {"event_z", a.event_z}, {"shift", a.shift}, {"rms", a.rms},
                                {"slope", a.slope},     {"slope_experiment", a.slope_experiment}, {"reached", a.reached}};
        };
        j[key] = {{"dx", d.dx}, {"rms_pysph", d.rms_pysph}, {"rms_lethe", d.rms_lethe},
                  {"aligned_pysph", aligned(d.aligned_pysph)}, {"aligned_lethe", aligned(d.aligned_lethe)},
                  {"leaks", d.leaks}, {"steps", d.steps}, {"wall_seconds", d.wall_seconds}};
        write_curves(out / (key + ".csv"), "T,Z_over_a", {&d.front});
      }
    for (bool fine : {false, true}) {  // the finer at H/100, free slip only (8.7 min here)
      if (!wanted("lobovsky") || (fine && wall != WallCondition::FreeSlip)) continue;
      const double dx = fine ? (quick ? 0.006 : 0.003) : (quick ? 0.01 : 0.005);
      Lobovsky l;
      l.refdata = refdata;
      l.wall = wall;
      l.dx = dx;
      l.t_star_end = 3.0;
      const std::string key = "lobovsky_" + wn + (fine ? "_fine" : "");
      if (!ran(key, l)) continue;
      std::fprintf(stderr,
                   "Lobovsky %s dx %g mm: sensor 2 first peak %.3f at t* %.3f (centre point %.3f); experiment median "
                   "%.3f at %.3f, band [%.3f, %.3f]; sensors 1, 3: %.3f, %.3f (%.0f s)\n",
                   wn.c_str(), dx * 1e3, l.peak_pressure, l.peak_time, l.point_peak, l.ref_peak_median,
                   l.ref_peak_time, l.ref_band_low, l.ref_band_high, l.peak1, l.peak3, l.wall_seconds);
      j[key] = {{"dx", l.dx}, {"peak_pressure", l.peak_pressure}, {"peak_time", l.peak_time},
                {"point_peak", l.point_peak}, {"sensor_diameter", l.sensor_diameter},
                {"peak_sensor1", l.peak1}, {"peak_sensor3", l.peak3},
                {"ref_peak_median", l.ref_peak_median}, {"ref_peak_time", l.ref_peak_time},
                {"ref_band_low", l.ref_band_low}, {"ref_band_high", l.ref_band_high},
                {"leaks", l.leaks}, {"steps", l.steps}, {"wall_seconds", l.wall_seconds}};
      write_curves(out / (key + ".csv"), "t_star,p2_star,t_star,p1_star,t_star,p3_star",
                   {&l.pressure, &l.sensor1, &l.sensor3});
    }
  }
  for (ViscosityModel m : {ViscosityModel::StrainRate, ViscosityModel::Morris}) {
    if (!wanted("poiseuille")) continue;
    Poiseuille p;
    p.model = m;
    p.dx = p.width / (quick ? 16 : 32);
    const std::string mn = m == ViscosityModel::StrainRate ? "strain_rate" : "morris";
    const std::string key = "poiseuille_" + mn;
    if (!ran(key, p)) continue;
    std::fprintf(stderr, "Poiseuille (%s): steady L2 %.4f, start-up worst L2 %.4f (%.0f s)\n", mn.c_str(), p.l2_error,
                 p.startup_worst_l2, p.wall_seconds);
    j[key] = {{"dx", p.dx}, {"l2_error", p.l2_error}, {"startup_worst_l2", p.startup_worst_l2},
                             {"leaks", p.leaks}, {"steps", p.steps}, {"wall_seconds", p.wall_seconds}};
    write_curves(out / (key + ".csv"), "y_m,u_sim,y_m,u_exact", {&p.profile, &p.exact});
  }
  // The head-fed fluidity channel at the case's dx (quick: twice it, the CI test's), three superheats.
  for (double superheat : {20.0, 40.0, 60.0}) {
    if (!wanted("fluidity")) continue;
    Fluidity f;
    f.case_file = std::string(LADLE_SOURCE_DIR) + "/data/cases/validation/fluidity-2d.toml";
    f.superheat = superheat;
    f.dx_scale = quick ? 2.0 : 1.0;
    const std::string key = "fluidity_" + std::to_string(int(superheat)) + "K";
    if (!ran(key, f)) continue;
    std::fprintf(stderr,
                 "fluidity %.0f K dx %g mm: flow length %.1f mm, stopped at %.3f s (%s), Flemings' t_f %.3f s, the "
                 "wall's bound %.3f s, held %.2f (%.0f s)\n",
                 superheat, f.dx * 1e3, f.length * 1e3, f.stop_time, f.stopped ? "still" : "moving at the end",
                 f.flemings_time, f.bound_time, f.held_share, f.wall_seconds);
    j[key] = {{"dx", f.dx}, {"superheat", superheat}, {"length", f.length}, {"stop_time", f.stop_time},
              {"flemings_time", f.flemings_time}, {"bound_time", f.bound_time}, {"stopped", f.stopped},
              {"held_share", f.held_share}, {"steps", f.steps}, {"wall_seconds", f.wall_seconds}};
    write_curves(out / (key + ".csv"), "t_s,front_m", {&f.front});
  }
  j["quick"] = quick;
  // One family's rerun leaves the full run's figures, which scripts/validate's report reads, alone.
  std::ofstream(out / (only.empty() ? "validation.json" : "validation_" + only + ".json")) << j.dump(2) << "\n";
  return all_ran ? 0 : 1;
}
