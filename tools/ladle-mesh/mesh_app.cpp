// SPDX-License-Identifier: MIT
/// ladle-mesh: the case's mold CAD -> mesh/particles.vtp, cavity.vti, mesh_report.json
/// (the composite boundary of the seed paper, section 2.3).
#include "mesh_app.hpp"

#include <chrono>

#include "ladle/core/atomic_file.hpp"
#include "ladle/geometry/mesher.hpp"
#include "ladle/io/case_config.hpp"

namespace ladle {

int run_mesh_app(const std::filesystem::path& case_file, bool quiet, std::FILE* out) {
  auto start = std::chrono::steady_clock::now();
  CaseConfig config = read_case(case_file);
  check_output_directory(config.mesh_dir(), config.case_file.string(), "case.output");  // before the work
  MeshResult result = build_mesh(config, quiet ? nullptr : out);
  write_mesh(config, result);
  // Repairs are worth knowing even with --quiet: one line each on stderr, naming the mold.
  for (const auto& w : result.warnings)
    std::fprintf(stderr, "ladle-mesh: warning: %s: %s\n", config.mold_file.string().c_str(), w.c_str());
  if (quiet) return 0;
  const auto& r = result.report;
  const auto& n = r["particles"];
  std::fprintf(out, "ladle-mesh: case '%s', %dD, dx = %.4g mm\n", config.name.c_str(), config.dimension, config.dx * 1e3);
  if (config.dimension == 3)
    std::fprintf(out, "  cavity volume %.6g cm3, surface %.6g cm2\n", double(r["cavity_volume_m3"]) * 1e6,
                 double(r["surface_area_m2"]) * 1e4);
  else
    std::fprintf(out, "  cavity area %.6g cm2, perimeter %.6g cm\n", double(r["cavity_area_m2"]) * 1e4,
                 double(r["perimeter_m"]) * 1e2);
  std::fprintf(out, "  particles: %d fluid, %d wall (Type I), %d ghost (Type II), %d inlet\n", int(n["fluid"]),
               int(n["wall"]), int(n["ghost"]), int(n["inlet"]));
  const auto& d = r["detecting_points"];
  std::fprintf(out, "  detecting points outside the cavity: %d (%d pulled back, %d ghosts dropped)\n",
               int(d["outside_cavity"]), int(d["pulled_back_to_half_dx"]), int(d["ghosts_dropped"]));
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(out, "  wrote %s (%.2f s)\n", config.mesh_dir().string().c_str(), seconds);
  return 0;
}

}  // namespace ladle
