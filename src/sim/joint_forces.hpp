#pragma once
// Bending, torsion and tensile spring-dampers of stem joints and supports (physics.md §1).
#include <vector>

#include "model/booked_forces.hpp"
#include "model/model.hpp"
#include "model/state.hpp"

namespace stemsim {

/// What one joint does to its two bodies this step. Force on b is -force_a.
struct JointResult {
  Vec3 force_a = Vec3::Zero();   // N, world
  Vec3 torque_a = Vec3::Zero();  // N m about a's centre (includes r x F)
  Vec3 torque_b = Vec3::Zero();  // N m about b's centre
  double energy = 0.0;           // J, stored in the springs
  double damping_power = 0.0;    // W, dissipated by the dampers (>= 0)
  // The dampers' share of force_a, torque_a and torque_b (the energy ledger books their work,
  // sim/work_booking.hpp).
  Vec3 damping_force_a = Vec3::Zero();
  Vec3 damping_torque_a = Vec3::Zero();
  Vec3 damping_torque_b = Vec3::Zero();
  double bending_moment = 0.0;   // N m, magnitude of the elastic bending moment
  double bending_energy = 0.0;   // J, stored in the bending spring (part of energy)
  double bending_factor = 1.0;   // the stiffness factor it was evaluated with
};

/// Effective bending stiffness factor of a joint: damage (bending_factor) and buckling.
double joint_bending_factor(const JointParams& joint, const State& state, std::size_t joint_id);

/// Evaluates one joint at the current state (large-rotation form: the relative rotation is
/// taken as a rotation vector theta = log(q_rest^-1 q_a^-1 q_b), torque K theta in the
/// half-way frame, K = diag(k_tor, k_b, k_b)).
JointResult evaluate_joint(const JointParams& joint, double bending_factor, const State& state);

/// Evaluates all joints into `results` (parallel) and adds their forces to the segments in a
/// fixed order, so the sum is the same for any thread count.
/// `damping` (optional) gets the dampers' forces per segment.
void apply_joint_forces(const Model& model, State& state, std::vector<JointResult>& results,
                        BookedForces::Category* damping = nullptr);

/// Marks joints whose bending moment passed their critical moment as buckled (physics.md §1).
void update_joint_buckling(const Model& model, const std::vector<JointResult>& results,
                           State& state);

/// Bending energy (J) the joints lose because their stiffness factor fell since `results`
/// were evaluated (a location damaged or a joint buckled this step): the spring at the same
/// rotation stores factor_new / factor_old of what it stored. Booked as dissipated.
double bending_energy_released(const Model& model, const std::vector<JointResult>& results,
                               const State& state);

}  // namespace stemsim
