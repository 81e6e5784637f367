// Segment-segment closest points against dense sampling, thousands of stem-scale
// configurations: general, parallel, nearly parallel, collinear, crossing, degenerate.
#include "geometry/segment_segment.hpp"

#include <gtest/gtest.h>

#include <functional>

#include "brute_force.hpp"

namespace stemsim {
namespace {

constexpr double kTolerance = 1e-9;  // m

struct Segments {
  Vec3 p0, p1, q0, q1;
};

void expect_matches_brute_force(const Segments& c) {
  const SegmentSegmentClosest r = closest_segment_segment(c.p0, c.p1, c.q0, c.q1);
  const double brute = test::brute_segment_segment(c.p0, c.p1, c.q0, c.q1);
  ASSERT_NEAR(r.distance, brute, kTolerance)
      << "p0 " << c.p0.transpose() << " p1 " << c.p1.transpose() << " q0 " << c.q0.transpose()
      << " q1 " << c.q1.transpose();
  // The answer is a real pair of points at the reported parameters.
  EXPECT_GE(r.s, 0.0);
  EXPECT_LE(r.s, 1.0);
  EXPECT_GE(r.t, 0.0);
  EXPECT_LE(r.t, 1.0);
  EXPECT_LT((r.point_a - test::lerp(c.p0, c.p1, r.s)).norm(), 1e-15);
  EXPECT_LT((r.point_b - test::lerp(c.q0, c.q1, r.t)).norm(), 1e-15);
  EXPECT_NEAR(r.distance, (r.point_a - r.point_b).norm(), 1e-16);
}

void run(int count, unsigned seed, const std::function<Segments(test::RandomGeometry&)>& make) {
  test::RandomGeometry g(seed);
  for (int i = 0; i < count; ++i) {
    expect_matches_brute_force(make(g));
    if (::testing::Test::HasFatalFailure()) return;
  }
}

TEST(SegmentSegment, RandomConfigurations) {
  run(1500, 1, [](test::RandomGeometry& g) {
    const Vec3 p0 = g.point(0.02), q0 = g.point(0.02);
    return Segments{p0, p0 + g.length() * g.direction(), q0, q0 + g.length() * g.direction()};
  });
}

TEST(SegmentSegment, ParallelAndAntiparallel) {
  run(800, 2, [](test::RandomGeometry& g) {
    const Vec3 p0 = g.point(0.02), d = g.direction();
    const double side = g.uniform(0.0, 0.01);
    const Vec3 q0 = p0 + side * g.perpendicular(d) + g.uniform(-0.05, 0.05) * d;
    const double sign = g.uniform(0, 1) < 0.5 ? -1.0 : 1.0;
    return Segments{p0, p0 + g.length() * d, q0, q0 + sign * g.length() * d};
  });
}

TEST(SegmentSegment, NearlyParallel) {
  run(800, 3, [](test::RandomGeometry& g) {
    const Vec3 p0 = g.point(0.02), d = g.direction();
    const double angle = std::pow(10.0, g.uniform(-12.0, -5.0));  // rad
    const Vec3 dq = (d + angle * g.perpendicular(d)).normalized();
    const Vec3 q0 = p0 + g.uniform(0.0, 0.005) * g.perpendicular(d) + g.uniform(-0.03, 0.03) * d;
    return Segments{p0, p0 + g.length() * d, q0, q0 + g.length() * dq};
  });
}

TEST(SegmentSegment, CollinearOverlappingOrApart) {
  run(400, 4, [](test::RandomGeometry& g) {
    const Vec3 p0 = g.point(0.02), d = g.direction();
    const Vec3 q0 = p0 + g.uniform(-0.05, 0.05) * d;
    return Segments{p0, p0 + g.length() * d, q0, q0 - g.length() * d};
  });
}

TEST(SegmentSegment, CrossingSegmentsHaveZeroDistance) {
  test::RandomGeometry g(5);
  for (int i = 0; i < 800; ++i) {
    const Vec3 p0 = g.point(0.02), p1 = p0 + g.length() * g.direction();
    const double s = g.uniform(0, 1), t = g.uniform(0, 1), lq = g.length();
    const Vec3 x = test::lerp(p0, p1, s), u = g.direction();
    const Segments c{p0, p1, x - t * lq * u, x + (1 - t) * lq * u};
    expect_matches_brute_force(c);
    const SegmentSegmentClosest r = closest_segment_segment(c.p0, c.p1, c.q0, c.q1);
    EXPECT_LT(r.distance, 1e-13);  // the construction itself rounds at ~1e-18 m
    EXPECT_NEAR(r.s, s, 1e-9);
  }
}

TEST(SegmentSegment, DegenerateZeroLengthSegments) {
  run(400, 6, [](test::RandomGeometry& g) {  // point against segment
    const Vec3 p0 = g.point(0.02), q0 = g.point(0.02);
    return Segments{p0, p0, q0, q0 + g.length() * g.direction()};
  });
  run(400, 7, [](test::RandomGeometry& g) {  // segment against point
    const Vec3 p0 = g.point(0.02), q0 = g.point(0.02);
    return Segments{p0, p0 + g.length() * g.direction(), q0, q0};
  });
  const Vec3 a(0.001, 0.002, 0.003), b(0.004, 0.006, 0.003);  // two points
  const SegmentSegmentClosest r = closest_segment_segment(a, a, b, b);
  EXPECT_NEAR(r.distance, 0.005, 1e-17);
  const SegmentSegmentClosest same = closest_segment_segment(a, a, a, a);
  EXPECT_EQ(same.distance, 0.0);
}

TEST(SegmentSegment, AnalyticSkewLines) {
  // x axis segment and a segment along y at height h above x = 3 mm: distance h there.
  const double h = 0.002;
  const SegmentSegmentClosest r = closest_segment_segment(
      Vec3(0, 0, 0), Vec3(0.01, 0, 0), Vec3(0.003, -0.005, h), Vec3(0.003, 0.005, h));
  EXPECT_NEAR(r.distance, h, 1e-18);
  EXPECT_NEAR(r.s, 0.3, 1e-15);
  EXPECT_NEAR(r.t, 0.5, 1e-15);
}

}  // namespace
}  // namespace stemsim
