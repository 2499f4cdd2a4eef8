// SPDX-License-Identifier: MIT
#include "solve_app.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <map>
#include <optional>
#include <regex>
#include <sstream>

#include "ladle/core/atomic_file.hpp"
#include "ladle/core/error.hpp"
#include "ladle/core/hash.hpp"
#include "ladle/core/progress.hpp"
#include "ladle/core/text.hpp"
#include "ladle/integrate/simulation.hpp"
#include "ladle/io/case_keys.hpp"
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

/// A checkpoint's name ends in ".state" on one rank, ".rank<r>-of-<n>.state" on several.
std::string checkpoint_suffix(const RankExchange& ranks) {
  if (ranks.ranks() == 1) return kCheckpointSuffix;
  return ".rank" + std::to_string(ranks.rank()) + "-of-" + std::to_string(ranks.ranks()) + kCheckpointSuffix;
}

std::string checkpoint_name(long long step, const RankExchange& ranks) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s%012lld", kCheckpointPrefix, step);
  return buf + checkpoint_suffix(ranks);
}

/// This rank's checkpoints in the run folder, newest (highest step) first.
std::vector<std::filesystem::path> list_checkpoints(const std::filesystem::path& run_dir, const RankExchange& ranks) {
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  const std::string prefix(kCheckpointPrefix), suffix = checkpoint_suffix(ranks);
  for (const auto& e : std::filesystem::directory_iterator(run_dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.size() <= prefix.size() + suffix.size() || n.rfind(prefix, 0) != 0 ||
        n.compare(n.size() - suffix.size(), std::string::npos, suffix) != 0)
      continue;
    const std::string step = n.substr(prefix.size(), n.size() - prefix.size() - suffix.size());
    if (std::all_of(step.begin(), step.end(), [](char c) { return c >= '0' && c <= '9'; })) found.push_back(e.path());
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.filename() > b.filename(); });
  return found;
}

long long checkpoint_step(const std::filesystem::path& path) {
  return std::stoll(path.filename().string().substr(std::string(kCheckpointPrefix).size(), 12));
}

/// What a checkpoint must agree on with the case that resumes it: every setting except the
/// end time, the stop fill fraction, the instability guard's limits (a run stopped by the guard
/// can go on with a wider one), the thread count, [parallel], the checkpoint intervals and where
/// the files lie.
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
  // [post] is ladle-post's alone: a changed critical velocity or camera must not refuse a
  // checkpoint. The views line is left out of the text, not set to its default, so that the
  // checkpoints written before the key existed still resume.
  c.critical_gate_velocity = CaseConfig{}.critical_gate_velocity;
  std::string text = resolved_case_toml(c);
  if (const auto at = text.find("\nviews = "); at != std::string::npos) text.erase(at + 1, text.find('\n', at + 1) - at);
  // [parallel] steers only how ranks share the work, like `threads` (and checkpoints written
  // before it existed still resume): left out of the text.
  if (const auto at = text.find("\n[parallel]\n"); at != std::string::npos)
    text.erase(at + 1, text.find("\n[", at + 1) - at);
  return fnv1a64(text.data(), text.size());
}

/// The run loop's own state, saved beside the Domain's.
struct RunState {
  int snapshot_index = 0;
  double next_output = 0.0;
  double next_checkpoint_time = 0.0;
  std::vector<std::pair<double, std::string>> pvd;
  std::string log;
  std::string bubbles;  ///< bubbles.csv so far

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
    out.put_string(bubbles);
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
    bubbles = in.get_string();
  }
};

/// One run of ladle-solve, from the mesh to run_summary.json.
class SolveRun {
 public:
  SolveRun(const CaseConfig& config, const RunOptions& options);
  RunResult run();

 private:
  void warn_sound_speed() const;
  void report_relaxed_start() const;
  void warn_vents_outside_mold() const;
  void warn_cold_pour() const;
  void warn_mixed_precision() const;
  void remove_stale_temporaries() const;
  void resume_from_checkpoint();
  void start_fresh();
  void write_checkpoint();
  void log_line();
  void write_leaks() const;
  void add_bubble_rows();
  void write_snapshot();
  /// The stop reason, or empty to go on; writes what a stop writes.
  std::string stop_reason();
  void checkpoint_on_schedule();
  void show_progress();
  nlohmann::json summary(const RunResult& r) const;

