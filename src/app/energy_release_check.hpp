#pragma once
// Thermodynamic check of a finished run (physics.md §2): the plastic law's unloading branch
// f_u = f_v(d_max) ((d - d_p) / (d_max - d_p))^n_u stores f_v(d_max) (d_max - d_p) / (n_u + 1)
// of recoverable energy. Where the virgin curve rises steeply (densification past d_touch)
// and d_p = g(d_max) leaves a wide gap, that exceeds the work the loading put in: a
// load-unload cycle there would return more energy than it took (negative plastic work).
// PlasticCurveSet::energy_release_onset finds where that starts; this lists the stem
// locations whose history went past it.
#include <string>
#include <vector>

#include "model/model.hpp"
#include "model/state.hpp"

namespace stemsim {

/// One message per (stem material, partner, intact/damaged set) with locations loaded past the
/// onset: how many, the onset (mm), the largest d_max reached, and what to change. Empty if
/// none (or no plastic law).
std::vector<std::string> energy_release_warnings(const Model& model, const State& state);

}  // namespace stemsim
