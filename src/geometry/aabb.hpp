#pragma once
// Axis-aligned bounding box (m), in whatever frame its points are given in.
#include <limits>

#include "core/vec.hpp"

namespace stemsim {

struct Aabb {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());   // m
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());  // m

  bool is_empty() const { return (lo.array() > hi.array()).any(); }
  void grow(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void grow(const Aabb& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  /// Closed-interval test: boxes that only touch do overlap.
  bool overlaps(const Aabb& b) const {
    return (lo.array() <= b.hi.array()).all() && (b.lo.array() <= hi.array()).all();
  }
  Vec3 center() const { return 0.5 * (lo + hi); }  // m
  Vec3 extent() const { return hi - lo; }          // m
};

}  // namespace stemsim