  static constexpr double kEps = 1e-12;
  /// Every rank's view of the run: global sums (one rank: the values themselves).
  const RankExchange& ranks() const { return sim_->ranks(); }
  bool root() const { return sim_->ranks().rank() == 0; }
  /// The fluid particles of every rank, and their volume.
  double fluid_count() const { return ranks().sum(double(sim_->fluid().size())); }
  PointCloud snapshot() const;
  bool try_checkpoint(const std::filesystem::path& path);
  bool resume_from_other_ranks();

  CaseConfig config_;  ///< as read, with the sound speed resolved
  bool sound_speed_auto_ = false;
  ExpectedSpeed expected_speed_;
  const RunOptions& options_;
  bool quiet_ = false;  ///< options' quiet, or a rank other than 0
  std::unique_ptr<RankExchange> rank_exchange_;  ///< MPI runs on several ranks; null on one
  double global_fluid_ = 0;  ///< fluid particles on all ranks at the last log line (progress bar)
  const std::filesystem::path run_dir_;
  std::optional<ImageGrid> cavity_;
  double cavity_volume_ = 0.0;
  std::unique_ptr<Simulation> sim_;
  std::uint64_t fingerprint_ = 0;
  RunState state_;
  std::ostringstream log_;
  std::vector<std::filesystem::path> kept_;  ///< this run's checkpoints, oldest first
  std::optional<Progress> progress_;  ///< from the first step on: its clock is the run's wall time
  long long steps_at_last_ = 0;
  double wall_at_last_ = 0.0, wall_at_checkpoint_ = 0.0;
};

SolveRun::SolveRun(const CaseConfig& config, const RunOptions& options)
    : config_(config),
      options_(options),
      quiet_(options.quiet),
      run_dir_(config.run_dir()) {
  const auto mesh_dir = config.mesh_dir();
  const auto mesh_file = mesh_dir / "particles.vtp";
  // Input checks first, before any work or output: the mesh must exist, the run folder be creatable.
  if (!std::filesystem::exists(mesh_file)) throw InputError(mesh_file.string(), "", "missing (run ladle-mesh on the case first)");
  check_output_directory(run_dir_, config.case_file.string(), "case.output");
  PointCloud mesh = read_vtp(mesh_file);
  SolverSettings settings = SolverSettings::from_case(config);
  settings.check_mesh(mesh, mesh_file.string());
  if (std::filesystem::exists(mesh_dir / "cavity.vti")) cavity_ = read_vti(mesh_dir / "cavity.vti");
  cavity_volume_ = read_cavity_volume(mesh_dir / "mesh_report.json");
  ensure_writable_directory(run_dir_, config.case_file.string());
  if (options.make_ranks) rank_exchange_ = options.make_ranks(settings);
  if (rank_exchange_ && rank_exchange_->ranks() == 1) rank_exchange_.reset();  // the serial run, unchanged
  if (rank_exchange_) {
    if (rank_exchange_->rank() != 0) quiet_ = true;
    if (settings.needs_strain())
      throw InputError(config.case_file.string(), "[fluid] viscosity_model",
                       "the strain-rate viscosity does not run on several MPI ranks yet (its strain would need a second "
                       "halo exchange); use \"artificial\" or one rank");
    if (settings.periodic_axis >= 0)
      throw InputError(config.case_file.string(), "[solver] periodic",
                       "periodic runs (the validation channels) run on one rank only");
    if (settings.thermal.enabled())
      throw InputError(config.case_file.string(), "[thermal] model",
                       "the energy equation runs on one rank only yet (its halo would carry the enthalpy); use one "
                       "rank");
  }
  if (config.threads > 0) omp_set_num_threads(config.threads);
  else if (rank_exchange_) omp_set_num_threads(std::max(1, omp_get_num_procs() / rank_exchange_->ranks()));
  settings.set_period_from_mesh(mesh, mesh_file.string());
  sound_speed_auto_ = settings.sound_speed == kAutoValue;
  expected_speed_ = settings.resolve_sound_speed(mesh, mesh_file.string());
  config_.sound_speed = settings.sound_speed;
  sim_ = std::make_unique<Simulation>(settings, mesh, cavity_ ? &*cavity_ : nullptr,
                                      options.resume ? StartFrom::Checkpoint : StartFrom::Mesh, rank_exchange_.get());
  // The guard and the air model keep what they need of the image; the rest of the run reads
  // only its place and size. Its fields are 16 bytes a cell at dx/2: in 3D more than the solver.
  if (cavity_) cavity_->fields.clear();
  fingerprint_ = case_fingerprint(config_);
}

