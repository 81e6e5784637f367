#pragma once
// Hook through which contacts and machines join the model (contact_setup.cpp).
#include <vector>

#include "scenario/scenario.hpp"
#include "model/model.hpp"
#include "model/state.hpp"

namespace stemsim {

/// Compiles the contact material matrix and loads the machine; fills, per segment, the largest
/// contact tangent stiffness (N/m) for the time-step estimate.
void attach_contacts_and_machine(const Scenario& scenario, Model& model, State& state,
                                 std::vector<double>& contact_stiffness);

}  // namespace stemsim
