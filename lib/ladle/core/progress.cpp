// SPDX-License-Identifier: MIT
#include "ladle/core/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace ladle {

Progress::Progress(std::string label, double total, double log_interval_s)
    : label_(std::move(label)),
      total_(total),
      log_interval_s_(log_interval_s),
      terminal_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string format_duration(double s) {
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%dh%02dm", int(s / 3600), int(s / 60) % 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%dm%02ds", int(s / 60), int(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%.1fs", s);
  return buf;
}

void Progress::update(double done, const std::string& detail) {
  auto now = std::chrono::steady_clock::now();
  double since = std::chrono::duration<double>(now - last_).count();
  if (since < (terminal_ ? 0.2 : log_interval_s_)) return;
  last_ = now;
  double frac = total_ > 0 ? std::clamp(done / total_, 0.0, 1.0) : 0.0;
  double el = elapsed_s();
  std::string eta = frac > 1e-6 ? format_duration(el * (1 - frac) / frac) : "?";
  if (terminal_) {
    const int width = 30;
    int filled = int(frac * width);
    std::string bar(size_t(filled), '#');
    bar += std::string(size_t(width - filled), '.');
    std::fprintf(stderr, "\r%s [%s] %5.1f%% %s ETA %s   ", label_.c_str(), bar.c_str(), 100 * frac, detail.c_str(),
                 eta.c_str());
  } else {
    std::fprintf(stderr, "%s %5.1f%% %s elapsed %s ETA %s\n", label_.c_str(), 100 * frac, detail.c_str(),
                 format_duration(el).c_str(), eta.c_str());
  }
  std::fflush(stderr);
}

void Progress::finish(const std::string& detail) {
  std::fprintf(stderr, "%s%s done in %s %s\n", terminal_ ? "\r" : "", label_.c_str(),
               format_duration(elapsed_s()).c_str(), detail.c_str());
}

}  // namespace ladle
