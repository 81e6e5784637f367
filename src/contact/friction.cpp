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

}  // namespace stemsim
