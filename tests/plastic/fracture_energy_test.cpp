// physics.md §5 / issue 10 item 5: the bending energy a joint loses when its stiffness drops
// (buckling past its critical moment, or a damaged location) is booked as dissipated, so the
// energy balance still closes. A cantilever under its tip load (the shipped beam scenario)
// with a critical moment below its root moment: the root joints buckle to a tenth of their
// bending stiffness while bent; their springs then store a tenth of what they did.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "plastic_fixture.hpp"
#include "sim/model_builder.hpp"
#include "sim/simulation.hpp"

namespace stemsim {
namespace {

struct Outcome {
  EnergyLedger energy;
  int buckled = 0;
};

Outcome run_cantilever(double buckled_factor) {
  // Root moment F L = 0.01 N * 0.05 m = 5e-4 N m > 3e-4 N m: the joints near the clamp buckle.
  const Scenario sc = test::load_scenario(
      "machines/beams/cantilever.yaml",
      {"materials.wheat.critical_moment=3e-4",
       "materials.wheat.buckled_bending_factor=" + std::to_string(buckled_factor)});
  BuiltScenario built = build_scenario(sc);
  Simulation sim(built.model, std::move(built.state));
#ifdef PLASTIC_TESTS_SANITIZED
  const double duration = 0.004;  // s
#else
  const double duration = 0.02;  // s: the relaxed, buckled shape
#endif
  while (sim.state().time < duration) sim.step();
  Outcome out;
  out.energy = sim.state().energy;
  out.buckled = static_cast<int>(std::count(sim.state().joint_buckled.begin(),
                                            sim.state().joint_buckled.end(), 1));
  return out;
}

TEST(FractureEnergy, BendingEnergyLostByBucklingIsBookedAndTheBalanceCloses) {
  const Outcome buckling = run_cantilever(0.1);
  ASSERT_GT(buckling.buckled, 0);
  EXPECT_GT(buckling.energy.dissipated_fracture, 0.0);
  // Unbooked, the lost energy left the balance open by 3.8 % of the load's work.
  EXPECT_LT(std::abs(buckling.energy.imbalance()), 5e-3 * buckling.energy.external_work);
  // A joint that keeps its stiffness when it buckles loses nothing.
  const Outcome stiff = run_cantilever(1.0);
  EXPECT_GT(stiff.buckled, 0);
  EXPECT_EQ(stiff.energy.dissipated_fracture, 0.0);
  EXPECT_LT(std::abs(stiff.energy.imbalance()), 5e-3 * stiff.energy.external_work);
}

}  // namespace
}  // namespace stemsim