// Weak compressibility needs c0 >= 10 |v|max (sound_speed.hpp). "auto" says what it chose; a
// number below the rule is a warning even with --quiet, since impacts may end the run.
void SolveRun::warn_sound_speed() const {
  const ExpectedSpeed& top = expected_speed_;
  if (sound_speed_auto_) {
    if (!quiet_)
      std::fprintf(stderr, "ladle-solve: sound speed auto: %.4g m/s, ten times the expected top speed %.3g m/s (%s)\n",
                   config_.sound_speed, top.speed, top.source.c_str());
  } else if (root() && config_.sound_speed < kSoundSpeedFactor * top.speed) {
    std::fprintf(stderr,
                 "ladle-solve: warning: %s: [fluid] sound_speed %.4g m/s is below ten times the expected top speed "
                 "%.3g m/s (%s): density errors may pass 1 %% and impacts may trip the guard; \"auto\" would choose "
                 "%.4g m/s\n",
                 config_.case_file.c_str(), config_.sound_speed, top.speed, top.source.c_str(), top.auto_sound_speed());
  }
}

// The relaxation of the initial blocks costs start-up time: say how much (integrate/relaxed_start.hpp).
void SolveRun::report_relaxed_start() const {
  const RelaxedStart& r = sim_->relaxed_start();
  if (quiet_ || r.particles == 0 || options_.resume) return;
  std::fprintf(stderr,
               "ladle-solve: initial packing relaxed: %zu fluid particles in %d sweeps, %.2f s (max |grad C| h %.2g "
               "to %.2g, mean move %.2f dx)\n",
               r.particles, r.sweeps, r.seconds, r.residual_jittered, r.residual, r.mean_displacement);
}

// A [[vent]] box that misses the cavity grid vents nothing: the air it was meant for is trapped.
void SolveRun::warn_vents_outside_mold() const {
  if (!cavity_ || quiet_) return;
  const int d = config_.dimension;
  const auto boxes = config_.run_vent_boxes();
  for (size_t v = 0; v < boxes.size(); ++v) {
    bool overlaps = true;
    for (int a = 0; a < d; ++a) {
      const double lo = cavity_->origin[a], hi = lo + cavity_->spacing * cavity_->cells[size_t(a)];
      overlaps = overlaps && boxes[v].max[a] >= lo && boxes[v].min[a] <= hi;
    }
    if (!overlaps)
      std::fprintf(stderr,
                   "ladle-solve: warning: %s: vent '%s' lies outside the mold's bounding box: it vents no air\n",
                   config_.case_file.c_str(), config_.vents[v].name.c_str());
  }
}

// Metal poured below its liquidus enters partly solid: allowed (a study of a cold pour), but
// rarely meant.
void SolveRun::warn_cold_pour() const {
  const ThermalSettings& t = config_.thermal;
  if (!t.enabled() || !root()) return;
  Real coldest = t.pour_temperature;
  for (const auto& row : t.pour_schedule) coldest = std::min(coldest, row.second);
  if (coldest < t.liquidus)
    std::fprintf(stderr,
                 "ladle-solve: warning: %s: [thermal] the pour temperature %.1f °C is below the liquidus %.1f °C: the "
                 "metal enters partly solid\n",
                 config_.case_file.c_str(), coldest - 273.15, t.liquidus - 273.15);
}

// The mixed-precision pair terms are an option whose validation gate is not passed (issue 18):
// say so even with --quiet, as for the sound speed, since a run may stop on the guard.
void SolveRun::warn_mixed_precision() const {
  if (config_.pair_precision != PairPrecision::Mixed || !root()) return;
  std::fprintf(stderr,
               "ladle-solve: warning: %s: [solver] pair_precision = \"mixed\" is experimental: it has not passed its "
               "validation gate (2 of 7 draws of the seed fill stopped on the instability guard, none of 13 in "
               "double; docs/seed-reproduction.md)\n",
               config_.case_file.c_str());
}

// Temporaries of a run that was killed while writing (the atomic writes' <name>.tmp.<pid>).
void SolveRun::remove_stale_temporaries() const {
  std::error_code ec;
  std::vector<std::filesystem::path> stale;
  for (const auto& e : std::filesystem::directory_iterator(run_dir_, ec))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) stale.push_back(e.path());
  for (const auto& p : stale) std::filesystem::remove(p, ec);
}

