// SPDX-License-Identifier: MIT
#include "ladle/core/atomic_file.hpp"

#include <unistd.h>

#include <fstream>
#include <system_error>

#include "ladle/core/error.hpp"

namespace ladle {

void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path&)>& write) {
  std::filesystem::path temp = path;
  temp += ".tmp." + std::to_string(::getpid());
  try {
    write(temp);
    std::filesystem::rename(temp, path);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(temp, ec);
    throw;
  }
}

namespace {
void write_data_atomically(const std::filesystem::path& path, const char* data, std::size_t size) {
  write_atomically(path, [&](const std::filesystem::path& temp) {
    std::ofstream out(temp, std::ios::binary);
    out.write(data, std::streamsize(size));
    out.close();
    if (!out) throw std::runtime_error("cannot write " + temp.string());
  });
}
}  // namespace

void write_text_atomically(const std::filesystem::path& path, const std::string& text) {
  write_data_atomically(path, text.data(), text.size());
}

void write_bytes_atomically(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
  write_data_atomically(path, reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

void check_output_directory(const std::filesystem::path& dir, const std::string& file, const std::string& place) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::absolute(dir, ec).lexically_normal();
  if (p.has_filename() == false && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  while (!std::filesystem::exists(std::filesystem::symlink_status(p, ec)) && p.has_parent_path() && p != p.root_path())
    p = p.parent_path();
  if (!std::filesystem::is_directory(p, ec))
    throw InputError(file, place, "cannot create " + dir.string() + ": " + p.string() + " is a file, not a folder");
  if (::access(p.c_str(), W_OK | X_OK) != 0)
    throw InputError(file, place, "cannot create " + dir.string() + ": " + p.string() + " is not writable");
}

void ensure_writable_directory(const std::filesystem::path& dir, const std::string& what) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError(what, dir.string(), "cannot create the output folder (" + ec.message() + ")");
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError(what, dir.string(), "the output folder is not writable");
}

}  // namespace ladle
