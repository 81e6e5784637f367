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

/// Cundall–Strack friction (physics.md §3; Cundall & Strack 1979, the tangential history of
/// LIGGGHTS / Yade): an elastic tangential spring per contact whose force is carried from step
/// to step, F_s <- R(F_s) - k_t v_t dt (R: turned onto the current tangent plane, magnitude
/// kept), with damping -c_t v_t while it sticks; past the Coulomb limit mu |F_n| the contact
/// slides and the spring force is capped at that limit. Static: a steady sideways load below
/// mu |F_n| is held by the spring (no creep), independent of the time step and of mass scaling
/// (k_t is a stiffness, v_t dt a displacement).
struct SpringFriction {
  Vec3 force = Vec3::Zero();     // N on the body whose tangential velocity is v_t
  double work_rate = 0.0;        // W, -F . v_t (the spring's storage plus the dissipation)
  double stored_energy = 0.0;    // J, |F_s|^2 / (2 k_t) in the spring after the step
  bool sliding = false;
};
/// `spring` (N, world): the spring force carried by the contact, updated in place. n: unit
/// normal now; v_t: tangential velocity of A relative to B (m/s); dt (s); k_t (N/m), c_t
/// (N s/m); normal_force (N) and mu.
SpringFriction spring_friction(Vec3& spring, const Vec3& n, const Vec3& v_t, double dt, double k_t,
                               double c_t, double normal_force, double mu);

/// The part of a relative velocity perpendicular to the unit contact normal n.
inline Vec3 tangential_velocity(const Vec3& v_rel, const Vec3& n) {
  return v_rel - v_rel.dot(n) * n;
}

}  // namespace stemsim
