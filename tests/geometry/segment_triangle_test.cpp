// Segment-triangle closest points against dense sampling along the segment (with an
// independent point-triangle distance), over thousands of stem-scale configurations.
#include "geometry/segment_triangle.hpp"

#include <gtest/gtest.h>

#include <functional>

#include "brute_force.hpp"

namespace stemsim {
namespace {

constexpr double kTolerance = 1e-9;  // m

struct Config {
  Vec3 p0, p1, a, b, c;
};

SegmentTriangleClosest expect_matches_brute_force(const Config& k) {
  const SegmentTriangleClosest r = closest_segment_triangle(k.p0, k.p1, k.a, k.b, k.c);
  const double brute = test::brute_segment_triangle(k.p0, k.p1, k.a, k.b, k.c);
  EXPECT_NEAR(r.distance, brute, kTolerance)
      << "p0 " << k.p0.transpose() << " p1 " << k.p1.transpose() << " a " << k.a.transpose()
      << " b " << k.b.transpose() << " c " << k.c.transpose();
  EXPECT_GE(r.s, 0.0);
  EXPECT_LE(r.s, 1.0);
  EXPECT_LT((r.point_segment - test::lerp(k.p0, k.p1, r.s)).norm(), 1e-15);
  // point_triangle is on the triangle, on the reported feature.
  EXPECT_LT(test::reference_point_triangle(r.point_triangle, k.a, k.b, k.c), 1e-15);
  const std::array<Vec3, 3> v = {k.a, k.b, k.c};
  const int f = feature_index(r.feature);
  if (is_vertex(r.feature)) {
    EXPECT_LT((r.point_triangle - v[f]).norm(), 1e-15);
  }
  if (is_edge(r.feature)) {
    EXPECT_LT(test::reference_point_segment(r.point_triangle, v[f], v[(f + 1) % 3]), 1e-15);
  }
  if (r.distance > 0.0) {
    EXPECT_NEAR(r.distance, (r.point_segment - r.point_triangle).norm(), 1e-16);
  } else {
    EXPECT_LT((r.point_segment - r.point_triangle).norm(), 1e-15);
  }
  return r;
}

Config random_triangle(test::RandomGeometry& g, const Vec3& p0, const Vec3& p1) {
  const Vec3 a = g.point(0.01);
  return {p0, p1, a, a + g.length() * g.direction(), a + g.length() * g.direction()};
}

void run(int count, unsigned seed, const std::function<Config(test::RandomGeometry&)>& make) {
  test::RandomGeometry g(seed);
  for (int i = 0; i < count; ++i) expect_matches_brute_force(make(g));
}

TEST(SegmentTriangle, RandomConfigurations) {
  run(2000, 21, [](test::RandomGeometry& g) {
    const Vec3 p0 = g.point(0.02);
    return random_triangle(g, p0, p0 + g.length() * g.direction());
  });
}

TEST(SegmentTriangle, CrossingSegmentHasZeroDistanceAtTheCrossing) {
  test::RandomGeometry g(22);
  for (int i = 0; i < 1000; ++i) {
    Config k = random_triangle(g, Vec3::Zero(), Vec3::Zero());
    double u = g.uniform(0, 1), v = g.uniform(0, 1);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const Vec3 x = k.a + u * (k.b - k.a) + v * (k.c - k.a);
    const double s = g.uniform(0, 1), len = g.length();
    const Vec3 n = (k.b - k.a).cross(k.c - k.a).normalized();
    const Vec3 d = (n + g.uniform(-1.0, 1.0) * g.perpendicular(n)).normalized();
    k.p0 = x - s * len * d;
    k.p1 = x + (1 - s) * len * d;
    const SegmentTriangleClosest r = expect_matches_brute_force(k);
    EXPECT_LT(r.distance, 1e-15);
    EXPECT_NEAR(r.s, s, 1e-9);
    EXPECT_EQ(r.feature, TriangleFeature::Face);
  }
}

TEST(SegmentTriangle, SegmentParallelToThePlane) {
  run(1000, 23, [](test::RandomGeometry& g) {
    Config k = random_triangle(g, Vec3::Zero(), Vec3::Zero());
    const Vec3 n = (k.b - k.a).cross(k.c - k.a).normalized();
    const double height = g.uniform(0, 1) < 0.2 ? 0.0 : g.uniform(-0.01, 0.01);  // in plane too
    const Vec3 start =
        k.a + (k.b - k.a) * g.uniform(-0.5, 1.5) + (k.c - k.a) * g.uniform(-0.5, 1.5);
    k.p0 = start + height * n;
    k.p1 = k.p0 + g.length() * g.perpendicular(n);
    return k;
  });
}

TEST(SegmentTriangle, DegenerateSegmentsAndTriangles) {
  run(500, 24, [](test::RandomGeometry& g) {  // zero-length segment
    const Vec3 p0 = g.point(0.02);
    return random_triangle(g, p0, p0);
  });
  run(300, 25, [](test::RandomGeometry& g) {  // collinear "triangle"
    const Vec3 p0 = g.point(0.02), a = g.point(0.01), d = g.direction();
    return Config{p0, p0 + g.length() * g.direction(), a, a + g.length() * d, a - g.length() * d};
  });
  run(300, 26, [](test::RandomGeometry& g) {  // segment touching the plane with an endpoint
    Config k = random_triangle(g, Vec3::Zero(), Vec3::Zero());
    const Vec3 n = (k.b - k.a).cross(k.c - k.a).normalized();
    k.p0 = k.a + (k.b - k.a) * g.uniform(-0.5, 1.0) + (k.c - k.a) * g.uniform(-0.5, 1.0);
    k.p1 = k.p0 + g.length() * (n + g.perpendicular(n) * g.uniform(-2, 2)).normalized();
    return k;
  });
}

TEST(SegmentTriangle, AnalyticCases) {
  const Vec3 a(0, 0, 0), b(0.01, 0, 0), c(0, 0.01, 0);
  // Tilted segment above the face: lower end is closest.
  const SegmentTriangleClosest above =
      closest_segment_triangle(Vec3(0.002, 0.002, 0.001), Vec3(0.003, 0.002, 0.004), a, b, c);
  EXPECT_NEAR(above.distance, 0.001, 1e-17);
  EXPECT_EQ(above.s, 0.0);
  EXPECT_EQ(above.feature, TriangleFeature::Face);
  // Segment passing beside the hypotenuse, parallel to z, outside: closest to Edge1.
  const SegmentTriangleClosest beside =
      closest_segment_triangle(Vec3(0.006, 0.006, -0.003), Vec3(0.006, 0.006, 0.001), a, b, c);
  EXPECT_NEAR(beside.distance, std::sqrt(2.0) * 0.001, 1e-17);
  EXPECT_EQ(beside.feature, TriangleFeature::Edge1);
  EXPECT_NEAR(beside.s, 0.75, 1e-15);
}

}  // namespace
}  // namespace stemsim
