#include "geometry/segment_segment.hpp"

#include <cmath>

#include "geometry/point_segment.hpp"

namespace stemsim {

// The squared distance |p(s) - q(t)|^2 is a convex quadratic on [0,1]^2 (Ericson §5.1.9). Its
// minimum is either the interior stationary point (the closest points of the two lines) or lies
// on the boundary of the square, i.e. one endpoint against the other segment. We evaluate the
// stationary point (when the lines are not parallel and it is inside the square) and the four
// endpoint candidates, and keep the closest actual pair. Taking the minimum of real distances
// is what makes it robust: a badly conditioned (nearly parallel) stationary point can only be
// chosen if it really is at least as close as the boundary.
SegmentSegmentClosest closest_segment_segment(const Vec3& p0, const Vec3& p1, const Vec3& q0,
                                              const Vec3& q1) {
  const Vec3 d1 = p1 - p0;
  const Vec3 d2 = q1 - q0;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();

  SegmentSegmentClosest best{0.0, 0.0, p0, q0, 0.0};
  double best_sq = -1.0;
  auto consider = [&](double s, double t) {
    const Vec3 pa = p0 + s * d1;
    const Vec3 pb = q0 + t * d2;
    const double sq = (pa - pb).squaredNorm();
    if (best_sq < 0.0 || sq < best_sq) {
      best_sq = sq;
      best = {s, t, pa, pb, 0.0};
    }
  };

  // Interior stationary point of the line-line problem (Ericson Eq. 5.1.9: s = (bf - ce)/denom).
  const Vec3 r = p0 - q0;
  const double b = d1.dot(d2);
  const double c = d1.dot(r);
  const double f = d2.dot(r);
  const double denom = a * e - b * b;  // >= 0; 0 for parallel or degenerate segments
  constexpr double kParallel = 1e-14;  // relative: sin^2 of the angle between the segments
  if (a > 0.0 && e > 0.0 && denom > kParallel * a * e) {
    const double s = (b * f - c * e) / denom;
    const double t = (a * f - b * c) / denom;
    if (s >= 0.0 && s <= 1.0 && t >= 0.0 && t <= 1.0) consider(s, t);
  }
  // Boundary of [0,1]^2: each endpoint against the other segment.
  consider(0.0, closest_segment_parameter(p0, q0, d2, e));
  consider(1.0, closest_segment_parameter(p1, q0, d2, e));
  consider(closest_segment_parameter(q0, p0, d1, a), 0.0);
  consider(closest_segment_parameter(q1, p0, d1, a), 1.0);

  best.distance = std::sqrt(best_sq);
  return best;
}

}  // namespace stemsim