// Reads one checkpoint of this rank; false (and a warning) when it is unusable.
bool SolveRun::try_checkpoint(const std::filesystem::path& path) {
  try {
    if (!std::filesystem::exists(path)) throw StateFileError("missing");
    StateReader in = read_state_file(path);
    if (in.get<std::uint64_t>() != fingerprint_)
      throw StateFileError(
          "written for other case settings (only end_time, stop_fill_fraction, max_density_deviation, "
          "min_time_step, threads and [checkpoint] may change)");
    sim_->read_state(in);
    state_.read(in);
    if (!in.at_end()) throw StateFileError("unexpected bytes after the state");
    return true;
  } catch (const StateFileError& e) {
    std::fprintf(stderr, "ladle-solve: warning: checkpoint %s is unusable (%s)\n", path.filename().c_str(), e.what());
    return false;
  }
}

// The newest checkpoint that reads back whole on every rank and belongs to this case and mesh.
// With several ranks they agree on the step: the newest each has, the oldest of those first
// tried, and an older one while any rank cannot read its part.
void SolveRun::resume_from_checkpoint() {
  const auto existing = list_checkpoints(run_dir_, ranks());
  const std::string none = "no checkpoint to resume from";
  if (ranks().max(existing.empty() ? 1.0 : 0.0) > 0) {
    if (resume_from_other_ranks()) return;
    const std::string others = ranks().ranks() > 1 ? " by " + std::to_string(ranks().ranks()) + " ranks" : "";
    throw InputError(run_dir_.string(), "--resume", none + " (none written" + others + " yet)");
  }
  long long below = std::numeric_limits<long long>::max();
  for (;;) {
    long long mine = -1;
    for (const auto& path : existing)
      if (checkpoint_step(path) < below) {
        mine = checkpoint_step(path);
        break;
      }
    const long long step = (long long)ranks().min(double(mine));
    if (step < 0) throw InputError(run_dir_.string(), "--resume", none + " (no usable checkpoint left)");
    const auto path = run_dir_ / checkpoint_name(step, ranks());
    if (ranks().min(try_checkpoint(path) ? 1.0 : 0.0) > 0) {
      if (!quiet_)
        std::fprintf(stderr, "ladle-solve: resuming from %s (t = %.6g s, step %lld)\n", path.filename().c_str(),
                     sim_->time(), (long long)sim_->step_count());
      kept_.push_back(path);
      return;
    }
    below = step;
  }
}

// A checkpoint written by another number of ranks (one file, or one part a rank): the newest
// step whose parts are all there. Every rank reads every part, keeps the whole fluid, and a new
// decomposition shares it out; the air, gates and clock are the same in every part. Not bit for
// bit the run that wrote it: the sums meet their terms in another order.
bool SolveRun::resume_from_other_ranks() {
  std::map<std::pair<long long, int>, std::map<int, std::filesystem::path>> sets;  // (step, ranks) -> parts
  static const std::regex name(R"(checkpoint_(\d{12})(\.rank(\d+)-of-(\d+))?\.state)");
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(run_dir_, ec)) {
    std::smatch m;
    const std::string n = e.path().filename().string();
    if (!std::regex_match(n, m, name)) continue;
    const int of = m[2].matched ? std::stoi(m[4].str()) : 1, part = m[2].matched ? std::stoi(m[3].str()) : 0;
    if (of != ranks().ranks() && part < of) sets[{std::stoll(m[1].str()), of}][part] = e.path();
  }
  for (auto it = sets.rbegin(); it != sets.rend(); ++it) {
    const auto [step, of] = it->first;
    if (int(it->second.size()) != of) continue;  // a part is missing
    FluidParticles whole = sim_->fluid();
    whole.resize(0);
    std::vector<Leak> leaks;
    std::int64_t contacts = 0;
    Real deepest = 0;
    for (const auto& [part, path] : it->second) {
      try {
        StateReader in = read_state_file(path);
        if (in.get<std::uint64_t>() != fingerprint_) throw StateFileError("written for other case settings");
        sim_->read_state(in, of);
        state_.read(in);
        if (!in.at_end()) throw StateFileError("unexpected bytes after the state");
      } catch (const StateFileError& e) {
        throw InputError(path.string(), "--resume", e.what());
      }
      const FluidParticles& f = sim_->fluid();
      for (size_t i = 0; i < f.size(); ++i) whole.append_from(f, i);
      leaks.insert(leaks.end(), sim_->leaks().begin(), sim_->leaks().end());
      contacts += sim_->wall_contacts();
      deepest = std::max(deepest, sim_->max_wall_penetration());
    }
    Domain& dm = sim_->domain();
    dm.fluid = std::move(whole);
    // The counts are summed over the ranks: rank 0 carries them all.
    dm.leaks = root() ? leaks : std::vector<Leak>{};
    dm.wall_contacts = root() ? contacts : 0;
    dm.max_wall_penetration = deepest;
    sim_->redistribute();
    if (!quiet_)
      std::fprintf(stderr,
                   "ladle-solve: resuming from the checkpoint of %d rank%s at step %lld (t = %.6g s) on %d: it goes on "
                   "as that run would to rounding, not bit for bit\n",
                   of, of > 1 ? "s" : "", step, sim_->time(), ranks().ranks());
    return true;
  }
  return false;
}

