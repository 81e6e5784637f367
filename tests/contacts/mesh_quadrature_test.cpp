// physics.md §2: the line integration of a segment against a machine mesh is exact on a flat
// plate, both where the whole segment lies over one triangle (two distance queries, the plane
// interpolated) and where it crosses many triangles (a query per station end and midpoint),
// also for a plate moved and turned in the world.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry/mesh_primitives.hpp"
#include "contact_stage/axis_quadrature.hpp"
#include "one_segment_model.hpp"

namespace stemsim {
namespace {

constexpr double kRadius = test::kSegmentRadius;          // m
constexpr double kHalfLength = test::kSegmentHalfLength;  // m
constexpr double kPlate = 0.1;           // m, side of the plate mesh
using test::one_segment_model;

struct Case {
  const char* name;
  int cells;           // plate grid: cells x cells squares
  Vec3 centre_local;   // m, segment centre in the plate frame (plate spans [0, kPlate]^2)
  double yaw;          // rad, in the plate plane
  double rise;         // m, height of the far end over the near end
};

TEST(MeshQuadrature, ExactOnAFlatPlateOverOneTriangleAndAcrossMany) {
  const Model m = one_segment_model();
  // The plate turned and moved in the world.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() = Vec3(0.3, -0.2, 0.05);
  const double centre_height = kRadius - 2e-4;  // m
  const Case cases[] = {
      {"inside one of 2 triangles", 1, Vec3(0.07, 0.02, centre_height), 0.3, 1e-4},
      {"across a 40 x 40 grid", 40, Vec3(0.0512, 0.0487, centre_height), 0.7, 1e-4},
      {"across the 2-triangle diagonal", 1, Vec3(0.05, 0.05, centre_height), 2.0, -3e-4},
      {"partly lifted off, 40 x 40", 40, Vec3(0.031, 0.062, centre_height), 1.1, 6e-4},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const TriangleMesh mesh = make_plate_mesh(kPlate, kPlate, c.cells, c.cells);
    const double along = 2.0 * kHalfLength;
    const Vec3 dir_local =
        Vec3(std::cos(c.yaw) * std::sqrt(along * along - c.rise * c.rise) / along,
             std::sin(c.yaw) * std::sqrt(along * along - c.rise * c.rise) / along, c.rise / along);
    const Vec3 start_local = c.centre_local - kHalfLength * dir_local;
    SegmentAxis axis{pose * start_local, pose.linear() * dir_local, along};
    std::vector<int> all(mesh.triangle_count());
    for (int t = 0; t < mesh.triangle_count(); ++t) all[t] = t;
    AxisQuadrature q;
    mesh_quadrature(m, axis, 0, mesh, pose, all, q);
    ASSERT_GT(q.count, 0);

    // Overlap d(s) = R - z(s), z linear from z0 at s = 0: the integral of d over d > 0.
    const double z0 = start_local.z(), slope = dir_local.z();  // m, m/m
    double s_end = along;
    if (slope > 0.0) s_end = std::min(along, (kRadius - z0) / slope);
    const double d0 = kRadius - z0, d1 = kRadius - (z0 + slope * s_end);
    const double integral = 0.5 * (d0 + d1) * s_end;  // m^2, d linear on [0, s_end]
    double sum = 0.0;
    const Vec3 plate_normal = pose.linear() * Vec3::UnitZ();
    for (int i = 0; i < q.count; ++i) {
      const AxisPoint& p = q.points[i];
      sum += p.weight * p.overlap;
      EXPECT_NEAR((p.normal - plate_normal).norm(), 0.0, 1e-12);
      const Vec3 b_local = pose.inverse() * p.point_b;
      EXPECT_NEAR(b_local.z(), 0.0, 1e-15);  // on the plate
      const Vec3 a_local = pose.inverse() * p.point_a;
      EXPECT_NEAR(p.overlap, kRadius - a_local.z(), 1e-15);
      EXPECT_NEAR((b_local - a_local).head<2>().norm(), 0.0, 1e-15);  // straight below
    }
    EXPECT_NEAR(sum, integral, 1e-12 * integral);
    EXPECT_NEAR(q.deepest, std::max(d0, d1), 1e-15);
  }
}


// The fast path must not take an axis that leaves the flat region: a straw lying flat across
// the plate's border, its outer half over nothing. Past the border the distance is to the
// border edge, sqrt(h^2 + x^2); the reference integrates R - distance numerically here.
TEST(MeshQuadrature, AxisOverThePlatesBorderSeesOnlyThePlateAndItsEdge) {
  const Model m = one_segment_model();
  const TriangleMesh mesh = make_plate_mesh(kPlate, kPlate, 40, 40);
  const double height = kRadius - 2e-4;  // m, axis over the plate plane
  const double along = 2.0 * kHalfLength;
  for (const double yaw : {0.0, 0.3}) {
    SCOPED_TRACE(yaw);
    const Vec3 dir(std::cos(yaw), std::sin(yaw), 0.0);
    // Centre 0.7 mm inside the border x = kPlate: most of the axis is past it.
    const Vec3 centre(kPlate - 0.7e-3, 0.05, height);
    const Vec3 start = centre - kHalfLength * dir;
    std::vector<int> all(mesh.triangle_count());
    for (int t = 0; t < mesh.triangle_count(); ++t) all[t] = t;
    AxisQuadrature q;
    mesh_quadrature(m, SegmentAxis{start, dir, along}, 0, mesh, Eigen::Isometry3d::Identity(), all, q);
    double sum = 0.0;
    for (int i = 0; i < q.count; ++i) sum += q.points[i].weight * q.points[i].overlap;
    constexpr int kSteps = 200000;
    double reference = 0.0;  // m^2, midpoint rule
    for (int i = 0; i < kSteps; ++i) {
      const Vec3 p = start + (i + 0.5) * along / kSteps * dir;
      const double past = std::max(0.0, p.x() - kPlate);  // m beyond the border (y stays inside)
      reference += std::max(0.0, kRadius - std::hypot(p.z(), past)) * along / kSteps;
    }
    // The whole axis over the plane would give 2e-4 * along = 1e-6 m^2, a third above the
    // reference (7.5e-7 m^2, measured with the border check removed): a
    // fast path taken here fails by far more than the quadrature error at the edge's kink.
    EXPECT_NEAR(sum, reference, 2e-3 * reference);
  }
}


// Two rollers under one segment (a ribbed part): each contact interval is its own run (the
// history between them is not interpolated across the gap), and the overlap integral over
// both equals the one computed here from the exact distance to the two faceted cylinders.
TEST(MeshQuadrature, TwoRollersUnderOneSegmentGiveTwoRuns) {
  Model m = one_segment_model();
  m.stations_per_segment = 12;
  constexpr double kRoller = 1.0e-3;  // m, roller radius
  constexpr int kSides = 1024;
  constexpr double kCentreX = 1.5e-3;  // m, rollers at x = +-1.5 mm, axes along y
  const TriangleMesh one = make_cylinder_mesh(kRoller, 0.01, kSides);
  // Turn the cylinders' z axes to y and place them at x = -1.5 mm and +1.5 mm.
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  for (const double x : {-kCentreX, kCentreX}) {
    const int base = static_cast<int>(vertices.size());
    for (const Vec3& v : one.vertices()) vertices.push_back(Vec3(v.x() + x, v.z(), -v.y()));
    for (const auto& t : one.triangles()) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  const TriangleMesh rollers(vertices, triangles);
  const double height = kRoller + kRadius - 1.0e-4;  // m, axis over the roller axes: 0.1 mm overlap
  const double along = 2.0 * kHalfLength;
  const Vec3 start(-kHalfLength, 0.0, height);
  std::vector<int> all(rollers.triangle_count());
  for (int t = 0; t < rollers.triangle_count(); ++t) all[t] = t;
  AxisQuadrature q;
  mesh_quadrature(m, SegmentAxis{start, Vec3::UnitX(), along}, 0, rollers,
                  Eigen::Isometry3d::Identity(), all, q);
  ASSERT_EQ(q.run_count, 2);
  EXPECT_LT(q.runs[0].hi, q.runs[1].lo);  // disjoint, a gap between them
  EXPECT_LT(q.runs[0].hi, kHalfLength);
  EXPECT_GT(q.runs[1].lo, kHalfLength);
  for (int i = 0; i < q.count; ++i) {
    const AxisRun& r = q.runs[q.points[i].run];
    EXPECT_GE(q.points[i].s, r.lo);
    EXPECT_LE(q.points[i].s, r.hi);
  }
  double sum = 0.0;
  for (int i = 0; i < q.count; ++i) sum += q.points[i].weight * q.points[i].overlap;
  // Reference: distance from the axis point to the nearer roller's faceted section (the
  // inscribed polygon: its face at the point's angle is kRoller cos(pi / kSides) from the axis).
  constexpr int kSteps = 200000;
  double reference = 0.0;
  for (int i = 0; i < kSteps; ++i) {
    const double x = -kHalfLength + (i + 0.5) * along / kSteps;
    const double cx = x < 0.0 ? -kCentreX : kCentreX;
    const double dx = x - cx, dz = height;
    const double angle = std::atan2(dz, dx);
    const double facet = 2.0 * std::numbers::pi / kSides;
    const double local = angle - facet * (std::floor(angle / facet) + 0.5);  // from the facet's centre
    const double apothem = kRoller * std::cos(0.5 * facet);
    const double distance = std::hypot(dx, dz) * std::cos(local) - apothem;  // to the facet plane
    reference += std::max(0.0, kRadius - distance) * along / kSteps;
  }
  EXPECT_NEAR(sum, reference, 1e-3 * reference);
}

}  // namespace
}  // namespace stemsim

namespace stemsim {
namespace {

// The quadrature's storage is reused from contact to contact (one per thread in the contact
// stage). A segment standing on its end makes an end-contact point (end_stiffness > 0); a
// segment lying flat afterwards, evaluated into the same storage, must get ordinary points
// only: before the fix, a point at the index the end point had used kept its end_stiffness
// and became a point force of k_end (in a pushed charge: +0.24 J in one step, balance 0.75).
TEST(MeshQuadrature, AReusedQuadratureCarriesNoEndPointIntoTheNextContact) {
  const Model m = one_segment_model();
  const TriangleMesh mesh = make_plate_mesh(kPlate, kPlate, 4, 4);
  std::vector<int> all(mesh.triangle_count());
  for (int t = 0; t < mesh.triangle_count(); ++t) all[t] = t;
  const Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const double along = 2.0 * kHalfLength;
  AxisQuadrature q;
  // Tilted 20 deg off vertical, its lower end 0.1 mm into the plate: an end contact.
  const Vec3 up(std::sin(0.35), 0.0, std::cos(0.35));
  const Vec3 foot(0.05, 0.05, kRadius - 1e-4);
  mesh_quadrature(m, SegmentAxis{foot, up, along}, 0, mesh, pose, all, q);
  int end_points = 0;
  for (int i = 0; i < q.count; ++i) end_points += q.points[i].end_stiffness > 0.0;
  ASSERT_EQ(end_points, 1);
  ASSERT_EQ(q.run_count, 1);
  ASSERT_LT(q.runs[0].share, 1.0);  // the run reaching that end gives it part of the deformation
  const int first_count = q.count;
  // Then lying flat 0.2 mm deep over the plate: more points, none of them an end point.
  mesh_quadrature(m, SegmentAxis{Vec3(0.04, 0.05, kRadius - 2e-4), Vec3::UnitX(), along}, 0,
                  mesh, pose, all, q);
  ASSERT_GE(q.count, first_count);
  for (int i = 0; i < q.count; ++i) {
    EXPECT_EQ(q.points[i].end_stiffness, 0.0) << "point " << i;
    EXPECT_EQ(q.points[i].history_share, 1.0) << "point " << i;
    EXPECT_EQ(q.points[i].rigid_partner, 0.0) << "point " << i;
  }
  // And its run writes its whole deformation into the history (a share left from the tilted
  // contact scaled every later flat contact's history on that thread: less plastic history,
  // and results that depended on which thread had evaluated what before).
  ASSERT_EQ(q.run_count, 1);
  EXPECT_EQ(q.runs[0].share, 1.0);
  EXPECT_EQ(q.runs[0].lo, 0.0);
  EXPECT_EQ(q.runs[0].hi, along);
}

}  // namespace
}  // namespace stemsim
