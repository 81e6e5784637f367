// The de-duplicated mesh query (physics.md §2): one closest feature, signed by its
// pseudo-normal. Checked against analytic plate, box and cylinder distances, and for
// independence of the triangulation.
#include <gtest/gtest.h>

#include <numbers>

#include "brute_force.hpp"
#include "geometry/mesh_primitives.hpp"
#include "geometry/triangle_mesh.hpp"

namespace stemsim {
namespace {

constexpr double kPlate = 0.1;  // m, side of the square plate

// Distance to the square [0, L]^2 x {0}, signed by z (the plate's normal is +z).
double analytic_plate_distance(const Vec3& p) {
  const double dx = std::max({0.0, -p.x(), p.x() - kPlate});
  const double dy = std::max({0.0, -p.y(), p.y() - kPlate});
  const double d = std::sqrt(dx * dx + dy * dy + p.z() * p.z());
  return p.z() < 0.0 ? -d : d;
}

// The plate's closest-point set is a single point, so a 2-triangle and a 3200-triangle
// plate must agree; points exactly over the grid's edges and vertices are the hard cases.
TEST(MeshSignedDistance, PlateGivesSameAnswerAsTwoOrThousandsOfTriangles) {
  const TriangleMesh coarse = make_plate_mesh(kPlate, kPlate, 1, 1);
  const TriangleMesh fine = make_plate_mesh(kPlate, kPlate, 40, 40);
  ASSERT_EQ(fine.triangle_count(), 3200);
  test::RandomGeometry g(41);
  const double cell = kPlate / 40;
  int checked = 0;
  for (int i = 0; i < 4000; ++i) {
    Vec3 p(g.uniform(-0.02, 0.12), g.uniform(-0.02, 0.12), g.uniform(-0.01, 0.01));
    switch (i % 5) {  // snap onto grid lines, grid vertices and the coarse diagonal
      case 1:
        p.x() = cell * std::round(p.x() / cell);
        break;
      case 2:
        p.y() = cell * std::round(p.y() / cell);
        break;
      case 3:
        p.x() = cell * std::round(p.x() / cell);
        p.y() = cell * std::round(p.y() / cell);
        break;
      case 4:
        p.y() = p.x();
        break;
    }
    if (i % 50 == 0) p.z() = 0.0;  // on the plane
    const MeshPointQuery a = coarse.closest_on_mesh(p);
    // Fine plate: the production path (candidates from the box query, radius from the coarse
    // answer, which is geometrically the same), and every 20th point over all triangles.
    const Vec3 r = Vec3::Constant(std::abs(a.signed_distance) * 1.01 + 1e-9);
    const MeshPointQuery b =
        i % 20 == 0 ? fine.closest_on_mesh(p)
                    : fine.closest_on_mesh(p, fine.triangles_overlapping(p - r, p + r));
    ASSERT_NEAR(a.signed_distance, b.signed_distance, 1e-12) << p.transpose();
    ASSERT_LT((a.normal - b.normal).norm(), 1e-12) << p.transpose();
    EXPECT_NEAR(b.signed_distance, analytic_plate_distance(p), 1e-15) << p.transpose();
    EXPECT_NEAR(b.normal.norm(), 1.0, 1e-15);
    const bool over_plate = p.x() >= 0 && p.x() <= kPlate && p.y() >= 0 && p.y() <= kPlate;
    if (over_plate) {
      // Push-out direction is +z on both sides of the single-sided plate.
      EXPECT_LT((b.normal - Vec3::UnitZ()).norm(), 1e-12) << p.transpose();
      ++checked;
    }
  }
  EXPECT_GT(checked, 2000);
}

TEST(MeshSignedDistance, CandidatesFromTheBoxQueryGiveTheFullAnswer) {
  const TriangleMesh fine = make_plate_mesh(kPlate, kPlate, 40, 40);
  test::RandomGeometry g(42);
  for (int i = 0; i < 120; ++i) {
    const Vec3 p(g.uniform(-0.01, 0.11), g.uniform(-0.01, 0.11), g.uniform(-0.005, 0.005));
    const MeshPointQuery all = fine.closest_on_mesh(p);
    const Vec3 r = Vec3::Constant(std::abs(all.signed_distance) * 1.01 + 1e-9);
    const std::vector<int> candidates = fine.triangles_overlapping(p - r, p + r);
    EXPECT_LT(candidates.size(), 100u);  // of 3200
    const MeshPointQuery near = fine.closest_on_mesh(p, candidates);
    EXPECT_EQ(near.signed_distance, all.signed_distance);
    EXPECT_EQ(near.triangle, all.triangle);
  }
  const MeshPointQuery none = fine.closest_on_mesh(Vec3::Zero(), std::span<const int>());
  EXPECT_EQ(none.triangle, -1);
  EXPECT_TRUE(std::isinf(none.signed_distance));
}

// Analytic signed distance of a box with half extents h centred at the origin, and its
// gradient (outward push direction).
double box_distance(const Vec3& p, const Vec3& h, Vec3* gradient) {
  const Vec3 q = p.cwiseAbs() - h;
  const Vec3 sign = p.cwiseSign();
  const Vec3 outside = q.cwiseMax(0.0);
  if (outside.norm() > 0.0) {
    *gradient = sign.cwiseProduct(outside) / outside.norm();
    return outside.norm();
  }
  int axis = 0;
  const double inside = q.maxCoeff(&axis);
  *gradient = Vec3::Zero();
  (*gradient)[axis] = sign[axis];
  return inside;
}

TEST(MeshSignedDistance, BoxMatchesAnalyticDistanceInsideAndOutside) {
  const Vec3 h(0.02, 0.012, 0.007);
  const TriangleMesh box = make_box_mesh(h);
  test::RandomGeometry g(43);
  int inside = 0;
  for (int i = 0; i < 5000; ++i) {
    const Vec3 p(g.uniform(-0.03, 0.03), g.uniform(-0.02, 0.02), g.uniform(-0.015, 0.015));
    Vec3 gradient;
    const double expected = box_distance(p, h, &gradient);
    const MeshPointQuery q = box.closest_on_mesh(p);
    ASSERT_NEAR(q.signed_distance, expected, 1e-12) << p.transpose();
    if (expected < 0) ++inside;
    // Skip the normal check where two faces are (almost) equally close inside.
    Vec3 sorted = (p.cwiseAbs() - h);
    std::sort(sorted.data(), sorted.data() + 3);
    if (expected < 0 && sorted[2] - sorted[1] < 1e-9) continue;
    EXPECT_LT((q.normal - gradient).norm(), 1e-9) << p.transpose();
  }
  EXPECT_GT(inside, 300);
}

TEST(MeshSignedDistance, PointsOnTheSurfaceGetThePseudoNormal) {
  const double a = 0.01;
  const TriangleMesh cube = make_box_mesh(Vec3::Constant(a));
  const MeshPointQuery corner = cube.closest_on_mesh(Vec3(a, a, a));
  EXPECT_NEAR(corner.signed_distance, 0.0, 1e-17);
  EXPECT_LT((corner.normal - Vec3::Ones().normalized()).norm(), 1e-15);
  const MeshPointQuery edge = cube.closest_on_mesh(Vec3(a, 0.3 * a, -a));
  EXPECT_NEAR(edge.signed_distance, 0.0, 1e-17);
  EXPECT_LT((edge.normal - Vec3(1, 0, -1).normalized()).norm(), 1e-15);
  const MeshPointQuery face = cube.closest_on_mesh(Vec3(0.2 * a, -a, 0.5 * a));
  EXPECT_NEAR(face.signed_distance, 0.0, 1e-17);
  EXPECT_LT((face.normal - Vec3(0, -1, 0)).norm(), 1e-15);
}

TEST(MeshSignedDistance, CylinderWithinSagittaOfTheAnalyticCylinder) {
  const double radius = 0.01, half_length = 0.02;
  const int sides = 64;
  const TriangleMesh cylinder = make_cylinder_mesh(radius, half_length, sides);
  // The inscribed prism's surface is within the sagitta of the round one.
  const double sagitta = radius * (1.0 - std::cos(std::numbers::pi / sides));
  test::RandomGeometry g(44);
  int inside = 0;
  for (int i = 0; i < 1500; ++i) {
    const Vec3 p(g.uniform(-0.02, 0.02), g.uniform(-0.02, 0.02), g.uniform(-0.03, 0.03));
    const double dr = std::hypot(p.x(), p.y()) - radius, dz = std::abs(p.z()) - half_length;
    const double analytic =
        std::min(std::max(dr, dz), 0.0) + std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
    const MeshPointQuery q = cylinder.closest_on_mesh(p);
    EXPECT_NEAR(q.signed_distance, analytic, sagitta + 1e-12) << p.transpose();
    if (std::abs(analytic) > sagitta) {
      EXPECT_EQ(q.signed_distance < 0, analytic < 0);
    }
    if (analytic < -sagitta) ++inside;
  }
  EXPECT_GT(inside, 150);
  // Exact: on the ray through the middle of a side face, the prism's apothem is R cos(pi/N).
  const double phi = std::numbers::pi / sides, r = 0.006;
  const MeshPointQuery mid =
      cylinder.closest_on_mesh(Vec3(r * std::cos(phi), r * std::sin(phi), 0.0));
  EXPECT_NEAR(mid.signed_distance, r - radius * std::cos(phi), 1e-15);
  EXPECT_LT((mid.normal - Vec3(std::cos(phi), std::sin(phi), 0.0)).norm(), 1e-14);
}

}  // namespace
}  // namespace stemsim
