// SPDX-License-Identifier: MIT
#pragma once
/// ladle-mesh's work behind its command line: read the case, build and write the mesh,
/// print a short summary.
#include <cstdio>
#include <filesystem>

namespace ladle {

/// Returns the exit code (0); InputError propagates to main.
int run_mesh_app(const std::filesystem::path& case_file, bool quiet, std::FILE* out);

}  // namespace ladle
