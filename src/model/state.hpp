#pragma once
// The State: everything that stepping changes (style.md: model vs state).
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace stemsim {

struct EnergyLedger {
  double kinetic = 0.0;          // J
  double elastic_joints = 0.0;   // J, bond springs
  double elastic_contacts = 0.0; // J, recoverable contact energy
  double elastic_friction = 0.0; // J, what the friction springs (Cundall–Strack) store now
  double dissipated_damping = 0.0;   // J, joint + contact + global damping
  double friction_work = 0.0;        // J, work of friction on the relative motion so far
  double dissipated_plastic = 0.0;   // J
  double dissipated_fracture = 0.0;  // J, bending energy released when joints lose stiffness
  double external_work = 0.0;        // J, gravity, point loads and machines on the stems
  double initial_total = 0.0;        // J, kinetic + elastic at t = 0
  // J: the work the damping, friction and external forces of now will do on the segments in
  // the next step's first half kick (sim/work_booking.hpp), booked when it is made.
  double pending_damping = 0.0, pending_friction = 0.0, pending_external = 0.0;
  /// Stored and recoverable: the bonds, the normal contacts and the friction springs (the
  /// springs' energy is friction work not yet dissipated: left out, the balance would miss it).
  double elastic() const { return elastic_joints + elastic_contacts + elastic_friction; }
  /// J: friction work less what its springs store now.
  double dissipated_friction() const { return friction_work - elastic_friction; }
  double dissipated() const {
    return dissipated_damping + dissipated_friction() + dissipated_plastic + dissipated_fracture;
  }
  /// E_kin + E_el + E_diss - W_ext - E_0: zero for a closed balance (physics.md §5).
  double imbalance() const { return kinetic + elastic() + dissipated() - external_work - initial_total; }
};

struct State {
  double time = 0.0;   // s
  std::int64_t step = 0;
  /// Length of the next step (s): Model::time_step, or with an adaptive step the one chosen
  /// from the stiffness in use at the last force evaluation (sim/adaptive_step.hpp).
  double time_step = 0.0;
  /// Stable limit (s) of the state at the last force evaluation (adaptive steps; else 0), and
  /// the shortest and longest step taken so far (s; 0 before the first).
  double stable_limit_now = 0.0;
  double shortest_step = 0.0, longest_step = 0.0;

  // Per segment (structure of arrays), world frame.
  std::vector<Vec3> position;          // m, centre
  std::vector<Quat> orientation;       // body -> world
  std::vector<Vec3> velocity;          // m/s
  std::vector<Vec3> angular_momentum;  // kg m^2/s (primary rotational state)
  std::vector<Vec3> angular_velocity;  // rad/s (derived from angular momentum)
  std::vector<Vec3> force;             // N, accumulated this step
  std::vector<Vec3> torque;            // N m, about the centre

  // Plastic history per station (Model::stations_per_segment per segment).
  std::vector<double> d_max;           // m, largest deformation reached
  std::vector<std::uint8_t> damaged;   // 0/1
  std::vector<std::int16_t> d_max_partner;  // contact partner whose law set d_max (-1 none)

  // Per joint.
  std::vector<std::uint8_t> joint_buckled;  // 0/1

  // Machine joints (indexed like the machine's driven joints).
  std::vector<double> machine_position;  // m or rad
  std::vector<double> machine_velocity;  // m/s or rad/s
  // Generalized force on each load-driven joint at the last force evaluation (N or N m along
  // +axis: its law, the stems' load, gravity on its links), for the next half kick; 0 elsewhere.
  std::vector<double> machine_force;
  // Clock of the machine motions (s): advances with `time` while motions run; a phase that
  // holds them (settle, relaxation) stops it and the machine stands still (velocity 0).
  double motion_time = 0.0;
  bool motions_running = true;
  double phase_damping = 0.0;  // 1/s, global damping the current phase adds (e.g. a settle)

  EnergyLedger energy;
};

}  // namespace stemsim
