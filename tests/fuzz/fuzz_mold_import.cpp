// SPDX-License-Identifier: MIT
// libFuzzer target: the mold importer (own binary/ASCII STL readers, OBJ through assimp) and,
// for what imports, the CGAL checks and repairs of ladle-mesh. The first byte picks the format
// (even: .stl, odd: .obj). Any input must import or raise an InputError.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ladle/core/error.hpp"
#include "ladle/geometry/mold_surface.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string ext = data[0] % 2 == 0 ? ".stl" : ".obj";
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    ladle::geometry::TriangleSurface s = ladle::geometry::import_mold_bytes(bytes, ext, "fuzz" + ext, 1e-3);
    nlohmann::json steps = nlohmann::json::array();
    std::vector<std::string> warnings;
    ladle::geometry::check_and_repair(s, "fuzz" + ext, ladle::geometry::MoldUnits{}, steps, warnings, nullptr);
  } catch (const ladle::InputError&) {
  }
  return 0;
}
