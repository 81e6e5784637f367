#include "sim/machine_dynamics.hpp"

#include <cmath>

#include <fmt/format.h>

#include "model/machine_model.hpp"
#include "model/simulation_unstable.hpp"

namespace stemsim {

namespace {

/// A velocity into a hard stop the joint is at is taken by the stop.
void stop_velocity(const LoadDrivenJoint& joint, double q, double& qdot) {
  if ((q <= joint.lower && qdot < 0.0) || (q >= joint.upper && qdot > 0.0)) qdot = 0.0;
}

/// The generalized force (N or N m along the axis of `joint`) of force F at world point x.
double generalized(const MachineDescription& d, int joint, std::span<const Eigen::Isometry3d> poses,
                   const Vec3& force, const Vec3& torque_about_x, const Vec3& x) {
  const MachineJoint& j = d.joints[joint];
  const Vec3 axis = (poses[j.parent_link] * j.parent_T_joint).linear() * j.axis;
  if (j.type == JointType::Prismatic) return force.dot(axis);
  const Vec3 origin = poses[j.child_link].translation();  // on the axis
  return (torque_about_x + (x - origin).cross(force)).dot(axis);
}

/// Mimics of load-driven joints follow their source's new q and qdot (the contact stage sets
/// them too, at the pose it evaluates; this keeps the state whole between).
void follow_mimics(const MachineModel& m, State& state) {
  for (std::size_t j = 0; j < m.description.joints.size(); ++j) {
    const MachineJoint& joint = m.description.joints[j];
    if (joint.mimic_of < 0 || !m.load_driven(static_cast<std::size_t>(joint.mimic_of))) continue;
    state.machine_position[j] = joint.mimic_multiplier * state.machine_position[joint.mimic_of] + joint.mimic_offset;
    state.machine_velocity[j] = joint.mimic_multiplier * state.machine_velocity[joint.mimic_of];
  }
}

}  // namespace

void kick_machine(const Model& model, State& state, double h) {
  if (!model.machine) return;
  const MachineModel& m = *model.machine;
  for (std::size_t j = 0; j < m.joint_load.size(); ++j) {
    if (!m.joint_load[j]) continue;
    if (!state.motions_running) {
      state.machine_velocity[j] = 0.0;
      continue;
    }
    state.machine_velocity[j] += h * state.machine_force[j] / m.joint_load[j]->inertia;
    stop_velocity(*m.joint_load[j], state.machine_position[j], state.machine_velocity[j]);
  }
  follow_mimics(m, state);
}

void drift_machine(const Model& model, State& state, double dt) {
  if (!model.machine || !state.motions_running) return;
  const MachineModel& m = *model.machine;
  for (std::size_t j = 0; j < m.joint_load.size(); ++j) {
    if (!m.joint_load[j]) continue;
    const LoadDrivenJoint& joint = *m.joint_load[j];
    double& q = state.machine_position[j];
    q += dt * state.machine_velocity[j];
    if (q < joint.lower) q = joint.lower;
    if (q > joint.upper) q = joint.upper;
    stop_velocity(joint, q, state.machine_velocity[j]);
  }
  follow_mimics(m, state);
}

void load_driven_forces(const Model& model, State& state, std::span<const LinkLoad> loads,
                        std::span<const Eigen::Isometry3d> poses) {
  if (!model.machine) return;
  const MachineModel& m = *model.machine;
  const MachineDescription& d = m.description;
  for (std::size_t j = 0; j < m.joint_load.size(); ++j) {
    if (!m.joint_load[j]) continue;
    const LoadDrivenJoint& joint = *m.joint_load[j];
    const double q = state.machine_position[j], qdot = state.machine_velocity[j];
    double Q = joint.law.force_at(q, qdot);
    for (const CarriedLink& c : joint.carried) {
      const Eigen::Isometry3d& pose = poses[c.link];
      if (c.mass > 0.0) {
        const Vec3 x = pose * c.com;
        Q += c.multiplier * generalized(d, c.joint, poses, c.mass * model.gravity, Vec3::Zero(), x);
      }
      for (std::size_t k = 0; k < m.moving_links.size() && k < loads.size(); ++k) {
        if (m.moving_links[k] != c.link) continue;
        Q += c.multiplier *
             generalized(d, c.joint, poses, loads[k].force, loads[k].torque, pose.translation());
      }
    }
    if (!std::isfinite(Q) || !std::isfinite(q) || !std::isfinite(qdot)) {
      throw SimulationUnstable(
          state.time, -1,
          fmt::format("simulation became unstable at t = {:.6g} s: load-driven joint {} has "
                      "position {:.4g}, velocity {:.4g}, force {:.4g} (time step {:.4g} s, stable "
                      "limit {:.4g} s)",
                      state.time, d.joints[j].name, q, qdot, Q, state.time_step,
                      model.time_step_limit));
    }
    state.machine_force[j] = Q;
  }
}

}  // namespace stemsim
