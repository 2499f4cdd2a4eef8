// SPDX-License-Identifier: MIT
#include "ladle/integrate/run_output.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "ladle/core/atomic_file.hpp"
#include "ladle/core/error.hpp"
#include "ladle/core/progress.hpp"
#include "ladle/integrate/simulation.hpp"
#include "ladle/io/point_cloud.hpp"
#include "ladle/io/state_file.hpp"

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

constexpr const char* kCheckpointPrefix = "checkpoint_";
constexpr const char* kCheckpointSuffix = ".state";

std::string checkpoint_name(long long step) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s%012lld%s", kCheckpointPrefix, step, kCheckpointSuffix);
  return buf;
}

/// The run folder's checkpoints, newest (highest step) first.
std::vector<std::filesystem::path> list_checkpoints(const std::filesystem::path& run_dir) {
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(run_dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(kCheckpointPrefix, 0) == 0 && n.size() > std::string(kCheckpointSuffix).size() &&
        n.compare(n.size() - std::string(kCheckpointSuffix).size(), std::string::npos, kCheckpointSuffix) == 0)
      found.push_back(e.path());
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.filename() > b.filename(); });
  return found;
}

/// What a checkpoint must agree on with the case that resumes it: every setting except the
/// end time, the stop fill fraction, the instability guard's limits (a run stopped by the guard
/// can go on with a wider one), the thread count, the checkpoint intervals and where the files lie.
std::uint64_t case_fingerprint(CaseConfig c) {
  c.end_time = c.start_time + 1.0;
  c.stop_fill_fraction = 1.0;
  c.max_density_deviation = 1.0;
  c.min_time_step = 0.0;
  c.threads = 0;
  c.checkpoint_wall_interval = c.checkpoint_time_interval = 0.0;
  c.output_dir.clear();
  c.mold_file.clear();
  c.case_file.clear();
  const std::string text = resolved_case_toml(c);
  return fnv1a64(text.data(), text.size());
}

/// The run loop's own state, saved beside the Simulation's.
struct RunState {
  int snapshot_index = 0;
  double next_output = 0.0;
  double next_checkpoint_time = 0.0;
  std::vector<std::pair<double, std::string>> pvd;
  std::string log;

