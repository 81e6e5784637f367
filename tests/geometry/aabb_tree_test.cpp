// The bounding-volume hierarchy returns exactly the boxes a brute-force overlap test returns.
#include "geometry/aabb_tree.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "brute_force.hpp"
#include "geometry/mesh_primitives.hpp"

namespace stemsim {
namespace {

std::vector<int> brute_overlapping(std::span<const Aabb> boxes, const Aabb& q) {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(boxes.size()); ++i) {
    if (boxes[i].overlaps(q)) out.push_back(i);
  }
  return out;
}

TEST(AabbTree, RandomBoxesMatchBruteForce) {
  test::RandomGeometry g(31);
  std::vector<Aabb> boxes;
  for (int i = 0; i < 1000; ++i) {
    Aabb b;
    const Vec3 c = g.point(0.1);
    b.grow(c);
    b.grow(c + g.length() * g.direction());
    boxes.push_back(b);
  }
  const AabbTree tree(boxes);
  EXPECT_EQ(tree.box_count(), 1000);
  for (int i = 0; i < 300; ++i) {
    Aabb q;
    const Vec3 c = g.point(0.12);
    q.grow(c);
    q.grow(c + g.length() * g.direction());
    std::vector<int> found;
    tree.query(q, found);
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, brute_overlapping(boxes, q));
  }
}

TEST(AabbTree, TouchingBoxesOverlapAndEmptyTreeFindsNothing) {
  Aabb a{Vec3(0, 0, 0), Vec3(1, 1, 1)}, b{Vec3(1, 0, 0), Vec3(2, 1, 1)};
  EXPECT_TRUE(a.overlaps(b));
  std::vector<int> found;
  AabbTree().query(a, found);
  EXPECT_TRUE(found.empty());
}

TEST(TriangleMeshOverlap, GridAndCylinderMatchBruteForceOverTriangleBoxes) {
  test::RandomGeometry g(32);
  for (const TriangleMesh& mesh :
       {make_plate_mesh(0.1, 0.08, 40, 30), make_cylinder_mesh(0.02, 0.05, 48)}) {
    for (int i = 0; i < 200; ++i) {
      const Vec3 c = g.point(0.1);
      const Vec3 half = Vec3::Constant(g.length());
      std::vector<int> expected;
      for (int t = 0; t < mesh.triangle_count(); ++t) {
        if (mesh.triangle_aabb(t).overlaps(Aabb{c - half, c + half})) expected.push_back(t);
      }
      EXPECT_EQ(mesh.triangles_overlapping(c - half, c + half), expected);
    }
  }
}

}  // namespace
}  // namespace stemsim
