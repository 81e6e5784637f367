#pragma once
// A machine as a tree of rigid links joined by fixed, prismatic and revolute joints (URDF
// kinematics, physics.md §4). Links carry their collision surfaces in the link frame. Pure
// data plus forward kinematics; loading lives in urdf_machine.hpp.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/vec.hpp"
#include "machine/welded_mesh.hpp"

namespace stemsim {

/// One collision element of a link.
struct LinkShape {
  WeldedMesh mesh;                                                 // m, in the shape's own frame
  Eigen::Isometry3d link_T_shape = Eigen::Isometry3d::Identity();  // shape frame in link frame
};

/// URDF <inertial>: mass and inertia of a link (used where a joint follows a load).
struct LinkInertial {
  double mass = 0.0;  // kg
  Eigen::Isometry3d link_T_com = Eigen::Isometry3d::Identity();  // <origin>: centre of mass frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // kg m^2 about the centre of mass, that frame
};

struct MachineLink {
  std::string name;
  std::vector<LinkShape> shapes;  // empty: a link without geometry (e.g. a frame)
  WeldedMesh mesh_in_link_frame;  // m, all shapes mapped into the link frame and appended
  std::optional<LinkInertial> inertial;  // none without an <inertial> element
  int inertial_line = 0;  // line of <inertial> in the URDF, else of <link> (messages)
};

enum class JointType { Fixed, Prismatic, Revolute };

struct MachineJoint {
  std::string name;
  JointType type = JointType::Fixed;
  int parent_link = -1;  // index into MachineDescription::links
  int child_link = -1;
  // Joint frame in the parent link frame (URDF <origin>). At position 0 the child link frame
  // is the joint frame.
  Eigen::Isometry3d parent_T_joint = Eigen::Isometry3d::Identity();
  Vec3 axis = Vec3::Zero();  // unit, joint frame; zero for fixed joints
  double lower = 0.0;        // m or rad (URDF <limit>; -inf for continuous joints)
  double upper = 0.0;        // m or rad (+inf for continuous joints)
  // URDF <mimic joint multiplier offset>, resolved through chains of mimics to a joint that
  // mimics none: position = mimic_multiplier * position(mimic_of) + mimic_offset.
  int mimic_of = -1;             // index into MachineDescription::joints; -1: no mimic
  double mimic_multiplier = 1.0;
  double mimic_offset = 0.0;     // m or rad
};

struct MachineDescription {
  std::string file;                  // absolute path of the URDF
  std::vector<MachineLink> links;    // root first, every parent before its children
  std::vector<MachineJoint> joints;  // ordered so that joint j's parent link is already placed
                                     // by joints 0..j-1 (topological order)
  int root_link = 0;                 // fixed in the world: world frame = root link frame

  /// Index of the link or joint of that name, -1 if none.
  int find_link(std::string_view name) const;
  int find_joint(std::string_view name) const;

  /// World pose of every link (indexed like links) for the given joint positions (m or rad,
  /// indexed like joints; fixed joints ignore theirs):
  /// world_T_child = world_T_parent * parent_T_joint * motion(q), motion = translation
  /// q * axis (prismatic) or rotation by q about axis (revolute).
  /// Throws std::invalid_argument if the span size differs from the joint count.
  std::vector<Eigen::Isometry3d> link_poses(std::span<const double> joint_positions) const;

  /// World linear velocity v (m/s, of each link's origin) and angular velocity w (rad/s) of
  /// every link for joint positions q and velocities qdot (indexed like joints):
  /// w_child = w_parent + qdot R axis (revolute),
  /// v_child = v_parent + w_parent x (p_child - p_parent) + qdot R axis (prismatic),
  /// R = world rotation of the joint frame. A point p of a link moves at v + w x (p - origin).
  void link_velocities(std::span<const double> q, std::span<const double> qdot,
                       std::vector<Vec3>& v, std::vector<Vec3>& w) const;
};

}  // namespace stemsim
