// Mesh loading and primitives: vertex welding, scale, closed outward-wound surfaces.
#include "machine/welded_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "core/input_error.hpp"
#include "test_support.hpp"

namespace stemsim {
namespace {

/// Closed and consistently wound: every directed edge occurs once and its reverse once.
bool closed_and_consistent(const WeldedMesh& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) ++directed[{t[e], t[(e + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    if (count != 1) return false;
    const auto reverse = directed.find({edge.second, edge.first});
    if (reverse == directed.end() || reverse->second != 1) return false;
  }
  return !directed.empty();
}

TEST(LoadMesh, AsciiStlCubeWeldsToEightVerticesAndTwelveTriangles) {
  test::TempDir dir("cube");
  test::write_ascii_stl_box(dir / "cube.stl", Vec3(0, 0, 0), Vec3(1, 1, 1));
  const WeldedMesh cube = load_mesh(dir / "cube.stl");
  EXPECT_EQ(cube.vertices.size(), 8u);
  EXPECT_EQ(cube.triangles.size(), 12u);
  EXPECT_TRUE(closed_and_consistent(cube));
  EXPECT_NEAR(signed_volume(cube), 1.0, 1e-12);  // outward winding: positive volume
}

TEST(LoadMesh, ScaleMultipliesEachAxis) {
  test::TempDir dir("scale");
  test::write_ascii_stl_box(dir / "box.stl", Vec3(-1, -2, 0), Vec3(1, 2, 3));
  const WeldedMesh box = load_mesh(dir / "box.stl", Vec3(0.001, 0.01, 0.1));
  const auto [lo, hi] = bounds(box);
  EXPECT_NEAR(lo.x(), -0.001, 1e-15);
  EXPECT_NEAR(hi.y(), 0.02, 1e-15);
  EXPECT_NEAR(hi.z(), 0.3, 1e-15);
  EXPECT_NEAR(signed_volume(box), (0.002 * 0.04 * 0.3), 1e-15);
}

TEST(LoadMesh, ShippedBinaryPlateStlSharesGridVertices) {
  // 20 x 20 grid on top and bottom, 20 x 1 on the sides: 2 * 21^2 distinct points, all side
  // vertices lie on the top or bottom rim.
  const WeldedMesh plate = load_mesh(test::source_dir() / "meshes/plate.stl");
  EXPECT_EQ(plate.vertices.size(), 2u * 21u * 21u);
  EXPECT_EQ(plate.triangles.size(), 2u * 800u + 4u * 40u);
  EXPECT_TRUE(closed_and_consistent(plate));
  EXPECT_NEAR(signed_volume(plate), 100.0 * 100.0 * 5.0, 1e-6);  // mm^3
}

TEST(LoadMesh, MissingFileIsAnInputErrorNamingTheFile) {
  const std::filesystem::path missing = "/nonexistent/folder/part.stl";
  try {
    load_mesh(missing);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), missing.string());
    EXPECT_EQ(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find("expected a readable mesh file"), std::string::npos)
        << e.what();
  }
}

TEST(LoadMesh, EmptyFileIsAnInputError) {
  test::TempDir dir("empty");
  test::write_text(dir / "empty.stl", "");
  EXPECT_THROW(load_mesh(dir / "empty.stl"), InputError);
}

TEST(WeldVertices, MergesWithinToleranceAndDropsCollapsedTriangles) {
  WeldedMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1e-10, 0, 0}, {1, 1e-10, 0}, {1, 1, 0}};
  mesh.triangles = {{0, 1, 2}, {3, 4, 5}, {0, 3, 2}};  // the last collapses onto an edge
  weld_vertices(mesh, 1e-9);
  EXPECT_EQ(mesh.vertices.size(), 4u);
  ASSERT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(mesh.triangles[1][0], mesh.triangles[0][0]);  // vertex 3 became vertex 0
  EXPECT_EQ(mesh.triangles[1][1], mesh.triangles[0][1]);  // vertex 4 became vertex 1
}

TEST(Primitives, BoxIsCentredClosedAndOutward) {
  const WeldedMesh box = make_box(Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(box.vertices.size(), 8u);
  EXPECT_EQ(box.triangles.size(), 12u);
  EXPECT_TRUE(closed_and_consistent(box));
  EXPECT_NEAR(signed_volume(box), 0.1 * 0.2 * 0.3, 1e-15);
  const auto [lo, hi] = bounds(box);
  EXPECT_TRUE(lo.isApprox(Vec3(-0.05, -0.1, -0.15)));
  EXPECT_TRUE(hi.isApprox(Vec3(0.05, 0.1, 0.15)));
}

TEST(Primitives, CylinderAlongZHasPolygonVolumeAndExactExtremes) {
  const double r = 0.005, length = 0.1;
  for (int sides : {3, 8, 48}) {
    const WeldedMesh c = make_cylinder(r, length, sides);
    EXPECT_TRUE(closed_and_consistent(c)) << sides;
    // Regular polygon area (n/2) r^2 sin(2 pi / n) times the length.
    const double area = 0.5 * sides * r * r * std::sin(2.0 * std::numbers::pi / sides);
    EXPECT_NEAR(signed_volume(c), area * length, 1e-15) << sides;
    const auto [lo, hi] = bounds(c);
    EXPECT_NEAR(lo.z(), -length / 2, 1e-15);
    EXPECT_NEAR(hi.z(), length / 2, 1e-15);
    EXPECT_NEAR(hi.x(), r, 1e-15);
  }
  const auto [lo, hi] = bounds(make_cylinder(r, length, 48));
  EXPECT_NEAR(lo.y(), -r, 1e-15);  // 48 divisible by 4: a rim vertex at -90 degrees
  EXPECT_NEAR(hi.y(), r, 1e-15);
}

TEST(Primitives, SphereVerticesOnTheSphereAndVolumeConverges) {
  const double r = 0.01;
  double previous_error = 1.0;
  for (int level = 0; level <= 3; ++level) {
    const WeldedMesh s = make_sphere(r, level);
    EXPECT_EQ(s.triangles.size(), 20u << (2 * level));
    EXPECT_TRUE(closed_and_consistent(s));
    for (const Vec3& v : s.vertices) EXPECT_NEAR(v.norm(), r, 1e-15);
    const double error = 1.0 - signed_volume(s) / (4.0 / 3.0 * std::numbers::pi * r * r * r);
    EXPECT_GT(error, 0.0);  // inscribed polyhedron
    EXPECT_LT(error, previous_error);
    previous_error = error;
  }
  EXPECT_LT(previous_error, 0.01);
}

TEST(MeshHelpers, TransformedAndAppendedKeepVolume) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).matrix();
  T.translation() = Vec3(0.3, -0.2, 0.1);
  WeldedMesh both = make_box(Vec3(1, 2, 3));
  append_mesh(both, transformed(make_box(Vec3(1, 1, 1)), T));
  EXPECT_EQ(both.vertices.size(), 16u);
  EXPECT_NEAR(signed_volume(both), 6.0 + 1.0, 1e-12);
}

}  // namespace
}  // namespace stemsim
