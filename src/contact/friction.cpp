#include "contact/friction.hpp"

#include <algorithm>
#include <cmath>

namespace stemsim {

FrictionForce werner_haff_friction(const Vec3& v_t, double normal_force, double mu,
                                   double gamma_t) {
  FrictionForce out;
  const double speed = v_t.norm();  // m/s
  if (!(speed > 0.0)) return out;
  const double viscous = gamma_t * speed;              // N
  const double coulomb = mu * std::abs(normal_force);  // N
  const double magnitude = std::min(viscous, coulomb);
  out.sliding = coulomb < viscous;
  out.force = -(magnitude / speed) * v_t;
  out.dissipated_power = magnitude * speed;
  return out;
}

SpringFriction spring_friction(Vec3& spring, const Vec3& n, const Vec3& v_t, double dt, double k_t,
                               double c_t, double normal_force, double mu) {
  SpringFriction out;
  // Turn the carried force onto the current tangent plane, keeping its magnitude.
  const double carried = spring.norm();
  Vec3 f = spring - spring.dot(n) * n;
  const double in_plane = f.norm();
  f = in_plane > 1e-300 ? Vec3(f * (carried / in_plane)) : Vec3::Zero();
  f -= (k_t * dt) * v_t;  // the spring stretched by this step's tangential displacement
  const double limit = mu * std::abs(normal_force);  // N
  Vec3 total = f - c_t * v_t;
  const double f_norm = f.norm();
  if (f_norm > limit) {
    // Sliding: the spring gives way to the Coulomb limit (no damping on top).
    f *= f_norm > 0.0 ? limit / f_norm : 0.0;
    total = f;
    out.sliding = true;
  } else if (total.norm() > limit) {
    total *= limit / total.norm();
  }
  spring = f;
  out.force = total;
  out.work_rate = -total.dot(v_t);
  out.stored_energy = k_t > 0.0 ? f.squaredNorm() / (2.0 * k_t) : 0.0;
  return out;
}

}  // namespace stemsim
