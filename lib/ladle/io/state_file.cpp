// SPDX-License-Identifier: MIT
#include "ladle/io/state_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "ladle/core/atomic_file.hpp"

namespace ladle {
namespace {

constexpr char kMagic[8] = {'L', 'A', 'D', 'L', 'E', 'C', 'H', 'K'};
constexpr std::uint32_t kAbiTag = sizeof(double) * 16 + sizeof(std::int64_t);
constexpr size_t kHeaderBytes = 8 + 4 + 4 + 8;

void write_all(int fd, const char* p, size_t n, const std::filesystem::path& path) {
  while (n > 0) {
    ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
    }
    p += w;
    n -= size_t(w);
  }
}

}  // namespace

void write_state_file(const std::filesystem::path& path, const StateWriter& payload) {
  const std::string& body = payload.bytes();
  std::string header(kHeaderBytes, '\0');
  const std::uint32_t version = kStateFileVersion, abi = kAbiTag;
  const std::uint64_t length = body.size(), checksum = fnv1a64(body.data(), body.size());
  std::memcpy(header.data(), kMagic, 8);
  std::memcpy(header.data() + 8, &version, 4);
  std::memcpy(header.data() + 12, &abi, 4);
  std::memcpy(header.data() + 16, &length, 8);
  write_atomically(path, [&](const std::filesystem::path& temp) {
    int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error("cannot create " + temp.string() + ": " + std::strerror(errno));
    try {
      write_all(fd, header.data(), header.size(), temp);
      write_all(fd, body.data(), body.size(), temp);
      write_all(fd, reinterpret_cast<const char*>(&checksum), sizeof checksum, temp);
      if (::fsync(fd) != 0) throw std::runtime_error("cannot flush " + temp.string() + ": " + std::strerror(errno));
    } catch (...) {
      ::close(fd);
      throw;
    }
    if (::close(fd) != 0) throw std::runtime_error("cannot close " + temp.string() + ": " + std::strerror(errno));
  });
  // The rename itself reaches the disk with the folder's entry.
  int dir = ::open(path.parent_path().empty() ? "." : path.parent_path().c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

StateReader read_state_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw StateFileError("cannot open");
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string all = ss.str();
  if (all.size() < kHeaderBytes) throw StateFileError("truncated (" + std::to_string(all.size()) + " bytes, no header)");
  if (std::memcmp(all.data(), kMagic, 8) != 0) throw StateFileError("not a ladle checkpoint");
  std::uint32_t version, abi;
  std::uint64_t length;
  std::memcpy(&version, all.data() + 8, 4);
  std::memcpy(&abi, all.data() + 12, 4);
  std::memcpy(&length, all.data() + 16, 8);
  if (version != kStateFileVersion)
    throw StateFileError("format version " + std::to_string(version) + ", this build reads " +
                         std::to_string(kStateFileVersion));
  if (abi != kAbiTag) throw StateFileError("written on a machine with other number sizes");
  const std::uint64_t expected = kHeaderBytes + length + 8;
  if (all.size() != expected)
    throw StateFileError((all.size() < expected ? "truncated (" : "too long (") + std::to_string(all.size()) + " of " +
                         std::to_string(expected) + " bytes)");
  std::uint64_t checksum;
  std::memcpy(&checksum, all.data() + kHeaderBytes + length, 8);
  if (checksum != fnv1a64(all.data() + kHeaderBytes, length)) throw StateFileError("checksum mismatch (damaged)");
  return StateReader(all.substr(kHeaderBytes, length));
}

}  // namespace ladle
