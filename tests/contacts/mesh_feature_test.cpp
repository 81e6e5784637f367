// Issue 3 / physics.md §2: a stem resting across a triangle edge, along an edge, or over a
// vertex of a plate gets the same force as one resting on the inside of a face.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "plate_rig.hpp"

namespace stemsim::test {
namespace {

constexpr double kRadius = 0.5 * kStemDiameter;  // m
constexpr double kZ = kRadius - 1.0e-4;          // m, axis height: 0.1 mm overlap

// 2 x 2 grid on [-0.05, 0.05]^2: vertical edge x = 0, horizontal edge y = 0, a vertex at the
// origin where 6 triangles meet, diagonals y = x (lower left / upper right cells) and
// y = x -+ 0.05 (the other two).
struct Placement {
  const char* name;
  Vec3 centre;
  Vec3 direction;
};
const Placement kFace = {"inside one face", Vec3(0.035, -0.035, kZ), Vec3(1, 0, 0)};
const Placement kFeatures[] = {
    {"across the edge x = 0", Vec3(0.0, -0.035, kZ), Vec3(1, 0, 0)},
    {"across a diagonal edge", Vec3(-0.025, -0.025, kZ), Vec3(1, -1, 0).normalized()},
    {"along the edge x = 0", Vec3(0.0, -0.025, kZ), Vec3(0, 1, 0)},
    {"over the vertex, along an edge", Vec3(0.0, 0.0, kZ), Vec3(1, 0, 0)},
    {"over the vertex, along a diagonal", Vec3(0.0, 0.0, kZ), Vec3(1, 1, 0).normalized()},
    {"over the vertex, between edges", Vec3(0.0, 0.0, kZ), Vec3(1, 2, 0).normalized()},
    {"end on the vertex", Vec3(0.005, 0.0, kZ), Vec3(1, 0, 0)},
};

void expect_features_like_face(const std::string& law) {
  const double on_face = -plate_contact(law, 2, 2, kFace.centre, kFace.direction).on_plate.z();
  ASSERT_GT(on_face, 0.0);
  for (const Placement& p : kFeatures) {
    SCOPED_TRACE(p.name);
    const PlateContact c = plate_contact(law, 2, 2, p.centre, p.direction);
    std::cout << "  [" << p.name << "] F / F(face) - 1 = " << -c.on_plate.z() / on_face - 1.0
              << "\n";
    EXPECT_NEAR(-c.on_plate.z(), on_face, 1e-6 * on_face);
    EXPECT_NEAR(c.on_plate.head<2>().norm(), 0.0, 1e-6 * on_face);
  }
}

TEST(MeshFeatures, LinearLawEdgeAndVertexGiveTheFaceForce) {
  expect_features_like_face(kLinearLaw);
}

TEST(MeshFeatures, PlasticLawEdgeAndVertexGiveTheFaceForce) {
  expect_features_like_face(kPlasticLaw);
}

}  // namespace
}  // namespace stemsim::test