  void write(StateWriter& out) const {
    out.put(snapshot_index);
    out.put(next_output);
    out.put(next_checkpoint_time);
    out.put<std::uint64_t>(pvd.size());
    for (const auto& [t, name] : pvd) {
      out.put(t);
      out.put_string(name);
    }
    out.put_string(log);
  }
  void read(StateReader& in) {
    snapshot_index = in.get<int>();
    next_output = in.get<double>();
    next_checkpoint_time = in.get<double>();
    pvd.resize(in.get<std::uint64_t>());
    for (auto& [t, name] : pvd) {
      t = in.get<double>();
      name = in.get_string();
    }
    log = in.get_string();
  }
};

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

  // Temporaries of a run that was killed while writing (the atomic writes' <name>.tmp.<pid>).
  {
    std::error_code ec;
    std::vector<std::filesystem::path> stale;
    for (const auto& e : std::filesystem::directory_iterator(run_dir, ec))
      if (e.path().filename().string().find(".tmp.") != std::string::npos) stale.push_back(e.path());
    for (const auto& p : stale) std::filesystem::remove(p, ec);
  }
  // Restart: the newest checkpoint that reads back whole and belongs to this case and mesh.
  RunState state;
  std::filesystem::path resumed_from;
  const std::uint64_t fingerprint = case_fingerprint(config);
  const auto existing = list_checkpoints(run_dir);
  if (options.resume) {
    if (existing.empty())
      throw InputError(run_dir.string(), "--resume", "no checkpoint to resume from (none written yet)");
    std::string first_problem;
    for (const auto& path : existing) {
      try {
        StateReader in = read_state_file(path);
        if (in.get<std::uint64_t>() != fingerprint)
          throw StateFileError(
              "written for other case settings (only end_time, stop_fill_fraction, max_density_deviation, "
              "min_time_step, threads and [checkpoint] may change)");
        sim.read_state(in);
        state.read(in);
        if (!in.at_end()) throw StateFileError("unexpected bytes after the state");
        if (!options.quiet)
          std::fprintf(stderr, "ladle-solve: resuming from %s (t = %.6g s, step %lld)\n", path.filename().c_str(),
                       sim.time(), (long long)sim.step_count());
        resumed_from = path;
        break;
      } catch (const StateFileError& e) {
        if (first_problem.empty()) first_problem = path.string() + ": " + e.what();
        if (&path != &existing.back())
          std::fprintf(stderr, "ladle-solve: warning: checkpoint %s is unusable (%s); trying the older one\n",
                       path.filename().c_str(), e.what());
      }
    }
    if (resumed_from.empty()) throw InputError(first_problem + " (no usable checkpoint to resume from)");
  } else {
    if (!existing.empty() && !options.quiet)
      std::fprintf(stderr,
                   "ladle-solve: warning: %s holds checkpoints of an earlier run; starting over (--resume continues "
                   "it), this run's first checkpoint replaces them\n",
                   run_dir.c_str());
    state.next_output = sim.time();
    state.next_checkpoint_time = sim.time() + config.checkpoint_time_interval;
    state.log = "# ladle_format_version " + std::to_string(kFormatVersion) + "\n" +
                "time_s,step,dt_s,dt_limit,fluid_count,kinetic_energy_J,max_speed_m_s,max_density_deviation,leaked,"
                "injected_volume,scheduled_volume,wall_contacts\n";
  }
  std::ostringstream log;
  log << state.log;
  std::vector<std::filesystem::path> kept;  // this run's checkpoints, oldest first
  if (!resumed_from.empty()) kept.push_back(resumed_from);
  auto write_checkpoint = [&]() {
    state.log = log.str();
    StateWriter out;
    out.put(fingerprint);
    sim.write_state(out);
    state.write(out);
    const auto path = run_dir / checkpoint_name(sim.step_count());
    write_state_file(path, out);
    if (kept.empty() || kept.back() != path) kept.push_back(path);
    // Keep the newest two of this run; anything else (older ones, an earlier run's) goes.
    while (kept.size() > 2) kept.erase(kept.begin());
    for (const auto& old : list_checkpoints(run_dir))
      if (std::find(kept.begin(), kept.end(), old) == kept.end()) std::filesystem::remove(old);
  };

  write_text_atomically(run_dir / "case.resolved.toml", resolved_case_toml(config));
  auto& pvd = state.pvd;
  auto log_line = [&]() {
    const auto& dg = sim.diagnostics();
    double inj = 0, sched = 0;
    for (const auto& g : sim.gates()) {
      inj += g.injected_volume();
      sched += g.scheduled_volume;
    }
    char buf[400];
    std::snprintf(buf, sizeof buf, "%.9g,%lld,%.6g,%s,%zu,%.9g,%.6g,%.6g,%zu,%.9g,%.9g,%lld\n", sim.time(),
                  (long long)sim.step_count(), sim.last_dt(), std::string(limit_name(sim.last_limit())).c_str(),
                  sim.fluid().size(), dg.kinetic_energy, dg.max_speed, dg.max_density_deviation, sim.leaks().size(),
                  inj, sched, (long long)sim.wall_contacts());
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
  int& snapshot_index = state.snapshot_index;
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
  double& next_output = state.next_output;
  Progress progress("ladle-solve", t_end - config.start_time, options.log_interval_s);
  long long steps_at_last = sim.step_count();
  double wall_at_last = 0.0, wall_at_checkpoint = 0.0;
  const double eps = 1e-12;
  // A checkpoint holds the loop's state before the stop's own snapshot, so a resumed or
  // extended run (a later --end-time) goes on as if it had never stopped.
  auto checkpoint_then_snapshot = [&](bool always) {
    write_checkpoint();
    if (always || pvd.empty() || pvd.back().first < sim.time() - eps) write_snapshot();
  };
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
        checkpoint_then_snapshot(false);
        break;
      }
      if (cavity_volume > 0 && sim.fluid_volume() >= config.stop_fill_fraction * cavity_volume) {
        result.stop_reason = "fill fraction";
        checkpoint_then_snapshot(true);
        break;
      }
      if (options.stop && options.stop->load()) {
        result.stop_reason = "interrupted";
        checkpoint_then_snapshot(true);
        break;
      }
      const bool by_time = config.checkpoint_time_interval > 0 && sim.time() >= state.next_checkpoint_time - eps;
      const bool by_wall = config.checkpoint_wall_interval > 0 &&
                           progress.elapsed_s() - wall_at_checkpoint >= config.checkpoint_wall_interval;
      if (by_time || by_wall) {
        while (config.checkpoint_time_interval > 0 && state.next_checkpoint_time <= sim.time() + eps)
          state.next_checkpoint_time += config.checkpoint_time_interval;
        write_checkpoint();
        wall_at_checkpoint = progress.elapsed_s();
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
  j["wall_contacts"] = sim.wall_contacts();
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
