#pragma once
// A baler's charge (README "Square baler", scenario `feed:`): new stems with a group's
// properties, placed without overlap with the stems already in the machine.
#include <vector>

#include "model/model.hpp"
#include "model/state.hpp"
#include "scenario/scenario.hpp"
#include "stems/stem_builder.hpp"
#include "stems/stem_placement.hpp"

namespace stemsim {

struct FedCharge {
  std::vector<StemProperties> props;  // per stem of the charge
  std::vector<StemPose> poses;        // where each arrives
};

/// Charge number `index` (0, 1, ...) of the scenario's feed. Its properties come from a random
/// stream of its own (the scenario seed and the index), drawn before its poses, so a charge has
/// the same stems whatever it had to avoid. Poses are drawn in feed.placement's region without
/// overlap with `obstacles` or each other; throws InputError at the feed's region when the
/// region has no room left.
FedCharge draw_charge(const Scenario& scenario, int index, std::vector<PlacedStem> obstacles);

/// The properties of charge `index` only (poses at the region's corner, overlapping): what
/// the stable time step and a resumed run need, where the stems lie does not matter.
FedCharge charge_properties(const Scenario& scenario, int index);

/// Every segment of the model as a capsule at `state`, for placing a charge among them.
std::vector<PlacedStem> segment_capsules(const Model& model, const State& state);

}  // namespace stemsim
