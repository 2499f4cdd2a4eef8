// SPDX-License-Identifier: MIT
/// ladle-mesh CASE.toml [--quiet]: builds the particle set of a case's mold.
/// Bad input prints one line "ladle-mesh: error: ..." and exits 2; a bug exits 1.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "ladle/core/error.hpp"
#include "mesh_app.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ladle-mesh: mold CAD -> composite-boundary particles (Type I wall, Type II ghost, inlet)"};
  std::string case_file;
  bool quiet = false;
  app.add_option("case", case_file, "case file (.toml)")->required();
  app.add_flag("--quiet,-q", quiet, "print nothing but errors");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help and the like
    std::fprintf(stderr, "ladle-mesh: error: %s (see --help)\n", e.what());
    return ladle::kExitInputError;
  }
  try {
    return ladle::run_mesh_app(case_file, quiet, stdout);
  } catch (const ladle::InputError& e) {
    std::fprintf(stderr, "ladle-mesh: error: %s\n", e.what());
    return ladle::kExitInputError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ladle-mesh: internal error: %s\n", e.what());
    return 1;
  }
}
