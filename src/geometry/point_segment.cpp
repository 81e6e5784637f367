#include "geometry/point_segment.hpp"

#include <algorithm>

namespace stemsim {

double closest_segment_parameter(const Vec3& x, const Vec3& q0, const Vec3& d, double d_sq) {
  if (d_sq <= 0.0) return 0.0;  // degenerate segment: its only point
  return std::clamp((x - q0).dot(d) / d_sq, 0.0, 1.0);
}

PointSegmentClosest closest_point_segment(const Vec3& x, const Vec3& q0, const Vec3& q1) {
  const Vec3 d = q1 - q0;
  const double t = closest_segment_parameter(x, q0, d, d.squaredNorm());
  const Vec3 point = q0 + t * d;
  return {t, point, (x - point).norm()};
}

}  // namespace stemsim
