// The works the energy ledger books from forces with no stored energy (damping, friction, the
// external loads; physics.md §5, sim/work_booking.hpp) are booked half kick by half kick, each
// category's force at the kick's mean velocity. Velocity Verlet changes the kinetic energy
// only in its kicks, so a body whose forces are all of that kind closes its balance to
// rounding: a straw falling through a viscous drag (global damping) while it spins about a
// transverse axis (the drift then turns its inertia about L, which keeps the kinetic energy).
// Booked from the powers at the half-step velocity, as before, the balance missed
// F_c . F dt^2 / (2 m) each step: 6.7e-5 of the energy for the fall alone (no spin) at this step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/integrator.hpp"
#include "sim/model_builder.hpp"
#include "sim/simulation.hpp"
#include "wheat_fixture.hpp"

namespace stemsim {
namespace {

TEST(EnergyBooking, AStrawFallingAndSpinningThroughADragClosesItsBalanceToRounding) {
  Scenario sc = test::single_stem(0.05, 1, 0.05);
  sc.simulation.gravity = Vec3(0, 0, -9.81);
  sc.simulation.global_damping = 50.0;  // 1/s: drag -c m v and -c I omega
  sc.simulation.auto_time_step = false;
  sc.simulation.time_step = 1.0e-5;  // s: 5000 steps
  BuiltScenario built = build_scenario(sc);
  for (auto& w : built.state.angular_velocity) w = Vec3(0, 40.0, 0);  // rad/s, transverse
  angular_momentum_from_velocity(*built.model, built.state);
  Simulation sim(built.model, std::move(built.state));
  double worst = 0.0;  // J
  while (sim.state().time < sc.simulation.duration) {
    sim.step();
    worst = std::max(worst, std::abs(sim.state().energy.imbalance()));
  }
  const EnergyLedger& e = sim.state().energy;
  const double scale = e.external_work + e.initial_total;  // J
  std::printf("[measured] falling, spinning straw in a drag: gravity's work %.6g J, damping %.6g J, "
              "largest imbalance %.3g of it\n", e.external_work, e.dissipated_damping, worst / scale);
  ASSERT_GT(e.dissipated_damping, 0.1 * scale);  // the drag took a good part of it
  EXPECT_LT(worst, 1e-10 * scale);
}

}  // namespace
}  // namespace stemsim
