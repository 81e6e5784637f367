// Closest point on a triangle: feature classification on constructed cases, distances against
// dense sampling.
#include "geometry/point_triangle.hpp"

#include <gtest/gtest.h>

#include "brute_force.hpp"

namespace stemsim {
namespace {

// Right triangle a = 0, b = L x, c = L y in the plane z = 0 (L = 1 cm).
constexpr double L = 0.01;  // m
const Vec3 A(0, 0, 0), B(L, 0, 0), C(0, L, 0);

struct Case {
  Vec3 p;
  TriangleFeature feature;
  Vec3 closest;
};

TEST(PointTriangle, FeatureOfEveryVoronoiRegion) {
  const double z = 0.003;
  const Case cases[] = {
      {{0.2 * L, 0.3 * L, z}, TriangleFeature::Face, {0.2 * L, 0.3 * L, 0}},
      {{0.2 * L, 0.3 * L, -z}, TriangleFeature::Face, {0.2 * L, 0.3 * L, 0}},
      {{0.4 * L, -0.5 * L, z}, TriangleFeature::Edge0, {0.4 * L, 0, 0}},
      {{0.8 * L, 0.6 * L, z}, TriangleFeature::Edge1, {0.6 * L, 0.4 * L, 0}},
      {{-0.5 * L, 0.3 * L, -z}, TriangleFeature::Edge2, {0, 0.3 * L, 0}},
      {{-0.1 * L, -0.2 * L, z}, TriangleFeature::Vertex0, A},
      {{1.5 * L, -0.1 * L, z}, TriangleFeature::Vertex1, B},
      {{0.1 * L, 1.5 * L, z}, TriangleFeature::Vertex2, C},
      // Exactly above an edge or a vertex: the lower-dimensional feature.
      {{0.4 * L, 0.0, z}, TriangleFeature::Edge0, {0.4 * L, 0, 0}},
      {{0.0, 0.7 * L, z}, TriangleFeature::Edge2, {0, 0.7 * L, 0}},
      {{0.0, 0.0, z}, TriangleFeature::Vertex0, A},
      {{L, 0.0, -z}, TriangleFeature::Vertex1, B},
      // On the surface.
      {{0.25 * L, 0.25 * L, 0.0}, TriangleFeature::Face, {0.25 * L, 0.25 * L, 0}},
  };
  for (const Case& c : cases) {
    const PointTriangleClosest r = closest_point_triangle(c.p, A, B, C);
    EXPECT_EQ(r.feature, c.feature) << c.p.transpose();
    EXPECT_LT((r.point - c.closest).norm(), 1e-15) << c.p.transpose();
    EXPECT_NEAR(r.distance, (c.p - c.closest).norm(), 1e-15);
  }
}

TEST(PointTriangle, DegenerateTriangleUsesItsEdges) {
  // Collinear vertices: the "triangle" is the segment from A to 2L x; no Face feature.
  const Vec3 b(L, 0, 0), c(2 * L, 0, 0);
  const PointTriangleClosest mid = closest_point_triangle(Vec3(1.5 * L, 0.002, 0.0), A, b, c);
  EXPECT_NEAR(mid.distance, 0.002, 1e-15);
  EXPECT_TRUE(is_edge(mid.feature));
  const PointTriangleClosest end = closest_point_triangle(Vec3(3 * L, 0, 0), A, b, c);
  EXPECT_EQ(end.feature, TriangleFeature::Vertex2);
  EXPECT_NEAR(end.distance, L, 1e-15);
  // All three vertices equal.
  const PointTriangleClosest point = closest_point_triangle(Vec3(0, 0, L), A, A, A);
  EXPECT_TRUE(is_vertex(point.feature));
  EXPECT_NEAR(point.distance, L, 1e-15);
}

TEST(PointTriangle, RandomPointsMatchDenseSamplingAndFeatureIsConsistent) {
  test::RandomGeometry g(11);
  for (int i = 0; i < 300; ++i) {
    const Vec3 a = g.point(0.01), b = a + g.length() * g.direction(),
               c = a + g.length() * g.direction();
    const Vec3 p = g.point(0.03);
    const PointTriangleClosest r = closest_point_triangle(p, a, b, c);
    const double sampled = test::sampled_point_triangle(p, a, b, c);
    const double reference = test::reference_point_triangle(p, a, b, c);
    EXPECT_NEAR(r.distance, sampled, 1e-9);
    EXPECT_NEAR(reference, sampled, 1e-9);  // the reference used by segment_triangle_test
    EXPECT_NEAR(r.distance, (p - r.point).norm(), 1e-15);
    // The reported feature holds the point: vertex equal, edge on its segment, face inside.
    const std::array<Vec3, 3> v = {a, b, c};
    const int k = feature_index(r.feature);
    if (is_vertex(r.feature)) {
      EXPECT_LT((r.point - v[k]).norm(), 1e-15);
    } else if (is_edge(r.feature)) {
      EXPECT_LT(test::reference_point_segment(r.point, v[k], v[(k + 1) % 3]), 1e-15);
    } else {
      const Vec3 n = (b - a).cross(c - a).normalized();
      // In the face region the offset is along the normal.
      EXPECT_LT(((p - r.point) - (p - r.point).dot(n) * n).norm(), 1e-15);
    }
  }
}

}  // namespace
}  // namespace stemsim
