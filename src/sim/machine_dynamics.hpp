#pragma once
// The motion of machine joints that follow a load (README "Load-driven joints"): the same
// velocity-Verlet step as the stems, on the joint coordinate q of each load-driven joint,
// with the generalized force Q = law(q, qdot) + the stems' load on the links it carries +
// gravity on them, and inertia M from the links' URDF <inertial>:
//   qdot += (dt/2) Q_n / M;  q += dt qdot;  [contact stage at the new pose: Q_n+1];
//   qdot += (dt/2) Q_n+1 / M.
// Hard stops at the URDF limits; held (State::motions_running false) the joint stands still.
#include <span>

#include "contact_stage/contact_stage.hpp"
#include "model/model.hpp"
#include "model/state.hpp"

namespace stemsim {

/// Half kick of every load-driven joint: qdot += h Q / M with Q = State::machine_force. At a
/// hard stop a velocity into it is set to 0. While the motions are held, qdot = 0.
void kick_machine(const Model& model, State& state, double h);

/// Drift of every load-driven joint: q += dt qdot, clamped to its hard stops (the velocity
/// into the stop set to 0). Nothing while the motions are held.
void drift_machine(const Model& model, State& state, double dt);

/// State::machine_force of every load-driven joint at the current pose and velocity (N or
/// N m along +axis): its law, plus for every link it carries (directly or through a mimic with
/// multiplier mu) mu times the link's load projected on the carrying joint (prismatic: F . a;
/// revolute: the torque about the joint's axis, (tau + (p_link - p_joint) x F) . a) and mu
/// times gravity on the link's mass at its centre of mass (m g . a; revolute ((c - p_joint) x
/// m g) . a). `loads` per moving link (MachineModel::moving_links), `poses` per link (world).
/// Throws SimulationUnstable when a joint's state or force is not finite.
void load_driven_forces(const Model& model, State& state, std::span<const LinkLoad> loads,
                        std::span<const Eigen::Isometry3d> poses);

}  // namespace stemsim
