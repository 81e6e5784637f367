#include "machine/machine_description.hpp"

#include <stdexcept>
#include <string>

namespace stemsim {

namespace {

void check_size(std::span<const double> values, std::size_t joints, const char* what) {
  if (values.size() != joints)
    throw std::invalid_argument(std::string("MachineDescription: ") + what + " has " +
                                std::to_string(values.size()) + " entries for " +
                                std::to_string(joints) + " joints");
}

/// Child frame relative to the joint frame for joint position q (m or rad).
Eigen::Isometry3d joint_motion(const MachineJoint& joint, double q) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (joint.type == JointType::Prismatic) motion.translation() = q * joint.axis;
  if (joint.type == JointType::Revolute)
    motion.linear() = Eigen::AngleAxisd(q, joint.axis).matrix();
  return motion;
}

}  // namespace

int MachineDescription::find_link(std::string_view name) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == name) return static_cast<int>(i);
  return -1;
}

int MachineDescription::find_joint(std::string_view name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<Eigen::Isometry3d> MachineDescription::link_poses(
    std::span<const double> joint_positions) const {
  check_size(joint_positions, joints.size(), "joint_positions");
  std::vector<Eigen::Isometry3d> world_T_link(links.size(), Eigen::Isometry3d::Identity());
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const MachineJoint& joint = joints[j];
    world_T_link[joint.child_link] = world_T_link[joint.parent_link] * joint.parent_T_joint *
                                     joint_motion(joint, joint_positions[j]);
  }
  return world_T_link;
}

void MachineDescription::link_velocities(std::span<const double> q, std::span<const double> qdot,
                                         std::vector<Vec3>& v, std::vector<Vec3>& w) const {
  check_size(qdot, joints.size(), "joint_velocities");
  const std::vector<Eigen::Isometry3d> world_T_link = link_poses(q);
  v.assign(links.size(), Vec3::Zero());
  w.assign(links.size(), Vec3::Zero());
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const MachineJoint& joint = joints[j];
    const int parent = joint.parent_link, child = joint.child_link;
    const Vec3 lever = world_T_link[child].translation() - world_T_link[parent].translation();
    const Vec3 axis_W = (world_T_link[parent] * joint.parent_T_joint).linear() * joint.axis;
    w[child] = w[parent];
    v[child] = v[parent] + w[parent].cross(lever);
    if (joint.type == JointType::Revolute) w[child] += qdot[j] * axis_W;
    if (joint.type == JointType::Prismatic) v[child] += qdot[j] * axis_W;
  }
}

}  // namespace stemsim
