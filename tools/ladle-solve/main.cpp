// SPDX-License-Identifier: MIT
// ladle-solve: runs the composite-boundary SPH fill of a case whose mold ladle-mesh has sampled.
//
//   ladle-mesh  data/cases/seed-high-speed.toml
//   ladle-solve data/cases/seed-high-speed.toml            # snapshots, log.csv in <output>/run
//   ladle-solve data/cases/seed-high-speed.toml --threads 2 --quiet
//   ladle-solve data/cases/seed-high-speed.toml --resume   # after a crash, Ctrl-C or power cut
//   mpirun -n 4 ladle-solve data/cases/seed-high-speed.toml   # an MPI build (-DLADLE_MPI=ON)
//
// Ctrl-C stops cleanly after writing a checkpoint and a final snapshot. Exit codes: 0 done, 2 bad input,
// 3 numerical instability (a diagnostic snapshot is written), 1 anything else.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "ladle/core/error.hpp"
#include "ladle/integrate/simulation.hpp"
#include "solve_app.hpp"
#ifdef LADLE_MPI
#include "ladle/parallel/mpi_exchange.hpp"
#endif

namespace {
std::atomic<bool> g_stop{false};  // set by SIGINT; the run loop polls it between steps
extern "C" void on_sigint(int) { g_stop.store(true); }
}  // namespace

namespace {
/// The program on one rank or several: which rank prints an error, and how a failure that
/// only this rank saw ends the others (never a hang).
struct Ranks {
#ifdef LADLE_MPI
  ladle::MpiSession mpi;
  Ranks(int& argc, char**& argv) : mpi(argc, argv) {}
  int rank() const { return mpi.rank(); }
  int count() const { return mpi.ranks(); }
  /// Every rank raised the error: the lowest that found it prints it.
  bool prints(bool found_here) const { return count() == 1 || mpi.lowest_rank_with(found_here) == rank(); }
  [[noreturn]] void end_all(int code) const {
    if (count() > 1) mpi.abort(code);
    std::exit(code);
  }
#else
  Ranks(int&, char**&) {}
  int rank() const { return 0; }
  int count() const { return 1; }
  bool prints(bool) const { return true; }
  [[noreturn]] void end_all(int code) const { std::exit(code); }
#endif
};
}  // namespace

int main(int argc, char** argv) {
  Ranks ranks(argc, argv);
  CLI::App app{"ladle-solve: weakly compressible SPH fill with the composite wall (Cao, Zhou, Jiang)"};
  std::string case_file;
  bool quiet = false;
  bool resume = false;
  int threads = 0;
  double end_time = 0.0;
  app.add_option("case", case_file, "case file (TOML)")->required();
  app.add_flag("-q,--quiet", quiet, "no progress output");
  app.add_option("--threads", threads, "OpenMP threads (default: the case's, else all cores)");
  app.add_option("--end-time", end_time, "override the case's end time, seconds");
  app.add_flag("--resume", resume, "continue from the newest usable checkpoint in the run folder");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return ranks.rank() == 0 ? app.exit(e) : 0;  // --help and the like
    if (ranks.rank() == 0) std::fprintf(stderr, "ladle-solve: error: %s (see --help)\n", e.what());
    return ladle::kExitInputError;
  }
  std::signal(SIGINT, on_sigint);
  try {
    ladle::CaseConfig config = ladle::read_case(case_file);
    if (threads > 0) config.threads = threads;
    if (end_time > 0) config.end_time = end_time;
    ladle::RunOptions options;
    options.quiet = quiet;
    options.stop = &g_stop;
    options.resume = resume;
#ifdef LADLE_MPI
    if (ranks.count() > 1) {
      options.make_ranks = [](const ladle::SolverSettings& s) { return std::make_unique<ladle::MpiExchange>(s); };
      options.any_rank_failed = [&](bool failed) { return ranks.mpi.lowest_rank_with(failed) < ranks.count(); };
    }
#endif
    ladle::RunResult r = ladle::solve_case(config, options);
    if (ranks.rank() != 0) return 0;
    std::printf(
        "ladle-solve: %s at t = %.4g s after %lld steps in %.1f s; %lld particles leaked, %lld wall contacts put "
        "back; output in %s\n",
        r.stop_reason.c_str(), r.time, r.steps, r.wall_seconds, r.leaked, r.summary.value("wall_contacts", 0LL),
        config.run_dir().c_str());
    return 0;
  } catch (const ladle::OtherRankFailed&) {
    ranks.prints(false);  // the failing rank prints
    return ladle::kExitInputError;
  } catch (const ladle::InputError& e) {
    // Bad input is the same on every rank (the same files): all raise it, one prints.
    if (ranks.prints(true)) std::fprintf(stderr, "ladle-solve: error: %s\n", e.what());
    return ladle::kExitInputError;
  } catch (const ladle::InstabilityError& e) {
    if (ranks.prints(e.found_here))
      std::fprintf(stderr, "ladle-solve: error: %s; diagnostic snapshot written as run/diagnostic.vtp\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    // Seen by this rank alone (a failed write, say): it ends the others.
    if (ranks.count() > 1) std::fprintf(stderr, "ladle-solve: internal error on rank %d: %s\n", ranks.rank(), e.what());
    else std::fprintf(stderr, "ladle-solve: internal error: %s\n", e.what());
    ranks.end_all(1);
  }
}
