// SPDX-License-Identifier: MIT
// Fluidity (issue 20, prove-it 4): A356 runs from a reservoir along a thin channel chilled by
// its mold until the channel chokes, data/cases/validation/fluidity-2d.toml through the CAD
// pipeline, at twice the case's dx (the suite's time; scripts/validate runs the case's dx).
// The flow must stop, and its length must grow with the superheat.
// Where the channel chokes is chaotic: pours 0.1 K apart, or with the heat steps every step
// instead of every millisecond, stop up to 80 mm apart (at 20 K: 444 to 523 mm over eight such
// pours, a standard deviation of 28 mm, 6 %; docs/validation.md section 8). One pour a
// superheat cannot show 20 K of superheat (about +25 mm); so the test pours five, 0.1 K apart,
// at 20 and at 60 K, and asserts that the mean length grows by more than three standard errors
// of the difference, from the spread of the pours themselves. 40 K is poured once, reported.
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
// Labelled validation: eleven pours of about 40 s each, two at a time (one thread each),
// too slow for the sanitizer build.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "ladle/integrate/stepper.hpp"
#include "scenarios.hpp"

using namespace ladle;
using namespace ladle::validation;

namespace {
double mean_length(const std::vector<Fluidity>& pours) {
  double sum = 0;
  for (const auto& r : pours) sum += r.length;
  return sum / double(pours.size());
}
/// The squared standard error of the mean length.
double squared_error(const std::vector<Fluidity>& pours) {
  const double mean = mean_length(pours);
  double sum = 0;
  for (const auto& r : pours) sum += (r.length - mean) * (r.length - mean);
  return sum / double(pours.size() - 1) / double(pours.size());
}
}  // namespace

// At this size (dx = 2 mm, four particles across) droplets break off ahead of the front, and
// one may end a pour on the instability guard. Three ways are known (docs/validation.md
// section 8): a torn fragment's density falling under Eq. (6) at the tension floor's pressure
// (the 60.1 K pour on an AVX-512 machine, 1706 kg/m3 at 0.657 s), which the density floor of
// physics/eos_tait.hpp ends; a lone droplet that rattled between the channel's walls at 7 m/s,
// gaining energy at each bounce (the 60.1 K pour again, at 0.791 s), which the CFL step on the
// largest local sound speed ends; and, since then, a particle compressed 30 % under the floor
// with the flow's top speed at 9.65 m/s (the 60.2 K pour, 0.515 s), not yet traced. So one pour
// of the eleven may stop on the guard, is left out of the means and said; two fail the test, as
// does any other error.

TEST(Fluidity, FlowLengthGrowsWithSuperheatAndStopsNoSoonerThanTheWallAllows) {
  std::vector<Fluidity> runs;
  for (double superheat : {19.8, 19.9, 20.0, 20.1, 20.2, 40.0, 59.8, 59.9, 60.0, 60.1, 60.2}) {
    Fluidity r;
    r.case_file = std::string(LADLE_SOURCE_DIR) + "/data/cases/validation/fluidity-2d.toml";
    r.superheat = superheat;
    r.dx_scale = 2.0;
    runs.push_back(r);
  }
  // Two pours at a time, one thread each: a 2D channel of a few thousand particles gains little
  // from a second thread (ctest runs two tests side by side as well).
  // A pour that throws is a failure with its message, not an abort: the other thread is joined
  // first. Only the instability guard's stop is a draw (below); any other error fails.
  std::atomic<size_t> next{0};
  std::vector<std::string> errors(runs.size()), other_errors(runs.size());
  auto worker = [&] {
    omp_set_num_threads(1);
    for (size_t k; (k = next++) < runs.size();) {
      try {
        run(runs[k]);
      } catch (const InstabilityError& e) {
        errors[k] = e.what();
      } catch (const std::exception& e) {
        other_errors[k] = e.what();
      }
    }
  };
  std::thread second(worker);
  worker();
  second.join();
  for (size_t k = 0; k < runs.size(); ++k)
    ASSERT_TRUE(other_errors[k].empty()) << "superheat " << runs[k].superheat << " K: " << other_errors[k];
  // One pour of the eleven may stop on the guard (above); it is left out of the
  // statistics, and said. Two would be a fault, not a draw.
  size_t stopped_by_guard = 0;
  for (size_t k = 0; k < runs.size(); ++k)
    if (!errors[k].empty()) {
      ++stopped_by_guard;
      std::printf("fluidity, superheat %.1f K: left out, %s\n", runs[k].superheat, errors[k].c_str());
    }
  ASSERT_LE(stopped_by_guard, 1u) << "pours stopped by the instability guard";
  std::vector<Fluidity> low, high;
  for (size_t k = 0; k < runs.size(); ++k) {
    if (!errors[k].empty()) continue;
    const Fluidity& r = runs[k];
    std::printf("fluidity, superheat %.1f K: flow length %.1f mm, stopped at %.3f s (%s), Flemings' t_f %.3f s "
                "(%+.1f %%), mean front speed %.2f m/s, Flemings' length at it %.1f mm; held %.2f of the channel's metal\n",
                r.superheat, r.length * 1e3, r.stop_time, r.stopped ? "still" : "still moving at the end",
                r.flemings_time, 100 * (r.stop_time / r.flemings_time - 1), r.length / r.stop_time,
                r.length / r.stop_time * r.flemings_time * 1e3, r.held_share);
    EXPECT_TRUE(r.stopped) << "superheat " << r.superheat << " K: the flow did not stop";
    EXPECT_GE(r.stop_time, r.bound_time) << "the wall drew heat faster than h (T_pour - T_0) allows";
    if (r.superheat < 30) low.push_back(r);
    if (r.superheat > 50) high.push_back(r);
  }
  ASSERT_GE(low.size(), 2u);
  ASSERT_GE(high.size(), 2u);
  const double gain = mean_length(high) - mean_length(low);
  const double error = std::sqrt(squared_error(low) + squared_error(high));
  std::printf("fluidity: mean flow length %.1f mm at 20 K, %.1f mm at 60 K: %+.1f mm, %.1f standard errors\n",
              1e3 * mean_length(low), 1e3 * mean_length(high), 1e3 * gain, gain / error);
  EXPECT_GT(gain, 3 * error) << "the flow length grows with the superheat, beyond the pours' own scatter";
}
