// SPDX-License-Identifier: MIT
#pragma once
/// One run's post-processing: snapshots go in one at a time (RunAnalyzer::add), the results
/// come out as a RunAnalysis, which the writers turn into fill.csv, gates.csv, pores.json,
/// pores.csv, fill_time.vti/.png, occupancy_NNNNNN.vti + occupancy.pvd and report.html.
/// analyze_case() does the whole job from a case file's outputs.
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ladle/analysis/fill_time.hpp"
#include "ladle/analysis/hot_metal.hpp"
#include "ladle/analysis/occupancy.hpp"
#include "ladle/analysis/bubble_table.hpp"
#include "ladle/analysis/pore_tracker.hpp"
#include "ladle/analysis/pores.hpp"
#include "ladle/io/case_config.hpp"

namespace ladle::analysis {

/// One analysed snapshot, for a caller that draws its own pictures of the fill
/// (PostOptions::on_snapshot; ladle-post's rendered pictures, render/post_pictures.hpp).
struct SnapshotView {
  int index = 0;        ///< the snapshot's place in particles.pvd (0, 1, ...)
  double time = 0;
  double wet_fraction = 0;
  int picture = -1;     ///< index in RunAnalysis::pictures of the report picture of this snapshot, or -1
  bool final = false;   ///< finish()'s call for the last snapshot's picture (add() has seen it already)
  const CavityMask* mask = nullptr;
  const std::vector<std::uint8_t>* wet = nullptr;  ///< per cell
  const AirRegions* air = nullptr;
  const std::vector<int>* pore_ids = nullptr;      ///< per region of `air`: tracked pore id, -1 none
};

struct PostOptions {
  double fill_threshold = -1;   ///< fill fraction counted as "filled"; < 0: 0.98 * stop_fill_fraction
  double late_fraction = 0.05;  ///< share of the cavity volume called "last to fill"
  double gate_depth_dx = 1.5;   ///< gate slab depth, in dx
  std::filesystem::path snapshot_dir;  ///< where occupancy_NNNNNN.vti go; empty: not written
  bool progress = true;         ///< ladle::Progress on stderr while reading snapshots
  /// Called for every snapshot after its analysis, and once more by finish() (view.final).
  std::function<void(const SnapshotView&)> on_snapshot;
};

/// One row of fill.csv.
struct FillRow {
  double time = 0;
  double wet_fraction = 0;      ///< wet cavity volume / cavity volume
  double mass_fraction = 0;     ///< fluid mass / rho0 / cavity volume
  Real wet_volume = 0;          ///< m3 (2D: m2)
  Real fluid_mass = 0;          ///< kg (2D: kg per m depth)
  int particles = 0;            ///< fluid particles
  int pores = 0;
  Real pore_volume = 0;         ///< entrapped air, m3 (2D: m2)
  Real vented_volume = 0;
  int below_resolution = 0;
  Real below_resolution_volume = 0;
};

struct GateSeries {
  std::string name;
  std::vector<double> speed;    ///< m/s per snapshot, NaN where no particle was in the slab
  std::vector<int> particles;
  double max_speed() const;
  /// Time (s) the speed spent above `critical`, counting each snapshot interval by its end.
  double time_above(const std::vector<double>& times, double critical) const;
};

struct Picture {
  std::string id;               ///< element id in report.html
  std::string caption;
  double time = 0;
  std::vector<std::uint8_t> png;
};

struct RunAnalysis {
  // Inputs.
  std::string case_name, case_file, mold_file, run_dir;
  int dimension = 3;
  Real dx = 0, h = 0, rho0 = 1000, critical_gate_velocity = 0.5;
  Real atmospheric_pressure = 101325;  ///< Pa, [air] (bubble pressures are shown as gauge)
  int vents = 0;
  std::vector<std::string> gate_names;
  CavityMask mask;
  double fill_threshold = 0.98;
  double late_fraction = 0.05;
  Index min_pore_cells = 0;
  Real resolution_volume = 0;
  // Per snapshot.
  std::vector<double> times;
  std::vector<FillRow> fill;
  std::vector<GateSeries> gates;
  /// The solver's bubbles (run/bubbles.csv), to give each pore its air's pressure and mass.
  std::vector<SolverBubble> bubbles;
  // Results.
  PoreTracker tracker{3};
  std::vector<double> fill_time;    ///< per cell, s (NaN never / mold)
  std::vector<LateRegion> late;
  std::vector<int> late_label;
  double time_filled = -1;          ///< first time the wet fraction reached fill_threshold, < 0 never
  std::vector<Picture> pictures;    ///< the fill at a few times
  Picture fill_time_picture;
  // Rendered extras (render/post_pictures.hpp), paths relative to the post directory.
  std::vector<Picture> view_pictures;        ///< the last moment and the fill time in the case's [post] views
  std::map<int, std::string> pore_pictures;  ///< pore id -> its close-up
  std::string animation;                     ///< the fill as an animated picture
  std::string paraview_script;               ///< the ParaView state script (absolute), linked by its file name
  // Hot metal ([thermal] on and the snapshots carry temperatures; analysis/hot_metal.hpp).
  bool hot_metal = false;
  double cold_shut_temperature = 0;          ///< K
  std::vector<double> fill_temperature;      ///< per cell, K (NaN never / mold)
  std::vector<ColdShut> meetings;            ///< where fronts met; `cold` ones are cold-shut candidates
  std::vector<Misrun> misruns;
  Picture fill_temperature_picture;
  bool pictures_rendered = false;            ///< pictures/fill/fill time by the renderer, not the plain grid
  std::string pictures_note;                 ///< how the pictures were made (or why they are the plain ones)

