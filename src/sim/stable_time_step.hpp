#pragma once
// Stable explicit time step from the stiffest springs (physics.md §5).
#include <vector>

#include "model/model.hpp"

namespace stemsim {

/// Critical time step 2 / omega_max of the velocity-Verlet scheme (s). omega_max^2 is bounded
/// per segment by the sum over its springs of each spring's largest eigenvalue
/// lambda = k (1/m_a + r_a^2/I_a + 1/m_b + r_b^2/I_b) (Gershgorin over spring blocks).
/// `contact_stiffness[s]` (N/m) is the largest tangent stiffness a contact can reach on
/// segment s; `contacts_per_segment` how many such contacts may act at once. The limit is
/// also at most LoadDrivenLaw::stable_step of every load-driven machine joint (2/sqrt(k/m)
/// for an undamped spring joint of inertia m).
double critical_time_step(const Model& model, const std::vector<double>& contact_stiffness,
                          double contacts_per_segment = 2.0);

}  // namespace stemsim
