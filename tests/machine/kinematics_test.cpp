// Forward kinematics of MachineDescription against hand-computed poses and finite differences.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "machine/machine_description.hpp"

namespace stemsim {
namespace {

Eigen::Isometry3d pose(const Vec3& translation, const Mat3& rotation = Mat3::Identity()) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = translation;
  T.linear() = rotation;
  return T;
}

Mat3 rot(double angle, const Vec3& axis) { return Eigen::AngleAxisd(angle, axis).matrix(); }

MachineJoint joint(std::string name, JointType type, int parent, int child,
                   Eigen::Isometry3d parent_T_joint, Vec3 axis) {
  MachineJoint j;
  j.name = std::move(name);
  j.type = type;
  j.parent_link = parent;
  j.child_link = child;
  j.parent_T_joint = parent_T_joint;
  j.axis = axis.normalized();
  return j;
}

/// base -> arm (revolute about z, at (1, 0, 0)) -> slider (prismatic along x, 0.5 out).
MachineDescription arm_with_slider() {
  MachineDescription m;
  for (const char* name : {"base", "arm", "slider"}) m.links.push_back(MachineLink{name, {}, {}, {}, 0});
  m.joints.push_back(joint("hinge", JointType::Revolute, 0, 1, pose(Vec3(1, 0, 0)), Vec3::UnitZ()));
  m.joints.push_back(
      joint("extend", JointType::Prismatic, 1, 2, pose(Vec3(0.5, 0, 0)), Vec3::UnitX()));
  return m;
}

TEST(LinkPoses, RevoluteThenPrismaticMatchHandComputedPoses) {
  const MachineDescription m = arm_with_slider();
  for (double theta : {0.0, 0.3, -2.0}) {
    for (double d : {0.0, 0.2}) {
      const std::vector<double> q{theta, d};
      const auto poses = m.link_poses(q);
      EXPECT_TRUE(poses[0].isApprox(Eigen::Isometry3d::Identity()));
      EXPECT_TRUE(poses[1].translation().isApprox(Vec3(1, 0, 0)));
      EXPECT_TRUE(poses[1].linear().isApprox(rot(theta, Vec3::UnitZ())));
      const double reach = 0.5 + d;
      EXPECT_TRUE(poses[2].translation().isApprox(
          Vec3(1 + reach * std::cos(theta), reach * std::sin(theta), 0)));
      EXPECT_TRUE(poses[2].linear().isApprox(rot(theta, Vec3::UnitZ())));
    }
  }
}

TEST(LinkPoses, AxisIsInTheRotatedJointFrameAndFixedJointsIgnoreTheirPosition) {
  MachineDescription m;
  for (const char* name : {"base", "a", "b"}) m.links.push_back(MachineLink{name, {}, {}, {}, 0});
  // Joint frame turned a quarter about y: its z axis is world +x.
  m.joints.push_back(joint("slide", JointType::Prismatic, 0, 1,
                           pose(Vec3(0, 1, 0), rot(std::numbers::pi / 2, Vec3::UnitY())),
                           Vec3::UnitZ()));
  m.joints.push_back(joint("weld", JointType::Fixed, 1, 2, pose(Vec3(0, 0, 2)), Vec3::Zero()));
  const std::vector<double> q{0.3, 99.0};
  const auto poses = m.link_poses(q);
  EXPECT_TRUE(poses[1].translation().isApprox(Vec3(0.3, 1, 0)));
  // Child z offset 2 in frame a (whose z is world x): world (2.3, 1, 0).
  EXPECT_TRUE(poses[2].translation().isApprox(Vec3(2.3, 1, 0)));
  const std::vector<double> wrong_size{0.3};
  EXPECT_THROW(m.link_poses(wrong_size), std::invalid_argument);
}

TEST(LinkVelocities, EqualFiniteDifferencesOfLinkPoses) {
  // A chain with rotated joint frames, two revolute and two prismatic joints.
  MachineDescription m;
  for (int i = 0; i < 5; ++i) m.links.push_back(MachineLink{fmt::format("l{}", i), {}, {}, {}, 0});
  m.joints.push_back(joint("j0", JointType::Revolute, 0, 1,
                           pose(Vec3(0.1, 0.2, 0.3), rot(0.4, Vec3(1, 1, 0).normalized())),
                           Vec3(0, 1, 1)));
  m.joints.push_back(joint("j1", JointType::Prismatic, 1, 2,
                           pose(Vec3(0.5, 0, 0), rot(-0.7, Vec3::UnitZ())), Vec3(1, 2, 3)));
  m.joints.push_back(joint("j2", JointType::Revolute, 2, 3,
                           pose(Vec3(0, 0.4, 0.1), rot(1.1, Vec3::UnitX())), Vec3::UnitX()));
  m.joints.push_back(joint("j3", JointType::Prismatic, 1, 4, pose(Vec3(0, 0, 0.7)), Vec3(0, 0, 1)));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> q(4), qdot(4);
    for (int j = 0; j < 4; ++j) {
      q[j] = u(rng);
      qdot[j] = u(rng);
    }
    std::vector<Vec3> v, w;
    m.link_velocities(q, qdot, v, w);
    const double h = 1e-6;
    std::vector<double> q_plus(4), q_minus(4);
    for (int j = 0; j < 4; ++j) {
      q_plus[j] = q[j] + h * qdot[j];
      q_minus[j] = q[j] - h * qdot[j];
    }
    const auto plus = m.link_poses(q_plus), minus = m.link_poses(q_minus);
    for (std::size_t i = 0; i < m.links.size(); ++i) {
      const Vec3 v_fd = (plus[i].translation() - minus[i].translation()) / (2 * h);
      const Eigen::AngleAxisd dR(plus[i].linear() * minus[i].linear().transpose());
      const Vec3 w_fd = dR.angle() * dR.axis() / (2 * h);
      EXPECT_NEAR((v[i] - v_fd).norm(), 0.0, 1e-8) << "link " << i;
      EXPECT_NEAR((w[i] - w_fd).norm(), 0.0, 1e-8) << "link " << i;
    }
  }
}

}  // namespace
}  // namespace stemsim
