#pragma once
// Closest point of a point to a triangle, with the feature it lies on
// (Ericson, Real-Time Collision Detection §5.1.5, Voronoi regions).
#include "core/vec.hpp"
#include "geometry/triangle_feature.hpp"

namespace stemsim {

struct PointTriangleClosest {
  Vec3 point;               // m, closest point on the triangle
  double distance;          // m
  TriangleFeature feature;  // Face, Edge k (vertices k,(k+1)%3) or Vertex k
};

/// A point exactly on the boundary between two Voronoi regions goes to the lower-dimensional
/// feature (edge before face, vertex before edge). A degenerate (collinear or zero-area)
/// triangle is treated as its three edges and never reports Face.
PointTriangleClosest closest_point_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                            const Vec3& c);

/// True when the triangle has (numerically) no area: sin^2 of its angle at a <= 1e-24.
bool is_degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c);

/// The same for a triangle known to have non-zero area (TriangleMesh skips degenerate ones
/// once, at construction), without the degeneracy test.
PointTriangleClosest closest_point_proper_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                                   const Vec3& c);

}  // namespace stemsim
