// SPDX-License-Identifier: MIT
#pragma once
/// Errors that reach the user. An InputError is bad input: the programs print its one line
/// (file, place, problem) and exit with code 2. Anything else is a bug and exits with 1.
#include <stdexcept>
#include <string>

namespace ladle {

class InputError : public std::runtime_error {
 public:
  /// `file` names the input, `place` the key, line or element, `problem` what is wrong.
  InputError(const std::string& file, const std::string& place, const std::string& problem)
      : std::runtime_error(compose(file, place, problem)) {}
  explicit InputError(const std::string& message) : std::runtime_error(message) {}

 private:
  static std::string compose(const std::string& file, const std::string& place, const std::string& problem) {
    std::string s = file;
    if (!place.empty()) s += (s.empty() ? "" : ": ") + place;
    return s + (s.empty() ? "" : ": ") + problem;
  }
};

inline constexpr int kExitInputError = 2;

}  // namespace ladle
