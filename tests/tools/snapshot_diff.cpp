// SPDX-License-Identifier: MIT
// snapshot_diff A.vtp B.vtp: how far two snapshots of the same run lie apart, particle by
// particle (matched by id): one JSON line with both counts, whether the ids agree, and the
// largest position (m), velocity (m/s) and pressure (Pa) differences. For check_mpi.py.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "ladle/core/error.hpp"
#include "ladle/io/point_cloud.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: snapshot_diff A.vtp B.vtp\n");
    return 2;
  }
  try {
    const ladle::PointCloud a = ladle::read_vtp(argv[1]), b = ladle::read_vtp(argv[2]);
    auto by_id = [](const ladle::PointCloud& c, const char* file) {
      const auto& id = c.require("id", 1, file).values;
      std::map<long long, size_t> m;
      for (size_t k = 0; k < id.size(); ++k)
        if (id[k] >= 0) m[(long long)id[k]] = k;  // fluid; inlet particles carry -1 - gate
      return m;
    };
    const auto ia = by_id(a, argv[1]), ib = by_id(b, argv[2]);
    const auto& va = a.require("velocity", 3, argv[1]).values;
    const auto& vb = b.require("velocity", 3, argv[2]).values;
    const auto& pa = a.require("pressure", 1, argv[1]).values;
    const auto& pb = b.require("pressure", 1, argv[2]).values;
    double dx = 0, dv = 0, dp = 0;
    long long missing = 0;
    for (const auto& [id, k] : ia) {
      const auto it = ib.find(id);
      if (it == ib.end()) {
        ++missing;
        continue;
      }
      const size_t j = it->second;
      dx = std::max(dx, (a.points[k] - b.points[j]).norm());
      for (int c = 0; c < 3; ++c) dv = std::max(dv, std::abs(va[3 * k + c] - vb[3 * j + c]));
      dp = std::max(dp, std::abs(pa[k] - pb[j]));
    }
    std::printf("{\"count_a\": %zu, \"count_b\": %zu, \"same_ids\": %s, \"max_position_difference_m\": %.6g, "
                "\"max_velocity_difference_m_s\": %.6g, \"max_pressure_difference_Pa\": %.6g}\n",
                a.points.size(), b.points.size(), missing == 0 && ia.size() == ib.size() ? "true" : "false", dx, dv,
                dp);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "snapshot_diff: %s\n", e.what());
    return 2;
  }
}
