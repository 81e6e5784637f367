#pragma once
// Werner–Haff tangential friction (physics.md §3, Haff & Werner 1986):
//   F_t = -min(gamma_t |v_t|, mu |F_n|) v_t / |v_t|
// viscous below the Coulomb limit, capped by it above.
#include "core/vec.hpp"

namespace stemsim {

struct FrictionForce {
  Vec3 force = Vec3::Zero();      // N, on the body whose tangential velocity is v_t
  double dissipated_power = 0.0;  // W, -F_t . v_t >= 0
  bool sliding = false;           // true when the Coulomb cap mu |F_n| is active
};

/// v_t: tangential velocity (m/s) of body A relative to body B at the contact point;
/// normal_force in N; mu Coulomb coefficient; gamma_t viscous coefficient (N s/m; the caller
/// resolves FrictionSpec's "0 = automatic"). Returns the force on A (B gets minus it).
FrictionForce werner_haff_friction(const Vec3& v_t, double normal_force, double mu, double gamma_t);

/// The part of a relative velocity perpendicular to the unit contact normal n.
inline Vec3 tangential_velocity(const Vec3& v_rel, const Vec3& n) {
  return v_rel - v_rel.dot(n) * n;
}

}  // namespace stemsim
