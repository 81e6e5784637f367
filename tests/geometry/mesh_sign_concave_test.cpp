// The pseudo-normal sign (Bærentzen & Aanæs 2005) on meshes where a face-normal sign fails:
// a sharp wedge (outside points beyond its apex edge see one face from behind) and an L-shaped
// prism (reflex edge). Reference: point-in-polygon inside test, unsigned distance as the
// minimum over all triangles of an independent point-triangle distance.
#include <gtest/gtest.h>

#include <limits>
#include <numbers>
#include <vector>

#include "brute_force.hpp"
#include "geometry/triangle_mesh.hpp"

namespace stemsim {
namespace {

struct Prism {
  std::vector<Eigen::Vector2d> polygon;  // m, counter-clockwise
  std::vector<std::array<int, 3>> cap;   // counter-clockwise triangulation of the polygon
  double height;                         // m, z in [0, height]
};

TriangleMesh extrude(const Prism& p) {
  const int n = static_cast<int>(p.polygon.size());
  std::vector<Vec3> v;
  for (const auto& q : p.polygon) v.emplace_back(q.x(), q.y(), 0.0);       // 0..n-1 bottom
  for (const auto& q : p.polygon) v.emplace_back(q.x(), q.y(), p.height);  // n..2n-1 top
  std::vector<std::array<int, 3>> t;
  for (const auto& c : p.cap) {
    t.push_back({c[0] + n, c[1] + n, c[2] + n});  // top, +z
    t.push_back({c[0], c[2], c[1]});              // bottom, -z
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    t.push_back({i, j, j + n});
    t.push_back({i, j + n, i + n});
  }
  return TriangleMesh(std::move(v), std::move(t));
}

bool inside_polygon(const std::vector<Eigen::Vector2d>& poly, double x, double y) {
  bool inside = false;  // crossing number
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    if ((poly[i].y() > y) != (poly[j].y() > y) &&
        x < (poly[j].x() - poly[i].x()) * (y - poly[i].y()) / (poly[j].y() - poly[i].y()) +
                poly[i].x()) {
      inside = !inside;
    }
  }
  return inside;
}

void check_signs(const Prism& prism, const Vec3& focus, double spread, unsigned seed) {
  const TriangleMesh mesh = extrude(prism);
  ASSERT_TRUE(mesh.is_closed());
  ASSERT_EQ(mesh.inconsistent_edge_count(), 0);
  test::RandomGeometry g(seed);
  int outside = 0, inside = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 p = focus + Vec3(g.uniform(-spread, spread), g.uniform(-spread, spread),
                                g.uniform(-spread, spread));
    double unsigned_distance = std::numeric_limits<double>::infinity();
    for (const auto& t : mesh.triangles()) {
      unsigned_distance =
          std::min(unsigned_distance,
                   test::reference_point_triangle(p, mesh.vertices()[t[0]], mesh.vertices()[t[1]],
                                                  mesh.vertices()[t[2]]));
    }
    if (unsigned_distance < 1e-9) continue;  // on the boundary: either sign is right
    const bool is_inside =
        inside_polygon(prism.polygon, p.x(), p.y()) && p.z() > 0.0 && p.z() < prism.height;
    const MeshPointQuery q = mesh.closest_on_mesh(p);
    EXPECT_NEAR(std::abs(q.signed_distance), unsigned_distance, 1e-15) << p.transpose();
    EXPECT_EQ(q.signed_distance < 0.0, is_inside) << p.transpose();
    // The push-out normal moves the point towards the outside: a small step along it
    // increases the signed distance.
    const Vec3 stepped = p + 1e-7 * q.normal;
    EXPECT_GT(mesh.closest_on_mesh(stepped).signed_distance, q.signed_distance) << p.transpose();
    (is_inside ? inside : outside)++;
  }
  EXPECT_GT(inside, 50);  // both sides are exercised
  EXPECT_GT(outside, 50);
}

TEST(MeshSignConcave, SharpWedgeApexEdge) {
  // Isosceles wedge with a 20 degree apex at (0.03, 0), base at x = 0.
  const double half_base = 0.03 * std::tan(10.0 * std::numbers::pi / 180.0);
  const Prism wedge{{{0.0, -half_base}, {0.03, 0.0}, {0.0, half_base}}, {{0, 1, 2}}, 0.01};
  check_signs(wedge, Vec3(0.03, 0.0, 0.005), 0.004, 51);  // around the apex edge
  check_signs(wedge, Vec3(0.03, 0.0, 0.01), 0.004, 52);   // around the apex vertex
}

TEST(MeshSignConcave, LShapedPrismReflexEdge) {
  const double a = 0.01;
  const Prism l_shape{{{0, 0}, {2 * a, 0}, {2 * a, a}, {a, a}, {a, 2 * a}, {0, 2 * a}},
                      {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}},
                      a};
  check_signs(l_shape, Vec3(a, a, 0.5 * a), 0.004, 53);  // around the reflex edge
  check_signs(l_shape, Vec3(a, a, a), 0.004, 54);        // around its end on the top cap
  check_signs(l_shape, Vec3(a, a, 0.5 * a), 0.015, 55);  // the whole part
}

}  // namespace
}  // namespace stemsim