void SolveRun::start_fresh() {
  if (!list_checkpoints(run_dir_, ranks()).empty() && !quiet_)
    std::fprintf(stderr,
                 "ladle-solve: warning: %s holds checkpoints of an earlier run; starting over (--resume continues "
                 "it), this run's first checkpoint replaces them\n",
                 run_dir_.c_str());
  state_.next_output = sim_->time();
  state_.next_checkpoint_time = sim_->time() + config_.checkpoint_time_interval;
  state_.log = "# ladle_format_version " + std::to_string(kFormatVersion) + "\n" +
               "time_s,step,dt_s,dt_limit,fluid_count,kinetic_energy_J,max_speed_m_s,max_density_deviation,leaked,"
               "injected_volume,scheduled_volume,wall_contacts\n";
  state_.bubbles = "# ladle_format_version " + std::to_string(kFormatVersion) +
                   ", volume in m3 (2D: m2 per metre of depth), pressure absolute, air_mass in kg (2D: kg/m)\n"
                   "time_s,id,volume,pressure_Pa,air_mass_kg,x,y,z,event\n";
}

void SolveRun::write_checkpoint() {
  state_.log = log_.str();
  StateWriter out;
  out.put(fingerprint_);
  sim_->write_state(out);
  state_.write(out);
  const auto path = run_dir_ / checkpoint_name(sim_->step_count(), ranks());
  write_state_file(path, out);
  if (kept_.empty() || kept_.back() != path) kept_.push_back(path);
  // Keep the newest two of this run; anything else (older ones, an earlier run's) goes.
  while (kept_.size() > 2) kept_.erase(kept_.begin());
  for (const auto& old : list_checkpoints(run_dir_, ranks()))
    if (std::find(kept_.begin(), kept_.end(), old) == kept_.end()) std::filesystem::remove(old);
}

void SolveRun::log_line() {
  const auto& dg = sim_->diagnostics();
  double inj = 0, sched = 0;
  for (const auto& g : sim_->gates()) {
    inj += g.injected_volume();
    sched += g.scheduled_volume;
  }
  // Every rank writes the same line: the counts are summed over the ranks.
  global_fluid_ = fluid_count();
  const double leaked = ranks().sum(double(sim_->leaks().size()));
  const double contacts = ranks().sum(double(sim_->wall_contacts()));
  char buf[400];
  std::snprintf(buf, sizeof buf, "%.9g,%lld,%.6g,%s,%.0f,%.9g,%.6g,%.6g,%.0f,%.9g,%.9g,%.0f\n", sim_->time(),
                (long long)sim_->step_count(), sim_->last_dt(), std::string(limit_name(sim_->last_limit())).c_str(),
                global_fluid_, dg.kinetic_energy, dg.max_speed, dg.max_density_deviation, leaked, inj, sched, contacts);
  log_ << buf;
}

