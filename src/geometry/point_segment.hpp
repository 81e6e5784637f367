#pragma once
// Closest point of a point to a segment (Ericson, Real-Time Collision Detection §5.1.2).
#include "core/vec.hpp"

namespace stemsim {

struct PointSegmentClosest {
  double t;         // segment parameter in [0,1]: point = q0 + t (q1 - q0)
  Vec3 point;       // m, closest point on the segment
  double distance;  // m
};

/// Robust for a zero-length segment (returns t = 0).
PointSegmentClosest closest_point_segment(const Vec3& x, const Vec3& q0, const Vec3& q1);

/// Parameter in [0,1] of the point of segment q0 + t d (d = q1 - q0, d_sq = |d|^2) closest to x.
double closest_segment_parameter(const Vec3& x, const Vec3& q0, const Vec3& d, double d_sq);

}  // namespace stemsim
