#pragma once
// Scenario -> (Model, initial State): samples stem properties with the scenario seed, builds
// stems, supports, loads, the contact material matrix, the machine, and the time step.
#include <memory>

#include "scenario/scenario.hpp"
#include "model/model.hpp"
#include "model/state.hpp"

namespace stemsim {

struct BuiltScenario {
  std::shared_ptr<Model> model;
  State state;
};

/// Throws InputError for inconsistent input (e.g. a time step above the stable limit).
BuiltScenario build_scenario(const Scenario& scenario);

/// Rebuilds the per-segment joint index (Model::joint_offsets/joint_entries).
void index_joints(Model& model);

}  // namespace stemsim