void SolveRun::write_leaks() const {
  std::vector<Leak> leaks = sim_->leaks();
  if (ranks().ranks() > 1) {
    // Every rank's, by time then id (a cloud of their places carries the rest).
    PointCloud mine;
    auto& time = mine.add_field("time", 1);
    auto& id = mine.add_field("id", 1);
    auto& vel = mine.add_field("velocity", 3);
    for (const Leak& l : leaks) {
      mine.points.push_back(l.position);
      time.values.push_back(l.time);
      id.values.push_back(double(l.id));
      vel.values.insert(vel.values.end(), {l.velocity.x(), l.velocity.y(), l.velocity.z()});
    }
    const PointCloud all = ranks().gather_to_root(mine);
    if (!root()) return;
    leaks.clear();
    for (size_t k = 0; k < all.points.size(); ++k) {
      const auto& v = all.fields[2].values;
      leaks.push_back(Leak{all.fields[0].values[k], std::int64_t(all.fields[1].values[k]), all.points[k],
                           Vec3(v[3 * k], v[3 * k + 1], v[3 * k + 2])});
    }
    std::sort(leaks.begin(), leaks.end(),
              [](const Leak& a, const Leak& b) { return a.time < b.time || (a.time == b.time && a.id < b.id); });
  }
  std::ostringstream o;
  o << "# ladle_format_version " << kFormatVersion << "\ntime_s,id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s\n";
  for (const auto& l : leaks)
    o << l.time << "," << l.id << "," << l.position.x() << "," << l.position.y() << "," << l.position.z() << ","
      << l.velocity.x() << "," << l.velocity.y() << "," << l.velocity.z() << "\n";
  write_text_atomically(run_dir_ / "leaks.csv", o.str());
}

// Every rank's fluid on rank 0 (others: an empty cloud).
PointCloud SolveRun::snapshot() const {
  if (ranks().ranks() == 1) return sim_->snapshot();
  return ranks().gather_to_root(sim_->domain().snapshot(root()));
}

// What happened to the bubbles since the last snapshot (one row an event, as the bubble was
// then), and each bubble now (event empty).
void SolveRun::add_bubble_rows() {
  AirModel* air = sim_->air();
  if (!air) return;
  char buf[320];
  auto row = [&](double t, const Bubble& b, const std::string& event) {
    std::snprintf(buf, sizeof buf, "%.9g,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%s\n", t, b.id, b.volume, b.pressure,
                  b.air_mass, b.centroid.x(), b.centroid.y(), b.centroid.z(), event.c_str());
    state_.bubbles += buf;
  };
  for (const BubbleEvent& e : air->take_events()) row(e.time, e.last, e.what);
  for (const Bubble& b : air->bubbles()) row(sim_->time(), b, "");
}

void SolveRun::write_snapshot() {
  add_bubble_rows();
  std::string name = snapshot_name(state_.snapshot_index++);
  state_.pvd.emplace_back(sim_->time(), name);
  const PointCloud cloud = snapshot();
  write_leaks();
  if (!root()) return;
  if (sim_->air()) write_text_atomically(run_dir_ / "bubbles.csv", state_.bubbles);
  write_vtp(run_dir_ / name, cloud);
  write_pvd(run_dir_ / "particles.pvd", state_.pvd);
  write_text_atomically(run_dir_ / "log.csv", log_.str());
}

// A checkpoint holds the loop's state before the stop's own snapshot, so a resumed or
// extended run (a later --end-time) goes on as if it had never stopped.
std::string SolveRun::stop_reason() {
  auto checkpoint_then_snapshot = [&](bool always) {
    write_checkpoint();
    if (always || state_.pvd.empty() || state_.pvd.back().first < sim_->time() - kEps) write_snapshot();
  };
  if (sim_->time() >= config_.end_time - kEps) {
    // The end time need not lie on the output grid: its state is always written.
    checkpoint_then_snapshot(false);
    return "end time";
  }
  if (cavity_volume_ > 0 && ranks().sum(sim_->fluid_volume()) >= config_.stop_fill_fraction * cavity_volume_) {
    checkpoint_then_snapshot(true);
    return "fill fraction";
  }
  if (ranks().max(options_.stop && options_.stop->load() ? 1.0 : 0.0) > 0) {
    checkpoint_then_snapshot(true);
    return "interrupted";
  }
  return {};
}

void SolveRun::checkpoint_on_schedule() {
  const bool by_time = config_.checkpoint_time_interval > 0 && sim_->time() >= state_.next_checkpoint_time - kEps;
  // By wall clock when any rank's says so, so that all write together.
  const bool by_wall = config_.checkpoint_wall_interval > 0 &&
                       ranks().max(progress_->elapsed_s() - wall_at_checkpoint_ >= config_.checkpoint_wall_interval) > 0;
  if (!by_time && !by_wall) return;
  while (config_.checkpoint_time_interval > 0 && state_.next_checkpoint_time <= sim_->time() + kEps)
    state_.next_checkpoint_time += config_.checkpoint_time_interval;
  write_checkpoint();
  wall_at_checkpoint_ = progress_->elapsed_s();
}

