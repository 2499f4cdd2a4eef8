// SPDX-License-Identifier: MIT
#include "ladle/core/case_types.hpp"

namespace ladle {

Real FlowSchedule::speed(Real t, Real gate_area) const {
  switch (kind) {
    case ScheduleKind::Velocity: return velocity;
    case ScheduleKind::FlowRate: return gate_area > 0 ? flow_rate / gate_area : 0.0;
    case ScheduleKind::Table: {
      if (t <= table.front().first) return table.front().second;
      if (t >= table.back().first) return table.back().second;
      for (size_t k = 1; k < table.size(); ++k)
        if (t <= table[k].first) {
          auto [t0, v0] = table[k - 1];
          auto [t1, v1] = table[k];
          return v0 + (v1 - v0) * (t - t0) / (t1 - t0);
        }
      return table.back().second;
    }
  }
  return 0.0;
}

Real FlowSchedule::distance(Real t, Real gate_area) const {
  if (kind != ScheduleKind::Table) return speed(0, gate_area) * t;
  // Piecewise-linear velocity: exact trapezoids, constant extension at both ends.
  Real d = 0.0;
  Real prev_t = 0.0;
  Real prev_v = speed(0.0, gate_area);
  std::vector<Real> knots;
  for (auto& [tk, _] : table)
    if (tk > 0 && tk < t) knots.push_back(tk);
  knots.push_back(t);
  for (Real tk : knots) {
    Real vk = speed(tk, gate_area);
    d += 0.5 * (prev_v + vk) * (tk - prev_t);
    prev_t = tk;
    prev_v = vk;
  }
  return d;
}

}  // namespace ladle
