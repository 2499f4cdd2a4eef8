// SPDX-License-Identifier: MIT
#pragma once
/// Progress of long work: a bar with ETA when stderr is a terminal, otherwise one plain line
/// every `log_interval` seconds of wall time (for logs and CI).
#include <chrono>
#include <string>

namespace ladle {

class Progress {
 public:
  /// `label` prefixes each line; `total` is the amount of work (simulated seconds, items...).
  Progress(std::string label, double total, double log_interval_s = 10.0);
  /// Reports that `done` of `total` is complete; `detail` is appended (steps/s, dt...).
  void update(double done, const std::string& detail = "");
  /// Ends the bar with a final line.
  void finish(const std::string& detail = "");
  bool is_terminal() const { return terminal_; }
  double elapsed_s() const;

 private:
  std::string label_;
  double total_;
  double log_interval_s_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_;
};

/// Formats seconds as "1h02m", "3m05s" or "12.3s".
std::string format_duration(double seconds);

}  // namespace ladle
