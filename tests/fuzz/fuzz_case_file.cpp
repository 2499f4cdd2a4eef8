// SPDX-License-Identifier: MIT
// libFuzzer target: the case-file reader. Any input must either parse or raise an InputError
// (the one-line refusal); anything else escaping, or a crash, is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ladle/core/error.hpp"
#include "ladle/io/case_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const ladle::CaseConfig c = ladle::parse_case(text, "fuzz.toml", "/nonexistent");
    (void)ladle::resolved_case_toml(c);
  } catch (const ladle::InputError&) {
  }
  return 0;
}
