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
// Flemings' metal is mixed over the section; here the core stays liquid behind a shell that
// grows from the walls (docs/validation.md section 8 gives the gap).
// Labelled validation: one to two minutes a superheat, too slow for the sanitizer build.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "ladle/geometry/mesher.hpp"
#include "ladle/integrate/simulation.hpp"
#include "ladle/io/case_config.hpp"
#include "ladle/thermal/enthalpy_curve.hpp"

using namespace ladle;

namespace {

struct FluidityRun {
  double superheat = 0;     ///< K
  double length = 0;        ///< m, the front's farthest reach along the channel
  double stop_time = 0;     ///< s, when the front came within dx of it
  double flemings_time = 0; ///< s, t_f above
  double bound_time = 0;    ///< s, the lower bound above
  bool stopped = false;     ///< the front stood still for `still_for` before the end time
  double held_share = 0;    ///< of the metal in the channel, the share held (fs >= coherency)
};

constexpr double channel_half_thickness = 0.004;  // m: data/molds/fluidity_channel.stl, y [0, 8] mm

FluidityRun pour(double superheat, double dx_scale) {
  CaseConfig c = read_case(std::string(LADLE_SOURCE_DIR) + "/data/cases/validation/fluidity-2d.toml");
  c.dx *= dx_scale;
  ThermalSettings& t = c.thermal;
  t.pour_temperature = t.initial_temperature = t.liquidus + superheat;
  MeshResult mesh = build_mesh(c);
  Simulation sim(SolverSettings::from_case(c), mesh.particles, &mesh.cavity);
  const EnthalpyCurve& curve = *sim.domain().enthalpy_curve;

  FluidityRun r;
  r.superheat = superheat;
  r.flemings_time = channel_half_thickness * c.density * (t.coherency * t.latent_heat + t.specific_heat * superheat) /
                    (t.heat_transfer_coefficient * (t.liquidus - t.mold_temperature));
  r.bound_time = r.flemings_time * (t.liquidus - t.mold_temperature) / (t.pour_temperature - t.mold_temperature);
  // The front: the farthest metal in the channel (x > 0), sampled every 10 ms.
  const double sample = 0.01, still_for = 0.15;
  std::vector<double> front;
  while (sim.time() < c.end_time - 1e-12) {
    const double next = sample * double(front.size() + 1);
    while (sim.time() < next - 1e-12) sim.step(next - sim.time());
    double x_max = 0;
    for (const Vec3& x : sim.fluid().x) x_max = std::max(x_max, double(x.x()));
    front.push_back(x_max);
    if (front.size() % 5 == 0)
      std::fprintf(stderr, "  t %.2f s: front %.1f mm, %zu steps\n", sim.time(), x_max * 1e3, size_t(sim.step_count()));
    const size_t window = size_t(still_for / sample + 0.5);
    if (front.size() > window && front.back() - front[front.size() - 1 - window] < 0.5 * c.dx && front.back() > 0.05) {
      r.stopped = true;
      break;
    }
  }
  r.length = front.back() + 0.5 * c.dx;
  for (size_t k = 0; k < front.size(); ++k)
    if (front[k] >= front.back() - c.dx) {
      r.stop_time = sample * double(k + 1);
      break;
    }
  size_t in_channel = 0, held = 0;
  const FluidParticles& f = sim.fluid();
  for (size_t i = 0; i < f.size(); ++i) {
    if (f.x[i].x() <= 0) continue;
    ++in_channel;
    held += curve.held(curve.solid_fraction(f.enthalpy[i])) ? 1 : 0;
  }
  r.held_share = double(held) / double(std::max<size_t>(in_channel, 1));
  return r;
}

}  // namespace

TEST(Fluidity, FlowLengthGrowsWithSuperheatAndStopsNoSoonerThanTheWallAllows) {
  std::vector<FluidityRun> runs;
  for (double superheat : {20.0, 40.0, 60.0}) {
    runs.push_back(pour(superheat, 2.0));
    const FluidityRun& r = runs.back();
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
