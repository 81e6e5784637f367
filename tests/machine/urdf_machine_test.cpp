// URDF loading: mesh paths (relative, package://), scale, primitives, joints, error messages.
#include "machine/urdf_machine.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/input_error.hpp"
#include "test_support.hpp"

namespace stemsim {
namespace {

std::string robot(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"test\">\n" + body + "</robot>\n";
}

std::string mesh_link(const std::string& name, const std::string& filename,
                      const std::string& scale = "1 1 1") {
  return "  <link name=\"" + name + "\">\n    <collision>\n      <geometry>\n" +
         "        <mesh filename=\"" + filename + "\" scale=\"" + scale + "\"/>\n" +
         "      </geometry>\n    </collision>\n  </link>\n";
}

const std::string kSlide =
    "  <joint name=\"slide\" type=\"prismatic\">\n"
    "    <parent link=\"base\"/>\n    <child link=\"top\"/>\n"
    "    <origin xyz=\"0 0 1\"/>\n    <axis xyz=\"0 0 2\"/>\n"
    "    <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>\n  </joint>\n";

/// Runs `load` and returns the InputError it must throw.
template <class F>
InputError expect_input_error(F&& load) {
  try {
    load();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return InputError("", 0, "", "");
}

TEST(LoadUrdf, RelativeMeshPathsResolveFromTheUrdfFolderAndScaleApplies) {
  test::TempDir dir("relative");
  test::write_ascii_stl_box(dir / "meshes/unit.stl", Vec3(0, 0, 0), Vec3(1, 1, 1));
  test::write_text(dir / "robot/m.urdf",
                   robot(mesh_link("base", "../meshes/unit.stl", "0.001 0.002 0.003") +
                         mesh_link("top", "../meshes/unit.stl") + kSlide));
  const MachineDescription m = load_urdf(dir / "robot/m.urdf", {});
  ASSERT_EQ(m.links.size(), 2u);
  EXPECT_EQ(m.links[m.root_link].name, "base");
  const int base = m.find_link("base");
  ASSERT_GE(base, 0);
  const auto [lo, hi] = bounds(m.links[base].mesh_in_link_frame);
  EXPECT_NEAR(hi.x(), 0.001, 1e-15);
  EXPECT_NEAR(hi.y(), 0.002, 1e-15);
  EXPECT_NEAR(hi.z(), 0.003, 1e-15);
  EXPECT_EQ(m.links[base].mesh_in_link_frame.vertices.size(), 8u);
  EXPECT_EQ(m.file, std::filesystem::absolute(dir / "robot/m.urdf").lexically_normal().string());
}

TEST(LoadUrdf, PackageUrlsUseThePackageMapOrTheUrdfFoldersSibling) {
  test::TempDir dir("package");
  test::write_ascii_stl_box(dir / "elsewhere/parts/a.stl", Vec3(0, 0, 0), Vec3(2, 2, 2));
  test::write_ascii_stl_box(dir / "sibling/b.stl", Vec3(0, 0, 0), Vec3(3, 3, 3));
  test::write_text(dir / "robot/m.urdf",
                   robot(mesh_link("base", "package://mapped/parts/a.stl") +
                         mesh_link("top", "package://sibling/b.stl") + kSlide));
  const MachineDescription m =
      load_urdf(dir / "robot/m.urdf", {{"mapped", (dir / "elsewhere").string()}});
  EXPECT_NEAR(bounds(m.links[m.find_link("base")].mesh_in_link_frame)[1].x(), 2.0, 1e-12);
  EXPECT_NEAR(bounds(m.links[m.find_link("top")].mesh_in_link_frame)[1].x(), 3.0, 1e-12);
}

TEST(LoadUrdf, ResolveMeshPathForms) {
  const std::filesystem::path folder = "/data/machines/press";
  const std::map<std::string, std::string> packages{{"parts", "/opt/parts"}};
  EXPECT_EQ(resolve_mesh_path("a.stl", folder, packages), "/data/machines/press/a.stl");
  EXPECT_EQ(resolve_mesh_path("../../meshes/a.stl", folder, packages), "/data/meshes/a.stl");
  EXPECT_EQ(resolve_mesh_path("/abs/a.stl", folder, packages), "/abs/a.stl");
  EXPECT_EQ(resolve_mesh_path("file:///abs/a.stl", folder, packages), "/abs/a.stl");
  EXPECT_EQ(resolve_mesh_path("package://parts/x/a.stl", folder, packages), "/opt/parts/x/a.stl");
  EXPECT_EQ(resolve_mesh_path("package://other/a.stl", folder, packages),
            "/data/machines/other/a.stl");
}

TEST(LoadUrdf, PrimitivesOriginsVisualFallbackAndLinksWithoutGeometry) {
  test::TempDir dir("primitives");
  const std::string body =
      "  <link name=\"base\"/>\n"
      "  <link name=\"top\">\n"
      "    <collision><origin xyz=\"0 0 0.5\"/><geometry><box size=\"1 2 3\"/></geometry>"
      "</collision>\n"
      "    <collision><origin xyz=\"5 0 0\" rpy=\"1.5707963267948966 0 0\"/>"
      "<geometry><cylinder radius=\"0.25\" length=\"4\"/></geometry></collision>\n"
      "    <visual><geometry><sphere radius=\"9\"/></geometry></visual>\n"
      "  </link>\n"
      "  <link name=\"ball\">\n"
      "    <visual><geometry><sphere radius=\"0.5\"/></geometry></visual>\n"
      "  </link>\n"
      "  <joint name=\"spin\" type=\"continuous\"><parent link=\"top\"/><child link=\"ball\"/>"
      "<axis xyz=\"1 0 0\"/></joint>\n" +
      kSlide;
  test::write_text(dir / "m.urdf", robot(body));
  const MachineDescription m = load_urdf(dir / "m.urdf", {});
  ASSERT_EQ(m.links.size(), 3u);
  EXPECT_TRUE(m.links[m.find_link("base")].shapes.empty());
  const MachineLink& top = m.links[m.find_link("top")];
  ASSERT_EQ(top.shapes.size(), 2u);  // collision only; the visual sphere is ignored
  const auto [lo, hi] = bounds(top.mesh_in_link_frame);
  EXPECT_NEAR(lo.z(), -1.0, 1e-12);  // box centred at z = 0.5, 3 high
  EXPECT_NEAR(hi.z(), 2.0, 1e-12);
  EXPECT_NEAR(lo.y(), -2.0, 1e-12);  // cylinder turned along -y, 4 long
  EXPECT_NEAR(hi.x(), 5.25, 1e-12);
  const MachineLink& ball = m.links[m.find_link("ball")];
  ASSERT_EQ(ball.shapes.size(), 1u);  // visual fallback
  EXPECT_NEAR(bounds(ball.mesh_in_link_frame)[1].norm(), std::sqrt(3.0) * 0.5, 0.05);
  // Joints: parents before children; continuous = revolute without limits; axes unit.
  ASSERT_EQ(m.joints.size(), 2u);
  EXPECT_EQ(m.joints[0].name, "slide");
  EXPECT_EQ(m.joints[1].name, "spin");
  EXPECT_EQ(m.joints[1].type, JointType::Revolute);
  EXPECT_EQ(m.joints[1].upper, std::numeric_limits<double>::infinity());
  const MachineJoint& slide = m.joints[m.find_joint("slide")];
  EXPECT_EQ(slide.type, JointType::Prismatic);
  EXPECT_TRUE(slide.axis.isApprox(Vec3(0, 0, 1)));  // "0 0 2" normalised
  EXPECT_EQ(slide.lower, -1.0);
  EXPECT_EQ(slide.upper, 1.0);
  EXPECT_EQ(m.links[slide.parent_link].name, "base");
  EXPECT_EQ(m.links[slide.child_link].name, "top");
  EXPECT_EQ(m.find_joint("nope"), -1);
  EXPECT_EQ(m.find_link("nope"), -1);
}

TEST(LoadUrdfErrors, MalformedXmlNamesFileLineAndReason) {
  test::TempDir dir("malformed");
  const auto file = dir / "bad.urdf";
  test::write_text(file,
                   "<?xml version=\"1.0\"?>\n<robot name=\"x\">\n  <link name=\"a\">\n"
                   "  <link name=\"b\"/>\n</robot\n");
  const InputError e = expect_input_error([&] { load_urdf(file, {}); });
  EXPECT_EQ(e.file(), file.string());
  EXPECT_GT(e.line(), 0);
  const std::string what = e.what();
  EXPECT_EQ(what.rfind(file.string() + ":" + std::to_string(e.line()) + ": ", 0), 0u) << what;
  EXPECT_NE(what.find("expected well-formed XML, got "), std::string::npos) << what;
}

TEST(LoadUrdfErrors, MissingMeshNamesUrdfLinkElementAndPath) {
  test::TempDir dir("missing-mesh");
  const auto file = dir / "m.urdf";
  test::write_ascii_stl_box(dir / "ok.stl", Vec3(0, 0, 0), Vec3(1, 1, 1));
  test::write_text(
      file, robot(mesh_link("base", "ok.stl") + mesh_link("top", "meshes/nothere.stl") + kSlide));
  const InputError e = expect_input_error([&] { load_urdf(file, {}); });
  EXPECT_EQ(e.file(), file.string());
  EXPECT_EQ(e.key(), "link[top].collision.geometry.mesh");
  EXPECT_EQ(e.line(), 13);  // header 2 lines, base link 7 lines, <mesh> is line 4 of top
  const std::string what = e.what();
  EXPECT_NE(what.find("expected an existing mesh file"), std::string::npos) << what;
  EXPECT_NE(what.find((dir / "meshes/nothere.stl").string()), std::string::npos) << what;
}

TEST(LoadUrdfErrors, ZeroAxisNamesTheJointAxis) {
  test::TempDir dir("zero-axis");
  const auto file = dir / "m.urdf";
  std::string slide = kSlide;
  slide.replace(slide.find("0 0 2"), 5, "0 0 0");
  test::write_text(file, robot("  <link name=\"base\"/>\n  <link name=\"top\"/>\n" + slide));
  const InputError e = expect_input_error([&] { load_urdf(file, {}); });
  EXPECT_EQ(e.file(), file.string());
  EXPECT_EQ(e.key(), "joint[slide].axis");
  EXPECT_EQ(e.line(), 9);  // <axis> is line 5 of the joint, which starts on line 5
  EXPECT_NE(std::string(e.what()).find("expected a non-zero axis, got xyz=\"0 0 0\""),
            std::string::npos)
      << e.what();
}

TEST(LoadUrdfErrors, UrdfdomRejectionCarriesItsReasonAndElement) {
  test::TempDir dir("no-limit");
  const auto file = dir / "m.urdf";
  std::string slide = kSlide;
  slide.erase(slide.find("    <limit"), slide.find("  </joint>") - slide.find("    <limit"));
  test::write_text(file, robot("  <link name=\"base\"/>\n  <link name=\"top\"/>\n" + slide));
  const InputError e = expect_input_error([&] { load_urdf(file, {}); });
  EXPECT_EQ(e.file(), file.string());
  EXPECT_EQ(e.key(), "joint[slide]");
  EXPECT_EQ(e.line(), 5);
  const std::string what = e.what();
  EXPECT_NE(what.find("expected a valid URDF, got "), std::string::npos) << what;
  EXPECT_NE(what.find("limit"), std::string::npos) << what;
}

TEST(LoadUrdfErrors, MissingUrdfFile) {
  const InputError e = expect_input_error([] { load_urdf("/nonexistent/m.urdf", {}); });
  EXPECT_EQ(e.file(), "/nonexistent/m.urdf");
  EXPECT_NE(std::string(e.what()).find("a readable URDF file"), std::string::npos);
}

}  // namespace
}  // namespace stemsim
