// Mesh topology and pseudo-normals (Bærentzen & Aanæs 2005) on closed and open meshes.
#include "geometry/triangle_mesh.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "geometry/mesh_primitives.hpp"

namespace stemsim {
namespace {

Vec3 corner_sign(const Vec3& v) {
  return Vec3(v.x() > 0 ? 1 : -1, v.y() > 0 ? 1 : -1, v.z() > 0 ? 1 : -1);
}

TEST(TriangleMesh, CubeTopologyIsClosedAndConsistent) {
  const TriangleMesh cube = make_box_mesh(Vec3::Constant(0.01));
  EXPECT_EQ(cube.vertex_count(), 8);
  EXPECT_EQ(cube.triangle_count(), 12);
  EXPECT_EQ(cube.edge_count(), 18);  // 12 cube edges + 6 face diagonals
  EXPECT_TRUE(cube.is_closed());
  EXPECT_EQ(cube.inconsistent_edge_count(), 0);
  for (int e = 0; e < cube.edge_count(); ++e) {
    EXPECT_EQ(cube.edge(e).face_count, 2);
    EXPECT_GE(cube.edge(e).faces[1], 0);
  }
  // Face normals point away from the centre.
  for (int t = 0; t < 12; ++t) {
    const Vec3 centroid =
        (cube.vertices()[cube.triangles()[t][0]] + cube.vertices()[cube.triangles()[t][1]] +
         cube.vertices()[cube.triangles()[t][2]]) /
        3.0;
    EXPECT_GT(cube.face_normal(t).dot(centroid), 0.0);
    EXPECT_NEAR(cube.face_normal(t).norm(), 1.0, 1e-15);
  }
  EXPECT_EQ(cube.local_aabb().lo, Vec3::Constant(-0.01));
  EXPECT_EQ(cube.local_aabb().hi, Vec3::Constant(0.01));
}

TEST(TriangleMesh, CubeCornerPseudoNormalsAreNormalisedOnesDirections) {
  // Corners are used by 3 or 6 triangles, unevenly per face: only angle weighting gives the
  // symmetric (±1,±1,±1)/sqrt(3).
  const TriangleMesh cube = make_box_mesh(Vec3::Constant(0.01));
  for (int v = 0; v < 8; ++v) {
    const Vec3 expected = corner_sign(cube.vertices()[v]) / std::sqrt(3.0);
    EXPECT_LT((cube.vertex_pseudo_normal(v) - expected).norm(), 1e-15) << v;
  }
}

TEST(TriangleMesh, CubeEdgePseudoNormalsBisectCubeEdgesAndFollowFacesOnDiagonals) {
  const TriangleMesh cube = make_box_mesh(Vec3::Constant(0.01));
  for (int e = 0; e < cube.edge_count(); ++e) {
    const Vec3& a = cube.vertices()[cube.edge(e).vertices[0]];
    const Vec3& b = cube.vertices()[cube.edge(e).vertices[1]];
    // Components where both ends agree give the outward direction of the edge.
    Vec3 expected = Vec3::Zero();
    for (int i = 0; i < 3; ++i) {
      if (a[i] == b[i]) expected[i] = a[i] > 0 ? 1 : -1;
    }
    expected.normalize();  // cube edge: (±1,±1,0)/sqrt 2; diagonal: the face normal
    EXPECT_LT((cube.edge_pseudo_normal(e) - expected).norm(), 1e-15) << e;
  }
}

TEST(TriangleMesh, OpenPlateHasBorderEdgesWithTheFaceNormal) {
  const TriangleMesh plate = make_plate_mesh(0.1, 0.1, 4, 4);
  EXPECT_FALSE(plate.is_closed());
  EXPECT_EQ(plate.border_edge_count(), 16);
  EXPECT_EQ(plate.inconsistent_edge_count(), 0);
  for (int e = 0; e < plate.edge_count(); ++e) {
    EXPECT_LT((plate.edge_pseudo_normal(e) - Vec3::UnitZ()).norm(), 1e-15);
  }
  for (int v = 0; v < plate.vertex_count(); ++v) {
    EXPECT_LT((plate.vertex_pseudo_normal(v) - Vec3::UnitZ()).norm(), 1e-15);
  }
}

TEST(TriangleMesh, CylinderIsClosedAndConsistent) {
  const TriangleMesh cylinder = make_cylinder_mesh(0.02, 0.05, 32);
  EXPECT_TRUE(cylinder.is_closed());
  EXPECT_EQ(cylinder.inconsistent_edge_count(), 0);
  EXPECT_EQ(cylinder.triangle_count(), 4 * 32);
}

TEST(TriangleMesh, FlippedTriangleIsCountedAsInconsistent) {
  std::vector<Vec3> v = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const TriangleMesh mesh(v, {{0, 1, 2}, {0, 3, 2}});  // second one wound clockwise
  EXPECT_EQ(mesh.inconsistent_edge_count(), 1);
}

TEST(TriangleMesh, NonManifoldEdgeIsCounted) {
  std::vector<Vec3> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  const TriangleMesh mesh(v, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
  EXPECT_EQ(mesh.non_manifold_edge_count(), 1);
  EXPECT_FALSE(mesh.is_closed());
}

TEST(TriangleMesh, BadIndicesAreRejected) {
  std::vector<Vec3> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_THROW(TriangleMesh(v, {{0, 1, 3}}), std::invalid_argument);
  EXPECT_THROW(TriangleMesh(v, {{0, -1, 2}}), std::invalid_argument);
  EXPECT_THROW(TriangleMesh(v, {{0, 1, 1}}), std::invalid_argument);
}

TEST(TriangleMesh, DegenerateTriangleIsSkippedByQueries) {
  // A zero-area sliver welded next to a real triangle does not change the answer.
  std::vector<Vec3> v = {{0, 0, 0}, {0.01, 0, 0}, {0, 0.01, 0}, {0.02, 0, 0}};
  const TriangleMesh mesh(v, {{0, 1, 2}, {0, 3, 1}});
  EXPECT_TRUE(mesh.is_degenerate(1));
  const MeshPointQuery q = mesh.closest_on_mesh(Vec3(0.015, 0.0, 0.001));
  EXPECT_EQ(q.triangle, 0);
  EXPECT_NEAR(q.signed_distance, std::hypot(0.005, 0.001), 1e-17);
}

}  // namespace
}  // namespace stemsim
