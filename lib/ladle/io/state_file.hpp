// SPDX-License-Identifier: MIT
#pragma once
/// Binary restart files (checkpoints). A file is
///
///   "LADLECHK"  8 bytes magic
///   u32         format version (kStateFileVersion)
///   u32         sizeof(double) * 16 + sizeof(std::int64_t): refuses a file from another ABI
///   u64         payload length in bytes
///   payload     the fields, in the order the writer appended them (raw little-endian)
///   u64         FNV-1a 64 of the payload
///
/// so a truncated file (a run killed while writing, a full disk) and a damaged one are both
/// detected before any value is used. Files are written to a temporary, flushed to disk
/// (fsync) and renamed, so the previous checkpoint survives a power cut during the write.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "ladle/core/hash.hpp"
#include "ladle/core/types.hpp"

namespace ladle {

// 2: no copies of the last step's rates; 3: the air model's bubbles; 4: the deepest wall contact;
// 5: the orifice vents' areas and air let out; 6: the energy equation's enthalpy and mold columns;
// 7: its held rates (dH/dt per particle, the mold's heat flows) and the next heat step's time
inline constexpr std::uint32_t kStateFileVersion = 7;

/// A state file that cannot be used: missing, truncated, damaged or of another version.
struct StateFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Values stored as their bytes: trivially copyable types and Eigen's fixed-size Vec3 (three
/// contiguous doubles, though Eigen declares its own copy constructor).
template <class T>
inline constexpr bool kRawStorable = std::is_trivially_copyable_v<T> || std::is_same_v<T, Vec3>;

/// Appends trivially copyable values and vectors of them to a byte buffer.
class StateWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(kRawStorable<T>);
    append(&value, sizeof(T));
  }
  template <class T>
  void put_vector(const std::vector<T>& v) {
    static_assert(kRawStorable<T>);
    put<std::uint64_t>(v.size());
    append(v.data(), v.size() * sizeof(T));
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    append(s.data(), s.size());
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void append(const void* p, size_t n) {
    if (n > 0) bytes_.append(static_cast<const char*>(p), n);  // an empty vector's data() may be null
  }
  std::string bytes_;
};

/// Reads back what a StateWriter wrote, in the same order; throws StateFileError on overrun.
class StateReader {
 public:
  explicit StateReader(std::string bytes) : bytes_(std::move(bytes)) {}
  template <class T>
  T get() {
    static_assert(kRawStorable<T>);
    T value{};
    take(&value, sizeof(T));
    return value;
  }
  template <class T>
  void get_vector(std::vector<T>& v) {
    static_assert(kRawStorable<T>);
    const auto n = get<std::uint64_t>();
    if (n > (bytes_.size() - pos_) / std::max<size_t>(sizeof(T), 1)) throw StateFileError("vector length beyond the payload");
    v.resize(n);
    take(v.data(), n * sizeof(T));
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    if (n > bytes_.size() - pos_) throw StateFileError("string length beyond the payload");
    std::string s(bytes_.data() + pos_, n);
    pos_ += n;
    return s;
  }
  bool at_end() const { return pos_ == bytes_.size(); }

 private:
  void take(void* p, size_t n) {
    if (n > bytes_.size() - pos_) throw StateFileError("payload ends early");
    if (n == 0) return;  // an empty vector's data() may be null, which memcpy must not see
    std::memcpy(p, bytes_.data() + pos_, n);
    pos_ += n;
  }
  std::string bytes_;
  size_t pos_ = 0;
};

/// Writes the payload as a state file: temporary, fsync, rename, fsync of the folder.
void write_state_file(const std::filesystem::path& path, const StateWriter& payload);

/// Reads and verifies a state file; throws StateFileError saying what is wrong.
StateReader read_state_file(const std::filesystem::path& path);

}  // namespace ladle
