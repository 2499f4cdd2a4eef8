// SPDX-License-Identifier: MIT
#pragma once
/// post/open_in_paraview.py: a ParaView state script that opens the whole run with sensible
/// colour maps, `paraview --script=post/open_in_paraview.py` (or `pvpython` for a batch
/// picture). It names the files by paths relative to itself, so a copied output folder opens
/// too, and names only files that exist when it is written.
#include <filesystem>
#include <string>

namespace ladle::render {

struct ParaviewInputs {
  std::string case_name;
  int dimension = 3;
  double dx = 0.001;                    ///< m, the particle spacing (their drawn size)
  std::filesystem::path script;         ///< where the script goes (post/open_in_paraview.py)
  std::filesystem::path particles_pvd;  ///< run/particles.pvd
  std::filesystem::path cavity_vti;     ///< mesh/cavity.vti: the mold's surface
  std::filesystem::path fill_time_vti;  ///< post/fill_time.vti
  std::filesystem::path occupancy_pvd;  ///< post/occupancy.pvd (metal surface, pores); may be absent
};

/// The script's text. Files of `in` that do not exist are left out of it.
std::string paraview_state_script(const ParaviewInputs& in);

}  // namespace ladle::render
