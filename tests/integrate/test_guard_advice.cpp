// SPDX-License-Identifier: MIT
// The instability guard's advice (integrate/guard_advice.hpp): each of its three answers, from
// the step's Mach number and how far past the limit the density went.
#include <gtest/gtest.h>

#include "ladle/integrate/guard_advice.hpp"

using namespace ladle;

namespace {
bool says(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
}  // namespace

TEST(GuardAdvice, FastFlowAsksForAHigherSoundSpeed) {
  // 2.9 m/s against c0 = 20 m/s: Mach 0.145.
  const std::string a = guard_advice({.deviation = 0.31, .limit = 0.3, .max_speed = 2.9, .sound_speed = 20, .h = 1.3e-3});
  EXPECT_TRUE(says(a, "sound_speed, at least 29 m/s")) << a;
  EXPECT_FALSE(says(a, "dx")) << a;
}

TEST(GuardAdvice, ASpikeJustPastTheLimitAsksForAWiderLimit) {
  const std::string a = guard_advice({.deviation = 0.4, .limit = 0.3, .max_speed = 1.5, .sound_speed = 20, .h = 1.3e-3});
  EXPECT_TRUE(says(a, "--resume with a wider [solver] max_density_deviation, e.g. 0.5")) << a;
}

TEST(GuardAdvice, AFarDeviationAtLowMachAsksForASmallerDx) {
  const std::string a = guard_advice({.deviation = 0.6, .limit = 0.3, .max_speed = 1.5, .sound_speed = 20, .h = 1.3e-3});
  EXPECT_TRUE(says(a, "a smaller [particles] dx")) << a;
  EXPECT_TRUE(says(a, "2h = 2.6 mm")) << a;
}
