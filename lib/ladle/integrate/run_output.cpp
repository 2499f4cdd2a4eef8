// SPDX-License-Identifier: MIT
#include "ladle/integrate/run_output.hpp"

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "ladle/core/atomic_file.hpp"
#include "ladle/core/error.hpp"
#include "ladle/core/progress.hpp"
#include "ladle/integrate/simulation.hpp"
#include "ladle/io/point_cloud.hpp"

namespace ladle {
namespace {

std::string snapshot_name(int k) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "particles_%06d.vtp", k);
  return buf;
}

double read_cavity_volume(const std::filesystem::path& report_path) {
  std::ifstream in(report_path);
  if (!in) return 0.0;
  try {
    nlohmann::json j = nlohmann::json::parse(in);
    // 3D reports carry the volume, 2D ones the area of the slice (volume per unit depth).
    for (const char* key : {"cavity_volume_m3", "cavity_area_m2"})
      if (j.contains(key)) return j[key].get<double>();
  } catch (const std::exception&) {
  }
  return 0.0;
}

}  // namespace

RunResult run_case(const CaseConfig& config, const RunOptions& options) {
  const auto mesh_dir = config.mesh_dir();
  const auto run_dir = config.run_dir();
  // Input checks first, before any work or output: the mesh must exist, the run folder be creatable.
  if (!std::filesystem::exists(mesh_dir / "particles.vtp"))
    throw InputError((mesh_dir / "particles.vtp").string(), "", "missing (run ladle-mesh on the case first)");
  check_output_directory(run_dir, config.case_file.string(), "case.output");
  PointCloud mesh = read_vtp(mesh_dir / "particles.vtp");
  std::optional<ImageGrid> cavity;
  if (std::filesystem::exists(mesh_dir / "cavity.vti")) cavity = read_vti(mesh_dir / "cavity.vti");
  const double cavity_volume = read_cavity_volume(mesh_dir / "mesh_report.json");
  ensure_writable_directory(run_dir, config.case_file.string());
  if (config.threads > 0) omp_set_num_threads(config.threads);

  SolverSettings settings = SolverSettings::from_case(config);
  if (settings.periodic_axis >= 0) {
    // The period is the cavity's extent along the axis: the fluid lattice spans it exactly.
    const int a = settings.periodic_axis;
    double lo = 1e300, hi = -1e300;
    const auto& kind = mesh.require("kind", 1, (mesh_dir / "particles.vtp").string()).values;
    for (size_t i = 0; i < mesh.points.size(); ++i)
      if (kind[i] == 0) {
        lo = std::min(lo, mesh.points[i][a]);
        hi = std::max(hi, mesh.points[i][a]);
      }
    settings.periodic_lo = lo - 0.5 * config.dx;
    settings.periodic_hi = hi + 0.5 * config.dx;
  }
  Simulation sim(settings, mesh, cavity ? &*cavity : nullptr);

  // Weak compressibility needs c >= 10 |v|max: warn when the gate or free fall may exceed it.
  {
    double vmax = 0.0;
    for (const auto& g : sim.gates()) {
      double v = g.schedule.speed(0, g.open_area);
      for (auto& [t, vt] : g.schedule.table) v = std::max(v, vt);
      vmax = std::max(vmax, v);
    }
    double height = 0.0;
    if (cavity) height = cavity->spacing * std::max({cavity->cells[0], cavity->cells[1], cavity->cells[2]});
    const double fall = std::sqrt(2.0 * config.gravity.norm() * height);
    const double expected = std::max(vmax, fall);
    if (config.sound_speed < 10.0 * expected && !options.quiet)
      std::fprintf(stderr,
                   "ladle-solve: warning: sound speed %.3g m/s is below ten times the expected top speed %.3g m/s "
                   "(gate velocity, free fall over the mold height): density errors may exceed 1 %%\n",
                   config.sound_speed, expected);
  }

  write_text_atomically(run_dir / "case.resolved.toml", resolved_case_toml(config));
  std::vector<std::pair<double, std::string>> pvd;
  std::ostringstream log;
  log << "# ladle_format_version " << kFormatVersion << "\n"
      << "time_s,step,dt_s,dt_limit,fluid_count,kinetic_energy_J,max_speed_m_s,max_density_deviation,leaked,"
         "injected_volume,scheduled_volume\n";
  auto log_line = [&]() {
    const auto& dg = sim.diagnostics();
    double inj = 0, sched = 0;
    for (const auto& g : sim.gates()) {
      inj += g.injected_volume();
      sched += g.scheduled_volume;
    }
    char buf[400];
    std::snprintf(buf, sizeof buf, "%.9g,%lld,%.6g,%s,%zu,%.9g,%.6g,%.6g,%zu,%.9g,%.9g\n", sim.time(),
                  (long long)sim.step_count(), sim.last_dt(), std::string(limit_name(sim.last_limit())).c_str(),
                  sim.fluid().size(), dg.kinetic_energy, dg.max_speed, dg.max_density_deviation, sim.leaks().size(),
                  inj, sched);
    log << buf;
  };
  auto write_leaks = [&]() {
    std::ostringstream o;
    o << "# ladle_format_version " << kFormatVersion << "\ntime_s,id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s\n";
    for (const auto& l : sim.leaks())
      o << l.time << "," << l.id << "," << l.position.x() << "," << l.position.y() << "," << l.position.z() << ","
        << l.velocity.x() << "," << l.velocity.y() << "," << l.velocity.z() << "\n";
    write_text_atomically(run_dir / "leaks.csv", o.str());
  };
  int snapshot_index = 0;
  auto write_snapshot = [&]() {
    std::string name = snapshot_name(snapshot_index++);
    write_vtp(run_dir / name, sim.snapshot());
    pvd.emplace_back(sim.time(), name);
    write_pvd(run_dir / "particles.pvd", pvd);
    write_text_atomically(run_dir / "log.csv", log.str());
    write_leaks();
  };

  RunResult result;
  const double t_end = config.end_time;
  double next_output = sim.time();
  Progress progress("ladle-solve", t_end - config.start_time, options.log_interval_s);
  long long steps_at_last = 0;
  double wall_at_last = 0.0;
  const double eps = 1e-12;
  try {
    for (;;) {
      if (sim.time() >= next_output - eps) {
        if (sim.step_count() == 0) log_line();
        write_snapshot();
        next_output += config.output_interval;
      }
      if (sim.time() >= t_end - eps) {
        result.stop_reason = "end time";
        // The end time need not lie on the output grid: its state is always written.
        if (pvd.empty() || pvd.back().first < sim.time() - eps) write_snapshot();
        break;
      }
      if (cavity_volume > 0 && sim.fluid_volume() >= config.stop_fill_fraction * cavity_volume) {
        result.stop_reason = "fill fraction";
        write_snapshot();
        break;
      }
      if (options.stop && options.stop->load()) {
        result.stop_reason = "interrupted";
        write_snapshot();
        break;
      }
      sim.step(std::min(next_output, t_end) - sim.time());
      if (sim.step_count() % 100 == 0) log_line();
      if (!options.quiet) {
        double el = progress.elapsed_s();
        if (el - wall_at_last > 1.0) {
          double sps = double(sim.step_count() - steps_at_last) / (el - wall_at_last);
          steps_at_last = sim.step_count();
          wall_at_last = el;
          char detail[160];
          std::snprintf(detail, sizeof detail, "t=%.4gs step %lld, %.0f steps/s, %zu fluid", sim.time(),
                        (long long)sim.step_count(), sps, sim.fluid().size());
          progress.update(sim.time() - config.start_time, detail);
        }
      }
    }
  } catch (const InstabilityError&) {
    write_vtp(run_dir / "diagnostic.vtp", sim.snapshot());
    write_text_atomically(run_dir / "log.csv", log.str());
    write_leaks();
    throw;
  }
  log_line();
  write_text_atomically(run_dir / "log.csv", log.str());
  if (!options.quiet) progress.finish("(" + result.stop_reason + ")");

  result.time = sim.time();
  result.steps = sim.step_count();
  result.leaked = static_cast<long long>(sim.leaks().size());
  result.wall_seconds = progress.elapsed_s();
  nlohmann::json& j = result.summary;
  j["format_version"] = kFormatVersion;
  j["case"] = config.name;
  j["stop_reason"] = result.stop_reason;
  j["time_s"] = result.time;
  j["steps"] = result.steps;
  j["fluid_particles"] = sim.fluid().size();
  j["ghost_particles"] = sim.ghosts().size();
  j["wall_particles"] = sim.walls().size();
  j["leaked_particles"] = result.leaked;
  j["wall_seconds"] = result.wall_seconds;
  j["threads"] = omp_get_max_threads();
  j["fluid_volume"] = sim.fluid_volume();
  j["cavity_volume"] = cavity_volume;
  for (const auto& g : sim.gates())
    j["gates"].push_back({{"name", g.name},
                          {"injected_volume", g.injected_volume()},
                          {"scheduled_volume", g.scheduled_volume},
                          {"layer_volume", g.layer_volume()}});
  const auto& pt = sim.phase_times();
  j["phase_seconds"] = {{"predict", pt.predict}, {"sort", pt.sort},         {"ghosts", pt.ghosts},
                        {"rates", pt.rates},     {"integrate", pt.integrate}, {"inlet_and_leaks", pt.inlet}};
  // Upper bound: the particle count at the end times the steps (a fill grows from nothing).
  const double particle_steps = double(result.steps) * double(sim.fluid().size() + sim.ghosts().size());
  j["particle_steps_per_second_upper"] = result.wall_seconds > 0 ? particle_steps / result.wall_seconds : 0.0;
  write_text_atomically(run_dir / "run_summary.json", j.dump(2) + "\n");
  return result;
}

}  // namespace ladle
