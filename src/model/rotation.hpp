#pragma once
// Rotation vector <-> quaternion maps used by the joints and the integrator.
#include <cmath>

#include "core/vec.hpp"

namespace stemsim {

/// exp map: rotation by |phi| about phi/|phi| (rad).
inline Quat quat_from_rotation_vector(const Vec3& phi) {
  const double angle = phi.norm();
  if (angle < 1e-12) {
    // Second-order series keeps the map smooth at zero.
    Quat q(1.0 - angle * angle / 8.0, 0.5 * phi.x(), 0.5 * phi.y(), 0.5 * phi.z());
    return q.normalized();
  }
  const double half = 0.5 * angle;
  const Vec3 v = phi * (std::sin(half) / angle);
  return Quat(std::cos(half), v.x(), v.y(), v.z());
}

/// log map: the rotation vector (rad) of q, taking the shorter of q and -q.
inline Vec3 rotation_vector_from_quat(Quat q) {
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Vec3 v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;  // angle = 2 asin(s) ~ 2 s
  const double angle = 2.0 * std::atan2(s, q.w());
  return v * (angle / s);
}

}  // namespace stemsim
