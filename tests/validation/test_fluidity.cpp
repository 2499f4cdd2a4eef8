// SPDX-License-Identifier: MIT
// Fluidity (issue 20, prove-it 4): A356 runs from a reservoir along a thin channel chilled by
// its mold until the channel chokes, data/cases/validation/fluidity-2d.toml through the CAD
// pipeline, at three superheats and at twice the case's dx (the suite's time; scripts/validate
// runs the case's dx). The flow length must grow with the superheat, and the flow must stop.
// Against Flemings' estimate of the flow time (Flemings, Niiyama & Taylor 1961, AFS Trans. 69,
// 625; the slot form in Flemings, Solidification Processing, 1974, ch. 7):
//   t_f = (A/S) rho (kappa L + c dT) / (h (T_l - T_0)),   L_f = V t_f,
// with A/S the channel's area over its perimeter (a slot: half its thickness), kappa the solid
// fraction at which the tip stops (here the coherency fraction), dT the superheat and T_0 the
// mold. V is the front's own mean speed here, so the figure compared is the flow time. A bound
// that holds whatever the mixing: the flow stops when a whole section is held (fs >= kappa), so
// its metal has given up at least kappa L + c dT a unit mass, and no wall draws more than
// h (T_pour - T_0) a unit area, so
//   t_stop >= (A/S) rho (kappa L + c dT) / (h (T_pour - T_0)).
// The bound counts the channel's walls only: the reservoir's walls chill the metal a little
// before it enters, which it leaves out (the closest pour stops at 0.55 s against 0.35 s).
// Flemings' metal is mixed over the section; here the core stays liquid behind a shell that
// grows from the walls (docs/validation.md section 8 gives the gap).
// Labelled validation: one to two minutes a superheat, too slow for the sanitizer build.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "scenarios.hpp"

using namespace ladle;
using namespace ladle::validation;

TEST(Fluidity, FlowLengthGrowsWithSuperheatAndStopsNoSoonerThanTheWallAllows) {
  std::vector<Fluidity> runs;
  for (double superheat : {20.0, 40.0, 60.0}) {
    Fluidity r;
    r.case_file = std::string(LADLE_SOURCE_DIR) + "/data/cases/validation/fluidity-2d.toml";
    r.superheat = superheat;
    r.dx_scale = 2.0;
    run(r);
    runs.push_back(r);
    std::printf("fluidity, superheat %.0f K: flow length %.1f mm, stopped at %.3f s (%s), Flemings' t_f %.3f s "
                "(%+.1f %%), mean front speed %.2f m/s, Flemings' length at it %.1f mm; held %.2f of the channel's metal\n",
                r.superheat, r.length * 1e3, r.stop_time, r.stopped ? "still" : "still moving at the end",
                r.flemings_time, 100 * (r.stop_time / r.flemings_time - 1), r.length / r.stop_time,
                r.length / r.stop_time * r.flemings_time * 1e3, r.held_share);
  }
  for (size_t k = 0; k < runs.size(); ++k) {
    EXPECT_TRUE(runs[k].stopped) << "superheat " << runs[k].superheat << " K: the flow did not stop";
    EXPECT_GE(runs[k].stop_time, runs[k].bound_time) << "the wall drew heat faster than h (T_pour - T_0) allows";
    if (k > 0) {
      EXPECT_GT(runs[k].length, runs[k - 1].length) << "the flow length grows with the superheat";
    }
  }
}
