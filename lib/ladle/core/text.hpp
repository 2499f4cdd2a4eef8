// SPDX-License-Identifier: MIT
#pragma once
/// Numbers into text with a printf spec, for messages, reports and file headers: one helper where
/// each module had its own snprintf wrapper.
#include <cstdio>
#include <string>

namespace ladle {

/// snprintf of `spec` with `args` (numbers) into a string; up to 255 characters.
template <class... Args>
std::string printf_string(const char* spec, Args... args) {
  char b[256];
  std::snprintf(b, sizeof b, spec, args...);
  return b;
}

}  // namespace ladle