void SolveRun::show_progress() {
  if (quiet_) return;
  const double el = progress_->elapsed_s();
  if (el - wall_at_last_ <= 1.0) return;
  const double sps = double(sim_->step_count() - steps_at_last_) / (el - wall_at_last_);
  steps_at_last_ = sim_->step_count();
  wall_at_last_ = el;
  char detail[160];
  std::snprintf(detail, sizeof detail, "t=%.4gs step %lld, %.0f steps/s, %.0f fluid", sim_->time(),
                (long long)sim_->step_count(), sps, global_fluid_);
  progress_->update(sim_->time() - config_.start_time, detail);
}

RunResult SolveRun::run() {
  warn_sound_speed();
  warn_vents_outside_mold();
  warn_cold_pour();
  warn_mixed_precision();
  report_relaxed_start();
  // Rank 0 clears what a killed run left; the others wait for it (a reduction), so that no
  // rank's fresh temporary is taken for a stale one.
  if (root()) remove_stale_temporaries();
  ranks().sum(0.0);
  if (options_.resume) resume_from_checkpoint(); else start_fresh();
  log_ << state_.log;
  const std::string chosen =
      sound_speed_auto_ ? "# [fluid] sound_speed = \"auto\" chose " + printf_string("%.4g", config_.sound_speed) +
                              " m/s: ten times " + printf_string("%.4g", expected_speed_.speed) + " m/s, " +
                              expected_speed_.source + "\n"
                        : "";
  std::string resolved = resolved_case_toml(config_);
  resolved.insert(resolved.find('\n') + 1, chosen);  // after the header line
  if (root()) write_text_atomically(run_dir_ / "case.resolved.toml", resolved);
  steps_at_last_ = sim_->step_count();
  progress_.emplace("ladle-solve", config_.end_time - config_.start_time, options_.log_interval_s);
  RunResult result;
  const double t_end = config_.end_time;
  try {
    for (;;) {
      if (sim_->time() >= state_.next_output - kEps) {
        if (sim_->step_count() == 0) log_line();
        write_snapshot();
        state_.next_output += config_.output_interval;
      }
      result.stop_reason = stop_reason();
      if (!result.stop_reason.empty()) break;
      checkpoint_on_schedule();
      sim_->step(std::min(state_.next_output, t_end) - sim_->time());
      if (sim_->step_count() % 100 == 0) log_line();
      show_progress();
    }
  } catch (const InstabilityError&) {
    // Every rank is here (the guard stops them together): the gathers may run.
    const PointCloud cloud = snapshot();
    write_leaks();
    if (root()) {
      write_vtp(run_dir_ / "diagnostic.vtp", cloud);
      write_text_atomically(run_dir_ / "log.csv", log_.str());
    }
    throw;
  }
  log_line();
  if (root()) write_text_atomically(run_dir_ / "log.csv", log_.str());
  if (!quiet_) progress_->finish("(" + result.stop_reason + ")");
  result.time = sim_->time();
  result.steps = sim_->step_count();
  result.leaked = static_cast<long long>(ranks().sum(double(sim_->leaks().size())));
  result.wall_seconds = ranks().max(progress_->elapsed_s());
  result.summary = summary(result);
  if (root()) write_text_atomically(run_dir_ / "run_summary.json", result.summary.dump(2) + "\n");
  return result;
}

/// The metal's heat at the stop: its temperatures (°C), how much of it has frozen, and the heat
/// the mold has taken up (J; 2D: J/m).
nlohmann::json thermal_summary(const Domain& dm) {
  nlohmann::json t;
  const EnthalpyCurve& curve = *dm.enthalpy_curve;
  const FluidParticles& f = dm.fluid;
  double lo = 1e300, hi = -1e300, mean = 0, solid = 0;
  size_t held = 0;
  for (size_t i = 0; i < f.size(); ++i) {
    Real temp, fs;
    curve.state(f.enthalpy[i], temp, fs);
    lo = std::min(lo, temp);
    hi = std::max(hi, temp);
    mean += temp;
    solid += fs;
    held += curve.held(fs);
  }
  const double n = double(std::max<size_t>(f.size(), 1));
  t["min_temperature_C"] = f.size() ? lo - 273.15 : 0.0;
  t["max_temperature_C"] = f.size() ? hi - 273.15 : 0.0;
  t["mean_temperature_C"] = mean / n - 273.15;
  t["mean_solid_fraction"] = solid / n;
  t["held_particles"] = held;
  t["mold_heat_J"] = dm.mold.heat_taken();
  t["mold"] = dm.mold.fixed() ? "fixed" : "semi_infinite";
  return t;
}

