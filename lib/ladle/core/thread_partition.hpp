// SPDX-License-Identifier: MIT
#pragma once
/// One split of the fluid particles among the threads that every per-particle loop of a step
/// keeps (the reorder, predictor, rate loop, corrector, kick and drift), so that each thread
/// reads the values it wrote itself, from its own core's cache. With a different split per
/// loop (static streams after a dynamically scheduled rate loop) the streams read half their
/// data from the other core: on this project's 2-core machine the 2D dam break's integrate
/// phase then took 0.145 s on two threads against 0.10 s on one.
///
/// The split is contiguous and balanced by feedback: the rate loop, which is most of the
/// step's work, reports each thread's time, and the next step moves the cuts towards equal
/// times (half-way each step, so one slow step does not swing it). This also absorbs cores of
/// unequal speed and a fill whose costly particles (near walls) bunch in one part of the
/// index range.
///
/// Free of OpenMP: callers pass their thread number and team size.
#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace ladle {

class ThreadPartition {
 public:
  /// The range [first, second) of `thread` in a team of `team` over n items.
  std::pair<std::size_t, std::size_t> range(std::size_t n, int thread, int team) const {
    if (team <= 1) return {0, n};
    auto at = [&](int t) {
      const double f = cuts_.size() == std::size_t(team) + 1 ? cuts_[std::size_t(t)] : double(t) / team;
      const std::size_t k = std::size_t(f * double(n) + 0.5);
      return k < n ? k : n;
    };
    return {thread == 0 ? 0 : at(thread), thread == team - 1 ? n : at(thread + 1)};
  }

  /// Called by every thread of the balanced loop: the seconds it spent on its range.
  void record(int thread, int team, double seconds) {
    if (seconds_.size() != std::size_t(team)) return;  // start_timing() not called for this team
    seconds_[std::size_t(thread)] = seconds;
  }
  /// Before the balanced loop (by one thread).
  void start_timing(int team) { seconds_.assign(std::size_t(team), -1.0); }

  /// Moves the cuts half-way towards equal times, from the last balanced loop's times; a
  /// team of another size starts from equal shares.
  void rebalance(int team) {
    if (team <= 1) return;
    if (cuts_.size() != std::size_t(team) + 1) {
      cuts_.resize(std::size_t(team) + 1);
      for (int t = 0; t <= team; ++t) cuts_[std::size_t(t)] = double(t) / team;
    }
    if (seconds_.size() != std::size_t(team)) return;
    // Speed of each thread in shares per second; the new share of each is its speed over
    // the sum, which would have equalised the last times.
    auto share = [&](int t) { return cuts_[std::size_t(t) + 1] - cuts_[std::size_t(t)]; };
    double sum = 0.0;
    for (int t = 0; t < team; ++t) {
      const double s = seconds_[std::size_t(t)];
      if (!(s > 1e-6) || !(share(t) > 0)) return;  // too short to measure, or not timed: keep
      sum += share(t) / s;
    }
    // Targets below the floor are raised to it and the others scaled to leave a sum of 1, so
    // that old and target shares both sum to 1 and the half-way cuts need no renormalising.
    const double floor = 0.25 / team;  // no thread below a quarter of an equal share
    auto target = [&](int t) { return share(t) / seconds_[std::size_t(t)] / sum; };
    double raised = 0.0, others = 0.0;
    for (int t = 0; t < team; ++t) {
      if (target(t) < floor) raised += floor;
      else others += target(t);
    }
    const double scale = others > 0 ? (1.0 - raised) / others : 0.0;
    next_.assign(cuts_.size(), 0.0);  // sized once per team: no allocation per step
    for (int t = 0; t < team; ++t) {
      const double goal = target(t) < floor ? floor : target(t) * scale;
      next_[std::size_t(t) + 1] = next_[std::size_t(t)] + 0.5 * (share(t) + goal);
    }
    for (int t = 1; t < team; ++t) cuts_[std::size_t(t)] = next_[std::size_t(t)];
    seconds_.assign(std::size_t(team), -1.0);
  }

  /// The cut after thread t's share (fraction of the range), for reports and tests.
  double cut(int t, int team) const {
    return cuts_.size() == std::size_t(team) + 1 ? cuts_[std::size_t(t)] : double(t) / team;
  }

 private:
  std::vector<double> cuts_;     ///< team + 1 fractions, 0 first, 1 last
  std::vector<double> seconds_;  ///< per thread, of the last balanced loop (-1: not timed)
  std::vector<double> next_;     ///< rebalance's scratch
};

}  // namespace ladle