  double final_fill() const { return fill.empty() ? 0.0 : fill.back().wet_fraction; }
  /// Pores open at the end (still trapped).
  std::vector<const TrackedPore*> trapped() const;
  Real trapped_volume() const;
  /// max over gates of (max speed - critical), >= 0.
  double gate_excess() const;
  /// Hot metal: the cold-shut candidates of the whole run, and the misruns' volume at its end.
  int cold_shuts() const;
  Real misrun_volume() const;
};

class RunAnalyzer {
 public:
  RunAnalyzer(const CaseConfig& config, CavityMask mask, PostOptions options = {});
  ~RunAnalyzer();
  /// Processes one snapshot (times must increase). Returns the snapshot's occupancy.
  void add(double time, const Particles& particles);
  /// Ends the run: fill-time field, last-to-fill regions, pictures.
  RunAnalysis finish();

 private:
  struct State;
  std::unique_ptr<State> s_;
};

/// Reads config.mesh_dir()/cavity.vti and config.run_dir()/particles.pvd and analyses every
/// snapshot. InputError when the run or the mask is missing. Writes per-snapshot occupancy
/// files when options.snapshot_dir is set.
RunAnalysis analyze_case(const CaseConfig& config, const PostOptions& options);

/// Writes every per-run output into `dir` (atomically): fill.csv, gates.csv, pores.json,
/// pores.csv, fill_time.vti, fill_time.png, report.html; with hot metal fill_temperature.vti and
/// hot_metal.json.
void write_run_outputs(const RunAnalysis& run, const std::filesystem::path& dir);

std::string fill_csv(const RunAnalysis& run);
std::string gates_csv(const RunAnalysis& run);
std::string pores_csv(const RunAnalysis& run);
std::string pores_json(const RunAnalysis& run);
/// The cold-shut candidates (every meeting of fronts, `cold` flagged) and the misruns.
std::string hot_metal_json(const RunAnalysis& run);
/// The printed summary: final fill, fill time, trapped pores (mm3 or mm2, centroid in mm).
std::string summary_table(const RunAnalysis& run);

}  // namespace ladle::analysis
