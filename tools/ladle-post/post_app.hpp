// SPDX-License-Identifier: MIT
#pragma once
/// ladle-post as functions, so main.cpp stays a thin CLI layer.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ladle {

struct PostAppOptions {
  double fill_threshold = -1;      ///< < 0: 0.98 * the case's stop_fill_fraction
  double late_fraction = 0.05;
  bool write_snapshots = true;     ///< occupancy_NNNNNN.vti + occupancy.pvd
  bool quiet = false;
  /// Rendered pictures, animation and close-ups (render/); false: the report's plain pictures only.
  bool render_pictures = true;
  /// Particle pictures (speed and pressure) of the snapshots nearest these times, s.
  std::vector<double> picture_times;
  /// --compare: the fill fraction to compare the runs at; empty: the last that every run reaches.
  std::optional<double> at_fill;
};

/// Analyses one case's run; writes everything into its post directory. Returns the exit code.
int run_post_app(const std::filesystem::path& case_file, const PostAppOptions& options, std::FILE* out);

/// Analyses several runs of one mold and writes compare.html, compare.csv into `output_dir`.
int run_compare_app(const std::vector<std::filesystem::path>& case_files, const std::filesystem::path& output_dir,
                    const PostAppOptions& options, std::FILE* out);

}  // namespace ladle
