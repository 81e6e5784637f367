#pragma once
// Closest points between two segments (Ericson, Real-Time Collision Detection §5.1.9).
#include "core/vec.hpp"

namespace stemsim {

struct SegmentSegmentClosest {
  double s;         // parameter on [p0,p1] in [0,1]: point_a = p0 + s (p1 - p0)
  double t;         // parameter on [q0,q1] in [0,1]: point_b = q0 + t (q1 - q0)
  Vec3 point_a;     // m
  Vec3 point_b;     // m
  double distance;  // m, |point_a - point_b|
};

/// Exact up to rounding for crossing, parallel (any overlap: one of the equally close pairs is
/// returned), nearly parallel and zero-length segments.
SegmentSegmentClosest closest_segment_segment(const Vec3& p0, const Vec3& p1, const Vec3& q0,
                                              const Vec3& q1);

}  // namespace stemsim
