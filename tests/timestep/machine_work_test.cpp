// The machine's work on the stems is booked from each link's own motion over the step
// (ContactPower::machine_work: the stems' load, trapezoid over the step, times the link's
// displacement), so the energy balance does not depend on where a stroke reversal falls
// within a step. The hard case: the classic Hertz law (k delta^1.5) on the plate press, one
// load-unload cycle at 20 mm/s reversing at ~800 N. Until 2026-12-18 the link's work was its
// power at the step's end velocity times the step: a step across the reversal booked the whole
// step at the new velocity, 800 N x 0.02 m/s x dt of error each time, and the balance read
// 0.030 at 5.0e-6 s and 0.013 at 6.9e-6 s (not monotone in the step). Now 5.2e-5 and 1.6e-4.
#include <gtest/gtest.h>

#include <cstdio>

#include "step_fixture.hpp"

namespace stemsim::test {
namespace {

TEST(MachineWork, AStrokeReversingAtPeakForceClosesTheBalanceWhateverTheStep) {
  if (kSanitized) GTEST_SKIP() << "two runs of ~2e4 steps: Release build only";
  const std::vector<std::string> cycle{"motion.0.profile.velocity=-0.02",
                                       "motion.0.profile.amplitudes=[0.0012]",
                                       "simulation.duration=0.12", "output.vtk=false"};
  for (const char* step : {"5.0e-6", "6.9e-6"}) {
    const Scenario sc = load_scenario("machines/plate-press/single-stem-compare-hertz.yaml",
                                      with(cycle, std::string("simulation.time_step=") + step));
    const RunFigures f = run_figures(sc);
    std::printf("[measured] Hertz cycle at %s s: peak %.5g N, balance error %.3g\n", step,
                f.peak_force, f.balance_error);
    EXPECT_GT(f.peak_force, 700.0);  // N: the reversal is at a high force
    EXPECT_LT(f.balance_error, 1e-3) << "time step " << step;
  }
}

}  // namespace
}  // namespace stemsim::test
