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
#include "sim/work_booking.hpp"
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

TEST(EnergyBooking, OnePassGivesEachHalfKicksWorkOfATumblingStrawAsTheKicksThemselves) {
  // second_half_sums books a step's second half kick and the next step's first from one pass
  // before the kick. Reference: kick_work on the state the kicks leave (the per-kick formula,
  // F_c . (v_b + F h / (2 m)) h + T_c . (omega_b + I^-1 T h / 2) h, with v_b, omega_b taken from
  // the state after the kick). The hard case: a straw tumbling off its principal axes whose
  // orientation has drifted since omega was set, so the kick starts from I(q)^-1 L, not omega.
  Scenario sc = test::single_stem(0.05, 5, 0.05);
  BuiltScenario built = build_scenario(sc);
  const Model& m = *built.model;
  State s = std::move(built.state);
  const std::size_t n = m.segments.size();
  BookedForces booked;
  booked.reset(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double k = static_cast<double>(i) + 1.0;
    s.velocity[i] = Vec3(0.3 * k, -0.2, 0.1 * k);                  // m/s
    s.angular_velocity[i] = Vec3(300.0, 40.0 * k, -25.0);          // rad/s
    booked.damping.force[i] = Vec3(-0.02 * k, 0.01, 0.005);         // N
    booked.damping.torque[i] = Vec3(-1e-5, 2e-6 * k, 0.0);          // N m
    booked.friction.force[i] = Vec3(0.004, -0.003 * k, 0.0);
    booked.friction.torque[i] = Vec3(0.0, -3e-6, 1e-6 * k);
    booked.external.force[i] = Vec3(0.0, 0.0, -0.01);
    booked.external.torque[i] = Vec3(2e-6, 0.0, 0.0);
  }
  angular_momentum_from_velocity(m, s);
  // The drift turned every segment by omega dt: omega is now stale against L.
  for (std::size_t i = 0; i < n; ++i)
    s.orientation[i] = (Quat(Eigen::AngleAxisd(0.05, Vec3(0.6, 0.8, 0.0))) * s.orientation[i]).normalized();
  for (std::size_t i = 0; i < n; ++i) {
    s.force[i] = 3.0 * booked.damping.force[i] + booked.friction.force[i] + booked.external.force[i] +
                 Vec3(0.01, 0.0, 0.02);  // and an elastic part
    s.torque[i] = booked.damping.torque[i] + booked.friction.torque[i] + booked.external.torque[i];
  }
  const double h = 2.0e-5, h_next = 3.1e-5;  // s: the step grows
  const SecondHalfSums sums = second_half_sums(m, s, booked, h);
  const CategoryWork second = sums.second_half_kick(h), next = sums.next_first_half_kick(h, h_next);
  kick(m, s, h);
  const CategoryWork second_ref = kick_work(m, s, booked, h, true);
  const CategoryWork next_ref = kick_work(m, s, booked, h_next, false);
  auto expect_same = [](const CategoryWork& a, const CategoryWork& b) {
    for (const auto& [x, y] : {std::pair{a.damping, b.damping}, std::pair{a.friction, b.friction},
                               std::pair{a.external, b.external}}) {
      EXPECT_GT(std::abs(y), 0.0);
      EXPECT_NEAR(x, y, 1e-12 * std::abs(y));
    }
  };
  expect_same(second, second_ref);
  expect_same(next, next_ref);
}

}  // namespace
}  // namespace stemsim
