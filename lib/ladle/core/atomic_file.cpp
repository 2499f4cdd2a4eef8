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

void write_text_atomically(const std::filesystem::path& path, const std::string& text) {
  write_atomically(path, [&](const std::filesystem::path& temp) {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw std::runtime_error("cannot write " + temp.string());
  });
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
