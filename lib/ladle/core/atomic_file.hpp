// SPDX-License-Identifier: MIT
#pragma once
/// Atomic writes: every output goes to `<name>.tmp.<pid>` first and is renamed over the final
/// name only when complete, so a crash or a full disk never leaves a half-written file.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace ladle {

/// Calls `write(temp_path)`, then renames the temporary over `path`. On any exception the
/// temporary is removed and the exception propagates.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path&)>& write);

/// Writes `text` to `path` atomically.
void write_text_atomically(const std::filesystem::path& path, const std::string& text);
/// Writes `bytes` to `path` atomically (pictures).
void write_bytes_atomically(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes);

/// Checks, without creating anything, that `dir` could be created and written: its nearest
/// existing ancestor must be a writable folder. Throws InputError(file, place, ...) otherwise, so
/// a program can refuse an unwritable output before doing any work.
void check_output_directory(const std::filesystem::path& dir, const std::string& file, const std::string& place);

/// Creates `dir` (and parents) and checks it can be written; throws InputError naming `what`.
void ensure_writable_directory(const std::filesystem::path& dir, const std::string& what);

}  // namespace ladle
