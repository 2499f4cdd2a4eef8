// SPDX-License-Identifier: MIT
/// ladle-post CASE.toml: where air gets trapped in a mold fill (pores, fill time, gate velocity).
/// ladle-post --compare A.toml B.toml ... --output DIR: ranks several runs of one mold.
/// Bad input prints one line "ladle-post: error: ..." and exits 2; a bug exits 1.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "ladle/core/error.hpp"
#include "post_app.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ladle-post: fill fraction, fill time, entrapped air pores and gate velocity of a run"};
  std::vector<std::string> cases;
  std::vector<std::string> compare;
  std::string output;
  ladle::PostAppOptions opt;
  bool no_snapshots = false;
  app.add_option("case", cases, "case file (.toml) whose run to analyse");
  app.add_option("--compare", compare, "several case files of the same mold to rank")->expected(2, 1000);
  app.add_option("--output,-o", output, "directory for the compare report (with --compare)");
  double at_fill = 0;
  auto* at_fill_option = app.add_option(
      "--at-fill", at_fill, "with --compare: the fill fraction to rank the runs at (default: the last every run reaches)");
  app.add_option("--fill-threshold", opt.fill_threshold,
                 "fill fraction that counts as filled (default 0.98 x the case's stop_fill_fraction)");
  app.add_option("--late-fraction", opt.late_fraction, "share of the cavity volume reported as last to fill (0.05)");
  app.add_flag("--no-snapshots", no_snapshots, "do not write occupancy_NNNNNN.vti and occupancy.pvd");
  app.add_flag("--quiet,-q", opt.quiet, "print nothing but errors");
  bool no_pictures = false;
  app.add_flag("--no-pictures", no_pictures,
               "no rendered pictures, animation or pore close-ups (no X display or Xvfb needed): the report keeps "
               "its plain grid pictures");
  app.add_option("--pictures", opt.picture_times,
                 "times (s) of particle pictures coloured by speed and pressure, written to post/pictures")
      ->delimiter(',');
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help-all and the like
    std::fprintf(stderr, "ladle-post: error: %s (see --help)\n", e.what());
    return ladle::kExitInputError;
  }
  opt.write_snapshots = !no_snapshots;
  opt.render_pictures = !no_pictures;
  if (at_fill_option->count() > 0) opt.at_fill = at_fill;
  try {
    if (!compare.empty()) {
      std::vector<std::filesystem::path> files(compare.begin(), compare.end());
      files.insert(files.end(), cases.begin(), cases.end());
      return ladle::run_compare_app(files, output, opt, stdout);
    }
    if (cases.size() != 1) throw ladle::InputError("give one case file, or --compare A.toml B.toml ... --output DIR");
    if (!output.empty()) throw ladle::InputError("--output", "", "is only used with --compare (a run's outputs go to its post directory)");
    if (opt.at_fill) throw ladle::InputError("--at-fill", "", "is only used with --compare");
    return ladle::run_post_app(cases[0], opt, stdout);
  } catch (const ladle::InputError& e) {
    std::fprintf(stderr, "ladle-post: error: %s\n", e.what());
    return ladle::kExitInputError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ladle-post: internal error: %s\n", e.what());
    return 1;
  }
}