/// The air at the stop: its bubbles, and where the air of the others went (kg; 2D: kg/m).
nlohmann::json air_summary(const AirModel& air) {
  nlohmann::json a;
  a["kappa"] = air.settings().kappa;
  a["period_steps"] = air.settings().period;
  Real trapped = 0;
  a["bubbles"] = nlohmann::json::array();
  for (const Bubble& b : air.bubbles()) {
    trapped += b.air_mass;
    a["bubbles"].push_back({{"id", b.id},
                            {"volume", b.volume},
                            {"pressure_Pa", b.pressure},
                            {"air_mass_kg", b.air_mass},
                            {"centroid", {b.centroid.x(), b.centroid.y(), b.centroid.z()}}});
  }
  a["trapped_air_mass_kg"] = trapped;
  a["vented_air_mass_kg"] = air.tracker().vented_air_mass();
  a["collapsed_air_mass_kg"] = air.tracker().lost_air_mass();
  a["wall_leaked_air_mass_kg"] = air.wall_leak_mass();
  a["orifice_vented_air_mass_kg"] = air.orifice_mass();
  return a;
}

nlohmann::json SolveRun::summary(const RunResult& r) const {
  const Simulation& sim = *sim_;
  nlohmann::json j;
  j["format_version"] = kFormatVersion;
  j["case"] = config_.name;
  j["stop_reason"] = r.stop_reason;
  j["time_s"] = r.time;
  j["steps"] = r.steps;
  j["fluid_particles"] = (long long)fluid_count();
  j["ghost_particles"] = sim.domain().mold_ghosts;  // the mold's, every rank's together
  j["wall_particles"] = sim.domain().mold_walls;
  j["leaked_particles"] = r.leaked;
  j["wall_contacts"] = (long long)ranks().sum(double(sim.wall_contacts()));
  j["max_wall_penetration_m"] = ranks().max(sim.max_wall_penetration());
  j["sound_speed_m_s"] = config_.sound_speed;
  j["expected_top_speed_m_s"] = expected_speed_.speed;
  j["initial_packing_relaxed_particles"] = sim.relaxed_start().particles;
  j["initial_packing_seconds"] = sim.relaxed_start().seconds;
  j["wall_seconds"] = r.wall_seconds;
  j["threads"] = omp_get_max_threads();
  j["rate_loop"] = std::string(sim.rate_loop());
  j["fluid_volume"] = ranks().sum(sim.fluid_volume());
  j["cavity_volume"] = cavity_volume_;
  for (const auto& g : sim.gates())
    j["gates"].push_back({{"name", g.name},
                          {"injected_volume", g.injected_volume()},
                          {"scheduled_volume", g.scheduled_volume},
                          {"layer_volume", g.layer_volume()}});
  const auto& pt = sim.phase_times();
  j["phase_seconds"] = {{"predict", pt.predict}, {"sort", pt.sort},         {"ghosts", pt.ghosts},
                        {"rates", pt.rates},     {"integrate", pt.integrate}, {"inlet_and_leaks", pt.inlet},
                        {"air_detect", pt.air_detect}, {"air", pt.air}, {"thermal", pt.thermal}};
  if (config_.thermal.enabled()) j["thermal"] = thermal_summary(sim.domain());
  if (const AirModel* air = sim.air()) j["air"] = air_summary(*air);
  // MPI ranks: rank 0's phase times; the exchange's (the slowest rank's) and the halo's size.
  if (ranks().ranks() > 1)
    for (const auto& [key, value] : ranks().summary()) j["mpi"][key] = value;
  // Upper bound: the particle count at the end times the steps (a fill grows from nothing).
  const double particle_steps = double(r.steps) * (fluid_count() + double(sim.domain().mold_ghosts));
  j["particle_steps_per_second_upper"] = r.wall_seconds > 0 ? particle_steps / r.wall_seconds : 0.0;
  return j;
}

}  // namespace

RunResult solve_case(const CaseConfig& config, const RunOptions& options) {
  // With several ranks a failure to set up on one must reach all, or the others would wait
  // for it in their first step.
  std::unique_ptr<SolveRun> run;
  try {
    run = std::make_unique<SolveRun>(config, options);
  } catch (...) {
    if (options.any_rank_failed) options.any_rank_failed(true);
    throw;
  }
  if (options.any_rank_failed && options.any_rank_failed(false)) throw OtherRankFailed();
  return run->run();
}

}  // namespace ladle
