#include "geometry/point_triangle.hpp"

#include <array>

#include "geometry/point_segment.hpp"

namespace stemsim {

bool is_degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  // |ab x ac|^2 = |ab|^2 |ac|^2 sin^2(angle); also true when any edge has zero length.
  return ab.cross(ac).squaredNorm() <= 1e-24 * ab.squaredNorm() * ac.squaredNorm();
}

namespace {

PointTriangleClosest closest_on_triangle_edges(const Vec3& p, const std::array<Vec3, 3>& v) {
  PointTriangleClosest best{v[0], -1.0, TriangleFeature::Vertex0};
  for (int k = 0; k < 3; ++k) {
    const PointSegmentClosest e = closest_point_segment(p, v[k], v[(k + 1) % 3]);
    if (best.distance < 0.0 || e.distance < best.distance) {
      best = {e.point, e.distance, edge_parameter_feature(k, e.t)};
    }
  }
  return best;
}

PointTriangleClosest make(const Vec3& p, const Vec3& q, TriangleFeature f) {
  return {q, (p - q).norm(), f};
}

}  // namespace

PointTriangleClosest closest_point_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                            const Vec3& c) {
  if (is_degenerate_triangle(a, b, c)) return closest_on_triangle_edges(p, {a, b, c});
  return closest_point_proper_triangle(p, a, b, c);
}

PointTriangleClosest closest_point_proper_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                                   const Vec3& c) {

  // Ericson §5.1.5 ClosestPtPointTriangle; regions tested vertex -> edge -> face.
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return make(p, a, TriangleFeature::Vertex0);

  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return make(p, b, TriangleFeature::Vertex1);

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return make(p, a + v * ab, TriangleFeature::Edge0);
  }

  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return make(p, c, TriangleFeature::Vertex2);

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return make(p, a + w * ac, TriangleFeature::Edge2);
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return make(p, b + w * (c - b), TriangleFeature::Edge1);
  }

  // Inside the face region: barycentric (u, v, w) = (va, vb, vc) / (va + vb + vc).
  const double inv = 1.0 / (va + vb + vc);
  const double v = vb * inv;
  const double w = vc * inv;
  return make(p, a + v * ab + w * ac, TriangleFeature::Face);
}

}  // namespace stemsim
