#include "geometry/segment_triangle.hpp"

#include <array>

#include "geometry/point_triangle.hpp"
#include "geometry/segment_segment.hpp"

namespace stemsim {

// Distance between two convex sets (Ericson §5.1.10): if the segment crosses the triangle the
// distance is 0 at the crossing point. Otherwise a closest pair has a point on the boundary of
// one of the sets: a segment endpoint against the triangle, or the segment against one of the
// three triangle edges. We evaluate the 2 + 3 candidates and keep the closest.
SegmentTriangleClosest closest_segment_triangle(const Vec3& p0, const Vec3& p1, const Vec3& a,
                                                const Vec3& b, const Vec3& c) {
  const Vec3 d = p1 - p0;

  // Crossing: the endpoints lie on opposite sides of (or on) the plane and the crossing point
  // projects into the face region.
  const Vec3 n = (b - a).cross(c - a);
  const double h0 = n.dot(p0 - a);
  const double h1 = n.dot(p1 - a);
  if (n.squaredNorm() > 0.0 && h0 != h1 && ((h0 <= 0.0 && h1 >= 0.0) || (h0 >= 0.0 && h1 <= 0.0))) {
    const double s = h0 / (h0 - h1);
    const Vec3 x = p0 + s * d;
    const PointTriangleClosest on = closest_point_triangle(x, a, b, c);
    if (on.feature == TriangleFeature::Face) return {s, x, on.point, 0.0, on.feature};
    // On or outside the boundary: the edge candidates below find the (near-)zero distance.
  }

  SegmentTriangleClosest best{0.0, p0, a, -1.0, TriangleFeature::Vertex0};
  auto consider = [&](double s, const Vec3& ps, const Vec3& pt, double dist, TriangleFeature f) {
    if (best.distance < 0.0 || dist < best.distance) best = {s, ps, pt, dist, f};
  };
  const PointTriangleClosest e0 = closest_point_triangle(p0, a, b, c);
  consider(0.0, p0, e0.point, e0.distance, e0.feature);
  const PointTriangleClosest e1 = closest_point_triangle(p1, a, b, c);
  consider(1.0, p1, e1.point, e1.distance, e1.feature);
  const std::array<Vec3, 3> v = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    const SegmentSegmentClosest ss = closest_segment_segment(p0, p1, v[k], v[(k + 1) % 3]);
    consider(ss.s, ss.point_a, ss.point_b, ss.distance, edge_parameter_feature(k, ss.t));
  }
  return best;
}

}  // namespace stemsim
