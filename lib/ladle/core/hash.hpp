// SPDX-License-Identifier: MIT
#pragma once
/// FNV-1a, 64 bit: the checksum of restart files, the fingerprints of a run's case and fixed
/// particles, and the mold file's hash in mesh_report.json. Chain calls by passing `hash`.
#include <cstddef>
#include <cstdint>

namespace ladle {

inline std::uint64_t fnv1a64(const void* data, std::size_t size, std::uint64_t hash = 0xcbf29ce484222325ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < size; ++k) {
    hash ^= p[k];
    hash *= 0x100000001b3ull;
  }
  return hash;
}

}  // namespace ladle
