// The shipped machines load with the documented links, joints and surface heights.
#include <gtest/gtest.h>

#include <algorithm>

#include "machine/urdf_machine.hpp"
#include "test_support.hpp"

namespace stemsim {
namespace {

WeldedMesh world_mesh(const MachineDescription& m, const std::vector<Eigen::Isometry3d>& poses,
                      const std::string& link) {
  const int i = m.find_link(link);
  EXPECT_GE(i, 0) << link;
  return transformed(m.links.at(i).mesh_in_link_frame, poses.at(i));
}

int vertices_at_height(const WeldedMesh& mesh, double z) {
  return static_cast<int>(
      std::count_if(mesh.vertices.begin(), mesh.vertices.end(),
                    [&](const Vec3& v) { return std::abs(v.z() - z) < 1e-12; }));
}

TEST(ShippedMachines, PlatePressSurfacesAndSlide) {
  const MachineDescription m =
      load_urdf(test::source_dir() / "machines/plate-press/plate-press.urdf", {});
  ASSERT_EQ(m.links.size(), 2u);
  EXPECT_EQ(m.links[m.root_link].name, "base_plate");
  ASSERT_EQ(m.joints.size(), 1u);
  const MachineJoint& slide = m.joints[0];
  EXPECT_EQ(slide.name, "top_plate_slide");
  EXPECT_EQ(slide.type, JointType::Prismatic);
  EXPECT_TRUE(slide.axis.isApprox(Vec3::UnitZ()));
  EXPECT_EQ(m.links[slide.child_link].name, "top_plate");

  // Link frames: base top face at z = 0, top plate bottom face at z = 0.
  const auto [base_lo, base_hi] = bounds(m.links[m.find_link("base_plate")].mesh_in_link_frame);
  EXPECT_NEAR(base_hi.z(), 0.0, 1e-12);
  EXPECT_NEAR(base_lo.z(), -0.005, 1e-12);
  EXPECT_NEAR(base_hi.x() - base_lo.x(), 0.1, 1e-12);
  EXPECT_NEAR(base_hi.y() - base_lo.y(), 0.1, 1e-12);
  const auto [top_lo, top_hi] = bounds(m.links[m.find_link("top_plate")].mesh_in_link_frame);
  EXPECT_NEAR(top_lo.z(), 0.0, 1e-12);
  EXPECT_NEAR(top_hi.z(), 0.005, 1e-12);

  // World: at position 0 the gap is 3.5 mm, a position of -1 mm closes it to 2.5 mm.
  for (double q : {0.0, -0.001}) {
    const std::vector<double> positions{q};
    const auto poses = m.link_poses(positions);
    const WeldedMesh top = world_mesh(m, poses, "top_plate");
    EXPECT_NEAR(bounds(top)[0].z(), 0.0035 + q, 1e-12);
    EXPECT_EQ(vertices_at_height(top, 0.0035 + q), 21 * 21);  // gridded contact face
    EXPECT_EQ(vertices_at_height(world_mesh(m, poses, "base_plate"), 0.0), 21 * 21);
  }
}

TEST(ShippedMachines, ThreePointBendSupportsAndNose) {
  const MachineDescription m =
      load_urdf(test::source_dir() / "machines/three-point-bend/three-point-bend.urdf", {});
  ASSERT_EQ(m.links.size(), 4u);
  EXPECT_EQ(m.links[m.root_link].name, "frame");
  EXPECT_TRUE(m.links[m.root_link].shapes.empty());
  const int nose_slide = m.find_joint("nose_slide");
  ASSERT_GE(nose_slide, 0);
  EXPECT_EQ(m.joints[nose_slide].type, JointType::Prismatic);
  EXPECT_TRUE(m.joints[nose_slide].axis.isApprox(Vec3::UnitZ()));
  EXPECT_EQ(m.links[m.joints[nose_slide].child_link].name, "nose");
  EXPECT_EQ(m.joints[m.find_joint("support_left_mount")].type, JointType::Fixed);
  EXPECT_EQ(m.joints[m.find_joint("support_right_mount")].type, JointType::Fixed);

  std::vector<double> q(m.joints.size(), 0.0);
  for (double nose_q : {0.0, -0.002}) {
    q[nose_slide] = nose_q;
    const auto poses = m.link_poses(q);
    for (const auto& [name, x] : {std::pair{"support_left", -0.04}, {"support_right", 0.04}}) {
      const WeldedMesh support = world_mesh(m, poses, name);
      const auto [lo, hi] = bounds(support);
      EXPECT_NEAR(hi.z(), 0.0, 1e-12) << name;    // top line at z = 0
      EXPECT_NEAR(lo.z(), -0.01, 1e-12) << name;  // radius 5 mm
      EXPECT_NEAR(0.5 * (lo.x() + hi.x()), x, 1e-12) << name;
      EXPECT_NEAR(hi.y() - lo.y(), 0.1, 1e-12) << name;  // axis along y
      EXPECT_NEAR(hi.x() - lo.x(), 0.01, 1e-12) << name;
      EXPECT_EQ(vertices_at_height(support, 0.0), 2) << name;  // one facet edge on top
      EXPECT_GE(support.triangles.size(), 4u * 32u) << name;   // >= 32 sides
    }
    const WeldedMesh nose = world_mesh(m, poses, "nose");
    const auto [lo, hi] = bounds(nose);
    EXPECT_NEAR(lo.z(), 0.0035 + nose_q, 1e-12);
    EXPECT_NEAR(hi.z(), 0.0135 + nose_q, 1e-12);
    EXPECT_NEAR(0.5 * (lo.x() + hi.x()), 0.0, 1e-12);
    EXPECT_NEAR(hi.y() - lo.y(), 0.1, 1e-12);
  }
}

}  // namespace
}  // namespace stemsim
