#pragma once
// Closest points between a segment and a triangle (exact; a segment through the triangle has
// distance 0).
#include "core/vec.hpp"
#include "geometry/triangle_feature.hpp"

namespace stemsim {

struct SegmentTriangleClosest {
  double s;                 // segment parameter in [0,1]: point_segment = p0 + s (p1 - p0)
  Vec3 point_segment;       // m
  Vec3 point_triangle;      // m
  double distance;          // m; exactly 0 when the segment crosses the triangle's face
  TriangleFeature feature;  // feature of the triangle that point_triangle lies on
};

/// Parallel segments (one of the equally close pairs is returned), segments in the triangle's
/// plane, zero-length segments and degenerate triangles are all handled.
SegmentTriangleClosest closest_segment_triangle(const Vec3& p0, const Vec3& p1, const Vec3& a,
                                                const Vec3& b, const Vec3& c);

}  // namespace stemsim
