// SPDX-License-Identifier: MIT
#pragma once
/// ladle-solve's run loop: reads the mesher's output, runs the Simulation to the end time (or
/// until the cavity is full), and writes snapshots, the .pvd index, log.csv, leaks.csv,
/// case.resolved.toml and run_summary.json into the case's run folder.
///
/// Checkpoints (issue 7): every [checkpoint] wall_interval of wall time and time_interval of
/// simulated time, on Ctrl-C and at the end, the full restart state goes to
/// run/checkpoint_<step>.state (written atomically, the last two kept). With `resume` the run
/// continues from the newest one that reads back whole (a truncated or damaged one is reported
/// and the older one used) and writes the same snapshots, bit for bit, as a run never stopped.
#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "ladle/domain/solver_settings.hpp"
#include "ladle/integrate/rank_exchange.hpp"
#include "ladle/io/case_config.hpp"

namespace ladle {

struct RunOptions {
  bool quiet = false;                         ///< no progress output
  const std::atomic<bool>* stop = nullptr;    ///< set (e.g. by SIGINT) to stop after a final snapshot
  double log_interval_s = 10.0;               ///< plain progress lines when not on a terminal
  bool resume = false;                        ///< continue from the newest usable checkpoint
  /// MPI runs: the rank exchange for the resolved settings (parallel/mpi_exchange.hpp), made
  /// once the case is read; empty (or one rank) = the whole mold here.
  std::function<std::unique_ptr<RankExchange>(const SolverSettings&)> make_ranks;
  /// MPI runs: whether any rank failed to set up (true from this one); collective.
  std::function<bool(bool failed_here)> any_rank_failed;
};

/// Raised on the ranks that set up fine when another rank did not (it reports the problem).
struct OtherRankFailed : std::runtime_error {
  OtherRankFailed() : std::runtime_error("another rank failed") {}
};

struct RunResult {
  std::string stop_reason;   ///< "end time", "fill fraction", "interrupted"
  double time = 0.0;
  long long steps = 0;
  long long leaked = 0;
  double wall_seconds = 0.0;
  nlohmann::json summary;    ///< the content of run_summary.json
};

/// Runs a case whose mesh (config.mesh_dir()) exists. Throws InputError for bad input and
/// InstabilityError (after writing diagnostic.vtp) when the run blows up. With several MPI
/// ranks every rank calls it; rank 0 writes the files (snapshots gathered, logs of global
/// sums), each rank its own checkpoint (checkpoint_<step>.rank<r>-of-<n>.state), and both
/// errors reach every rank together.
RunResult solve_case(const CaseConfig& config, const RunOptions& options = {});

}  // namespace ladle
