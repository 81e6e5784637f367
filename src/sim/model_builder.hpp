#pragma once
// Scenario -> (Model, initial State): samples stem properties with the scenario seed, builds
// stems, supports, loads, the contact material matrix, the machine, and the time step.
#include <memory>
#include <span>

#include "scenario/scenario.hpp"
#include "model/model.hpp"
#include "model/state.hpp"

namespace stemsim {

struct FedCharge;  // feed/fed_charge.hpp

struct BuiltScenario {
  std::shared_ptr<Model> model;
  State state;
};

/// Throws InputError for inconsistent input (e.g. a time step above the stable limit).
/// `charges`: a baler's charges fed so far (src/feed), appended after the groups' stems in
/// order; with a feed, the time step is the one of the model with every charge the run gets.
BuiltScenario build_scenario(const Scenario& scenario, std::span<const FedCharge> charges = {});

/// Rebuilds the per-segment joint index (Model::joint_offsets/joint_entries).
void index_joints(Model& model);

}  // namespace stemsim
