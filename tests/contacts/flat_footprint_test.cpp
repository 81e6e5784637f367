// The flat footprint a link contact keeps from one pair-list rebuild to the next
// (contact_stage/flat_region.hpp): over the inside of a gridded plate it is the plane, its
// clearance is the axis's distance to the plate's border (computed here from the plate's
// size), and the quadrature it gives while it holds, and the per-step one after it lapses,
// both equal the overlap integral computed here from the exact distance to the plate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "contact_stage/axis_quadrature.hpp"
#include "contact_stage/flat_region.hpp"
#include "geometry/mesh_primitives.hpp"
#include "one_segment_model.hpp"

namespace stemsim {
namespace {

constexpr double kRadius = test::kSegmentRadius;          // m
constexpr double kHalfLength = test::kSegmentHalfLength;  // m
constexpr double kPlate = 0.1;          // m, the plate spans [0, kPlate]^2 at z = 0
constexpr double kSkin = kRadius;       // m, the contact stage's Verlet skin (verlet_skin)

// A segment inside a stem: no end-contact points.
Model one_segment_model() { return test::one_segment_model(/*free_ends=*/0); }

std::vector<int> all_triangles(const TriangleMesh& mesh) {
  std::vector<int> all(mesh.triangle_count());
  for (int t = 0; t < mesh.triangle_count(); ++t) all[t] = t;
  return all;
}

/// The integral of R - (distance to the plate) over the axis where positive (m^2), midpoint
/// rule: the distance to the square [0, kPlate]^2 at z = 0 is sqrt(z^2 + dx^2 + dy^2) with
/// dx, dy how far the point lies past the square's sides.
double reference_integral(const Vec3& start, const Vec3& dir, double length) {
  constexpr int kSteps = 200000;
  double sum = 0.0;
  for (int i = 0; i < kSteps; ++i) {
    const Vec3 p = start + (i + 0.5) * length / kSteps * dir;
    const double dx = std::max({0.0, -p.x(), p.x() - kPlate});
    const double dy = std::max({0.0, -p.y(), p.y() - kPlate});
    sum += std::max(0.0, kRadius - std::sqrt(p.z() * p.z() + dx * dx + dy * dy)) * length / kSteps;
  }
  return sum;
}

double quadrature_integral(const AxisQuadrature& q) {
  double sum = 0.0;
  for (int i = 0; i < q.count; ++i) sum += q.points[i].weight * q.points[i].overlap;
  return sum;
}

TEST(FlatFootprint, OverTheInsideOfAGriddedPlateItIsThePlaneWithTheSkinAsClearance) {
  const TriangleMesh mesh = make_plate_mesh(kPlate, kPlate, 40, 40);
  const Vec3 dir(std::cos(0.3), std::sin(0.3), 0.0);
  const Vec3 centre(0.0512, 0.0487, kRadius - 2e-4);
  const FlatFootprint fp = flat_footprint(mesh, centre - kHalfLength * dir, centre + kHalfLength * dir,
                                          kRadius, kSkin, all_triangles(mesh));
  EXPECT_EQ(fp.kind, FlatFootprint::Kind::Plane);
  EXPECT_EQ(fp.clearance, kSkin);  // the border is 48 mm away: the skin caps it
}

TEST(FlatFootprint, NearTheBorderTheClearanceIsTheAxissDistanceToIt) {
  const TriangleMesh mesh = make_plate_mesh(kPlate, kPlate, 40, 40);
  const double height = kRadius - 2e-4;
  for (const double yaw : {1.5707963267948966, 1.2}) {
    SCOPED_TRACE(yaw);
    const Vec3 dir(std::cos(yaw), std::sin(yaw), 0.0);
    const Vec3 centre(kPlate - 1.1e-3, 0.05, height);
    const Vec3 e0 = centre - kHalfLength * dir, e1 = centre + kHalfLength * dir;
    const FlatFootprint fp = flat_footprint(mesh, e0, e1, kRadius, kSkin, all_triangles(mesh));
    ASSERT_EQ(fp.kind, FlatFootprint::Kind::Plane);
    // The nearest border is the side x = kPlate; the axis's end nearest to it sets the distance.
    const double expected = kPlate - std::max(e0.x(), e1.x());
    EXPECT_NEAR(fp.clearance, expected, 1e-12);
    const Vec3 move = 0.9 * expected * Vec3(1, 0, 0);
    EXPECT_TRUE(fp.holds(e0 + move, e1 + move));
    EXPECT_FALSE(fp.holds(e0 + 1.1 * expected * Vec3(1, 0, 0), e1));
  }
}

TEST(FlatFootprint, AnAxisOverTheBorderOrTwoPlanesIsLeftToThePerStepPath) {
  const TriangleMesh plate = make_plate_mesh(kPlate, kPlate, 40, 40);
  const Vec3 dir(1, 0, 0);
  const Vec3 over_border(kPlate - 0.7e-3, 0.05, kRadius - 2e-4);
  EXPECT_EQ(flat_footprint(plate, over_border - kHalfLength * dir, over_border + kHalfLength * dir,
                           kRadius, kSkin, all_triangles(plate))
                .kind,
            FlatFootprint::Kind::General);
  // A box's edge: its top and a side are both within reach of an axis along the edge.
  const TriangleMesh box = make_box_mesh(Vec3(0.01, 0.01, 0.01));
  const Vec3 along_edge(0.0, 0.0105, 0.0105);
  EXPECT_EQ(flat_footprint(box, along_edge - kHalfLength * dir, along_edge + kHalfLength * dir, kRadius,
                           kSkin, all_triangles(box))
                .kind,
            FlatFootprint::Kind::General);
  // A curved part: a straw lying across a faceted roller (R 5 mm, 256 facets, axis along z),
  // touching its side at x = 5 mm, along y.
  const TriangleMesh roller = make_cylinder_mesh(0.005, 0.02, 256);
  const Vec3 across(0.005 + kRadius - 1e-4, 0.0, 0.0), along_y(0, 1, 0);
  EXPECT_EQ(flat_footprint(roller, across - kHalfLength * along_y, across + kHalfLength * along_y, kRadius,
                           kSkin, all_triangles(roller))
                .kind,
            FlatFootprint::Kind::General);
}

// The axis starts 1.1 mm inside the border (clearance 1.1 mm less its tilt's reach, 0.43 mm)
// and moves out over it in 0.1 mm steps: while the footprint holds the plane path is taken,
// after it lapses the per-step path; the overlap integral is the exact one all along, and
// past the border it drops below the plane's (a footprint used past its clearance would keep
// the plane's).
TEST(FlatFootprint, QuadratureIsExactWhileItHoldsAndAfterItLapses) {
  const Model m = one_segment_model();
  const TriangleMesh mesh = make_plate_mesh(kPlate, kPlate, 40, 40);
  const std::vector<int> all = all_triangles(mesh);
  const double along = 2.0 * kHalfLength;
  // Tilted too: the far end 0.3 mm higher than the near one (the overlap falls along the axis).
  const Vec3 dir = Vec3(std::cos(1.3), std::sin(1.3), 0.3e-3 / along).normalized();
  const Vec3 centre(kPlate - 1.1e-3, 0.05, kRadius - 2e-4);
  const Vec3 start0 = centre - kHalfLength * dir;
  const FlatFootprint fp = flat_footprint(mesh, start0, start0 + along * dir, kRadius, kSkin, all);
  ASSERT_EQ(fp.kind, FlatFootprint::Kind::Plane);
  int held = 0, lapsed = 0;
  for (int i = 0; i <= 30; ++i) {
    SCOPED_TRACE(i);
    const Vec3 start = start0 + Vec3(0.1e-3 * i, 0.0, 0.0);
    AxisQuadrature q;
    mesh_quadrature(m, SegmentAxis{start, dir, along}, 0, mesh, Eigen::Isometry3d::Identity(), all, q, &fp);
    (fp.holds(start, start + along * dir) ? held : lapsed) += 1;
    const double reference = reference_integral(start, dir, along);
    // 2e-3: the quadrature's error at the edge's kink (MeshQuadrature.AxisOverThePlatesBorder...);
    // over the plane the quadrature is exact.
    EXPECT_NEAR(quadrature_integral(q), reference, 2e-3 * reference);
  }
  EXPECT_GE(held, 3);
  EXPECT_GE(lapsed, 3);
}

TEST(FlatFootprint, AnAxisBeyondReachIsClearUntilItComesDownPastTheClearance) {
  const Model m = one_segment_model();
  const TriangleMesh mesh = make_plate_mesh(kPlate, kPlate, 40, 40);
  const std::vector<int> all = all_triangles(mesh);
  const double along = 2.0 * kHalfLength;
  const Vec3 dir(1, 0, 0);
  const Vec3 start0(0.04, 0.05, kRadius + 1.2 * kSkin);
  const FlatFootprint fp = flat_footprint(mesh, start0, start0 + along * dir, kRadius, kSkin, all);
  ASSERT_EQ(fp.kind, FlatFootprint::Kind::Clear);
  for (const double drop : {0.0, 0.5 * kSkin, 0.99 * kSkin, 1.3 * kSkin}) {
    SCOPED_TRACE(drop);
    const Vec3 start = start0 - Vec3(0, 0, drop);
    AxisQuadrature q;
    mesh_quadrature(m, SegmentAxis{start, dir, along}, 0, mesh, Eigen::Isometry3d::Identity(), all, q, &fp);
    // Level and well inside the plate: the overlap R - z is constant along the axis.
    const double reference = std::max(0.0, kRadius - start.z()) * along;
    if (reference == 0.0) {
      EXPECT_EQ(q.count, 0);
    } else {
      EXPECT_FALSE(fp.holds(start, start + along * dir));
      EXPECT_NEAR(quadrature_integral(q), reference, 1e-12 * reference);
    }
  }
}

}  // namespace
}  // namespace stemsim
