#pragma once
// The fitted law replayed along a measured deformation history (physics.md §2): d_max is the
// largest deformation so far, and the force at each point is PlasticCurveSet::force(d, d_max),
// i.e. the virgin curve past d_max, the unloading/reloading branch below it.
#include <vector>

#include "contact/plastic_curve_set.hpp"

namespace stemsim {

/// Largest deformation up to and including each point, m.
std::vector<double> running_max(const std::vector<double>& d);

/// Force per length (N/m) at each deformation d_i (m) of the history.
std::vector<double> replay_force_per_length(const PlasticCurveSet& law,
                                            const std::vector<double>& d);

}  // namespace stemsim
