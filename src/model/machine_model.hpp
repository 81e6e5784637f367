#pragma once
// A machine in the model: its URDF description, the prescribed joint motions, collision meshes
// per link and which links are measured as load cells (physics.md §4).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/triangle_mesh.hpp"
#include "machine/load_driven_joint.hpp"
#include "machine/machine_description.hpp"
#include "machine/motion_profile.hpp"

namespace stemsim {

struct MachineModel {
  MachineDescription description;
  std::vector<std::optional<MotionProfile>> joint_motion;  // per joint; none = held at 0 (or mimic)
  // Per joint: the law and inertia of a joint that follows a load (README "Load-driven
  // joints"); its position and velocity are State's, integrated by src/sim/machine_dynamics.
  std::vector<std::optional<LoadDrivenJoint>> joint_load;
  std::vector<std::shared_ptr<const TriangleMesh>> link_mesh;  // per link, link frame; may be null
  std::vector<int> link_partner;   // per link: index of its material in the contact matrix
  std::vector<std::string> link_material;  // per link: material name
  /// Links whose pose follows a driven joint: the load cells, in sensors.csv order.
  std::vector<int> moving_links;
  std::vector<int> moving_link_joint;  // per moving link: the driven joint that carries it

  /// Joint positions and velocities at time t (m or rad, m/s or rad/s), indexed like joints.
  /// A load-driven joint keeps the q and qdot it has (its dynamics set them; 0 when q is
  /// new), prescribed joints follow their profiles, the others are held at 0.
  void joint_state(double t, std::vector<double>& q, std::vector<double>& qdot) const {
    const std::size_t n = description.joints.size();
    q.resize(n, 0.0);
    qdot.resize(n, 0.0);
    for (std::size_t j = 0; j < n; ++j) {
      if (load_driven(j)) continue;
      const bool prescribed = j < joint_motion.size() && joint_motion[j].has_value();
      q[j] = prescribed ? joint_motion[j]->position(t) : 0.0;
      qdot[j] = prescribed ? joint_motion[j]->velocity(t) : 0.0;
    }
    // URDF mimics follow their (resolved) source joint, which mimics none.
    for (std::size_t j = 0; j < description.joints.size(); ++j) {
      const MachineJoint& joint = description.joints[j];
      if (joint.mimic_of < 0) continue;
      q[j] = joint.mimic_multiplier * q[joint.mimic_of] + joint.mimic_offset;
      qdot[j] = joint.mimic_multiplier * qdot[joint.mimic_of];
    }
  }
  /// True when joint j follows a load (not through a mimic).
  bool load_driven(std::size_t j) const { return j < joint_load.size() && joint_load[j].has_value(); }
  /// True when joint j moves: it has a motion or follows a load, or mimics a joint that does.
  bool driven(std::size_t j) const {
    const int source = description.joints[j].mimic_of;
    auto moves = [&](std::size_t i) { return joint_motion[i].has_value() || load_driven(i); };
    return moves(j) || (source >= 0 && moves(static_cast<std::size_t>(source)));
  }
};

}  // namespace stemsim
