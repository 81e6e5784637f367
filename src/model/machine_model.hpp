#pragma once
// A machine in the model: its URDF description, the prescribed joint motions, collision meshes
// per link and which links are measured as load cells (physics.md §4).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/triangle_mesh.hpp"
#include "machine/machine_description.hpp"
#include "machine/motion_profile.hpp"

namespace stemsim {

struct MachineModel {
  MachineDescription description;
  std::vector<std::optional<MotionProfile>> joint_motion;  // per joint; none = held at 0 (or mimic)
  std::vector<std::shared_ptr<const TriangleMesh>> link_mesh;  // per link, link frame; may be null
  std::vector<int> link_partner;   // per link: index of its material in the contact matrix
  std::vector<std::string> link_material;  // per link: material name
  /// Links whose pose follows a driven joint: the load cells, in sensors.csv order.
  std::vector<int> moving_links;
  std::vector<int> moving_link_joint;  // per moving link: the driven joint that carries it

  /// Joint positions and velocities at time t (m or rad, m/s or rad/s), indexed like joints.
  void joint_state(double t, std::vector<double>& q, std::vector<double>& qdot) const {
    q.assign(description.joints.size(), 0.0);
    qdot.assign(description.joints.size(), 0.0);
    for (std::size_t j = 0; j < joint_motion.size(); ++j) {
      if (!joint_motion[j]) continue;
      q[j] = joint_motion[j]->position(t);
      qdot[j] = joint_motion[j]->velocity(t);
    }
    // URDF mimics follow their (resolved) source joint, which mimics none.
    for (std::size_t j = 0; j < description.joints.size(); ++j) {
      const MachineJoint& joint = description.joints[j];
      if (joint.mimic_of < 0) continue;
      q[j] = joint.mimic_multiplier * q[joint.mimic_of] + joint.mimic_offset;
      qdot[j] = joint.mimic_multiplier * qdot[joint.mimic_of];
    }
  }
  /// True when joint j moves: it has a motion, or mimics a joint that has one.
  bool driven(std::size_t j) const {
    const int source = description.joints[j].mimic_of;
    return joint_motion[j].has_value() || (source >= 0 && joint_motion[source].has_value());
  }
};

}  // namespace stemsim
