// SPDX-License-Identifier: MIT
#pragma once
/// ladle-post's rendered pictures (render/scene.hpp), made while the analysis reads the
/// snapshots (analysis::PostOptions::on_snapshot) so that no snapshot is read twice:
/// - the report's moments (25, 50, 75 % full and the last snapshot), isometric in 3D;
/// - the last moment and the fill time again in each of the case's [post] views;
/// - a close-up of every pore at the last snapshot it was seen in;
/// - one frame per snapshot, for post/pictures/frames/ and the animated post/pictures/fill.webp;
/// - the snapshots that --pictures names, as pictures/fill_t<time>.png.
/// finish() puts them into the RunAnalysis for the report and writes the files.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "ladle/analysis/bubble_table.hpp"
#include "ladle/analysis/run_analysis.hpp"
#include "ladle/core/case_types.hpp"

namespace ladle::render {

struct PicturePlan {
  std::vector<PictureView> views;  ///< besides the isometric one (3D)
  Vec3 up = Vec3::UnitZ();         ///< against gravity
  int frame_side = 560;            ///< an animation frame's longest side
  int frame_ms = 120;              ///< each snapshot's time in the animation
  bool animation = true;
  /// Snapshots (their place in particles.pvd) to draw as pictures/fill_t<time>.png besides the
  /// report's moments (ladle-post --pictures: the metal beside the particles at those times).
  std::vector<int> timed_snapshots;
  Real atmospheric_pressure = 101325;
};

class PostPictures {
 public:
  /// Needs a display (render/headless.hpp) until finish(). `bubbles`: run/bubbles.csv, for the
  /// pores' pressures.
  PostPictures(const CavityMask& mask, std::vector<analysis::SolverBubble> bubbles, PicturePlan plan);
  ~PostPictures();
  PostPictures(const PostPictures&) = delete;
  PostPictures& operator=(const PostPictures&) = delete;

  void on_snapshot(const analysis::SnapshotView& view);
  /// Replaces the report's plain pictures by the rendered ones (same ids and captions), adds the
  /// views, the close-ups and the animation to `run`, and writes them under post_dir/pictures.
  void finish(analysis::RunAnalysis& run, const std::filesystem::path& post_dir);
  /// The seconds spent rendering and encoding so far, in all and for the frames and close-ups.
  std::string timing() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace ladle::render
