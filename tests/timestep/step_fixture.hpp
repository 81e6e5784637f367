#pragma once
// Shared runs of the time-step tests: a scenario run to its end in-process, with the figures
// the adaptive step must reproduce (the top plate's peak force, the plastic work, the energy
// balance) and the steps it took.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "plastic_fixture.hpp"

namespace stemsim::test {

struct RunFigures {
  double peak_force = 0.0;     // N, largest load-cell force of the first moving link along z
  double plastic_work = 0.0;   // J, from the laws' curves
  double balance_error = 0.0;  // |imbalance| / largest energy term
  long long steps = 0;
  double shortest = 0.0, longest = 0.0;  // s
};

/// Runs `sc` to its duration. `each_step` (optional) sees the simulation after every step.
template <class EachStep>
RunFigures run_figures(const Scenario& sc, EachStep each_step) {
  BuiltScenario built = build_scenario(sc);
  Simulation sim(built.model, std::move(built.state));
  RunFigures f;
  while (sim.state().time < sc.simulation.duration - 0.5 * sim.state().time_step) {
    each_step(sim, built.model);
    sim.step();
    f.peak_force = std::max(f.peak_force, sim.link_loads().at(0).force.z());
  }
  const EnergyLedger& e = sim.state().energy;
  const double scale = std::max({std::abs(e.external_work), e.kinetic + e.elastic() + e.dissipated(),
                                 std::abs(e.initial_total), 1e-300});
  f.plastic_work = sim.plastic_work();
  f.balance_error = std::abs(e.imbalance()) / scale;
  f.steps = sim.state().step;
  f.shortest = sim.state().shortest_step;
  f.longest = sim.state().longest_step;
  return f;
}

inline RunFigures run_figures(const Scenario& sc) {
  return run_figures(sc, [](const Simulation&, const std::shared_ptr<Model>&) {});
}

/// `state` at rest with the machine held where it is and no force summed yet: the state whose
/// forces the stiffness tests differentiate (damping and friction rates play no part).
inline State at_rest(State state) {
  for (auto& v : state.velocity) v.setZero();
  for (auto& v : state.angular_momentum) v.setZero();
  for (auto& v : state.angular_velocity) v.setZero();
  state.motions_running = false;
  std::fill(state.force.begin(), state.force.end(), Vec3::Zero());
  std::fill(state.torque.begin(), state.torque.end(), Vec3::Zero());
  return state;
}

inline std::vector<std::string> with(std::vector<std::string> overrides, const std::string& more) {
  overrides.push_back(more);
  return overrides;
}

}  // namespace stemsim::test
