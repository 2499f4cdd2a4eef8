// SPDX-License-Identifier: MIT
#include "ladle/integrate/guard_advice.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ladle {

std::string guard_advice(const GuardScene& s) {
  char buf[400];
  if (s.max_speed > 0.1 * s.sound_speed) {
    const double needed = std::ceil(100.0 * s.max_speed) / 10.0;
    std::snprintf(buf, sizeof buf,
                  "try: a higher [fluid] sound_speed, at least %.4g m/s: the flow reaches %.3g m/s, more than a tenth of "
                  "c0 = %.3g m/s (\"auto\" takes ten times the expected top speed)",
                  needed, s.max_speed, s.sound_speed);
  } else if (s.deviation <= 1.5 * s.limit) {
    std::snprintf(buf, sizeof buf,
                  "try: --resume with a wider [solver] max_density_deviation, e.g. %.2g: the flow stays under a tenth "
                  "of c0, so this is a brief local spike (an impact); if it trips again, a smaller dx",
                  std::min(0.9, 1.5 * s.limit + 0.05));
  } else {
    std::snprintf(buf, sizeof buf,
                  "try: a smaller [particles] dx: the flow stays under a tenth of c0 (%.3g of %.3g m/s), yet the density "
                  "is %.0f %% off, so the flow there is thinner than the kernel's 2h = %.3g mm",
                  s.max_speed, s.sound_speed, 100.0 * s.deviation, 2e3 * s.h);
  }
  return buf;
}

}  // namespace ladle
