#pragma once
// Stable explicit time step from the stiffest springs (physics.md §5).
#include <vector>

#include "model/model.hpp"

namespace stemsim {

/// Per segment, the Gershgorin bound on omega^2 from its joint springs (1/s^2): the sum over
/// its springs of each spring's largest eigenvalue
/// lambda = k (1/m_a + r_a^2/I_a + 1/m_b + r_b^2/I_b).
std::vector<double> joint_lambda(const Model& model);
/// Per segment, 1/m + h^2/I (1/kg): how a force at the segment's end accelerates that point
/// (h: half length, I: the transverse moment of inertia). A contact spring k between segments
/// a and b adds k (mobility_a + mobility_b) to both rows of the bound; against a machine part
/// k mobility_a.
std::vector<double> contact_mobility(const Model& model);

/// Per segment, the bound on omega^2 (1/s^2) of a free end's end-contact law (contact/
/// end_bearing.hpp) beginning against a machine part or another free end, for segments with a
/// free end where `law_acts[s]` (0 elsewhere): the point force w(c) k_end delta along the
/// normal n at the end point, whose mobility there is 1/m + h^2 (1 - c^2) / I (c = cos of
/// the angle between the axis and n), so lambda = k_end max_c w(c) (1/m + h^2 (1 - c^2) / I).
/// End to end, the two ends in series (k_end / 2 for equal ends) on both mobilities give the
/// same.
std::vector<double> end_contact_lambda(const Model& model, const std::vector<double>& law_acts);

/// Critical time step 2 / omega_max of the velocity-Verlet scheme (s), with omega_max^2 the
/// largest per-segment bound: joint_lambda plus `contacts_per_segment` contacts of
/// `contact_stiffness[s]` (N/m, the largest tangent stiffness a contact can reach on segment
/// s) times contact_mobility. The limit is also at most LoadDrivenLaw::stable_step of every
/// load-driven machine joint (2/sqrt(k/m) for an undamped spring joint of inertia m).
double critical_time_step(const Model& model, const std::vector<double>& contact_stiffness,
                          double contacts_per_segment = 2.0);

/// LoadDrivenLaw::stable_step over the model's load-driven joints (s; +inf without any).
double machine_time_step_limit(const Model& model);

}  // namespace stemsim
