#pragma once
// The state of a run after a charge arrives (README "Square baler"): the old stems as they
// are, the new ones as built (at rest or at the feed's velocity), the machine, clocks and
// energy ledger carried on.
#include "model/model.hpp"
#include "model/state.hpp"

namespace stemsim {

/// `built` is the state of `grown_model`, a model whose first segments, stations and joints
/// are those of `old_model` (stems appended). Returns `built` with the prefix taken from `old`,
/// the machine, time, clocks and ledger of `old`, the new segments' force set to their weight
/// (the next half kick), and the kinetic energy the new stems bring booked as external work.
State grow_state(const Model& old_model, const State& old, const Model& grown_model, State built);

}  // namespace stemsim
