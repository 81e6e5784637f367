#pragma once
// A machine joint that follows a load instead of a prescribed motion (README "Load-driven
// joints"): its own force law (a cylinder at set pressure, a spring-damper) and the inertia of
// the links it carries. The integration is the simulation's (src/sim/machine_dynamics.hpp).
#include <limits>
#include <vector>

#include "core/vec.hpp"
#include "machine/machine_description.hpp"
#include "scenario/scenario.hpp"

namespace stemsim {

/// The joint's own generalized force along +axis (N; N m for a revolute joint):
/// force + preload - k q - damping qdot. A `force` profile sets `force`, a `spring` profile
/// k, damping and preload.
struct LoadDrivenLaw {
  double force = 0.0;    // N or N m, constant
  double preload = 0.0;  // N or N m, spring force at q = 0
  double k = 0.0;        // N/m or N m/rad, >= 0
  double damping = 0.0;  // N s/m or N m s/rad, >= 0

  /// Throws InputError at spec.source for k < 0, damping < 0 or a non-finite number, and
  /// std::invalid_argument for a prescribed (not force or spring) profile.
  static LoadDrivenLaw from_spec(const MotionProfileSpec& spec);

  double force_at(double q, double qdot) const { return force + preload - k * q - damping * qdot; }

  /// Largest stable step (s) of velocity Verlet for this law on `inertia` (kg or kg m^2):
  /// 2/omega (sqrt(1 + zeta^2) - zeta), omega^2 = k / inertia, zeta = damping / (2 sqrt(k
  /// inertia)) (central differences with damping, e.g. Belytschko et al., Nonlinear Finite
  /// Elements, Eq. 6.2.18); 2 inertia / damping without a spring; infinite for a constant force.
  double stable_step(double inertia) const;
};

/// A link whose pose follows the load-driven joint, directly or through a URDF mimic of it.
struct CarriedLink {
  int link = -1;            // index into MachineDescription::links
  int joint = -1;           // the joint that carries it: the load-driven joint or a mimic of it
  double multiplier = 1.0;  // dq_joint / dq_load_driven (the mimic multiplier; 1 for itself)
  double mass = 0.0;        // kg, URDF <inertial> (0: none given)
  Vec3 com = Vec3::Zero();  // m, centre of mass in the link frame
  double inertia = 0.0;     // kg (prismatic `joint`) or kg m^2 about its axis (revolute)
};

struct LoadDrivenJoint {
  LoadDrivenLaw law;
  std::vector<CarriedLink> carried;
  double inertia = 0.0;  // kg or kg m^2: sum of multiplier^2 x carried inertia, > 0
  // Hard stops (URDF <limit lower upper>; +-inf without a range).
  double lower = -std::numeric_limits<double>::infinity();  // m or rad
  double upper = std::numeric_limits<double>::infinity();   // m or rad
};

/// The load-driven joint `joint` of `d` with `spec`'s law, carrying `links` ((link, carrying
/// joint) pairs: the joint itself or its mimics, as MachineModel::moving_link_joint says).
/// Throws InputError(d.file, line, "link[<child>].inertial", ...) when the joint's child link has
/// no <inertial>, a non-positive mass, or (revolute) no inertia about the axis; and as
/// LoadDrivenLaw::from_spec.
LoadDrivenJoint make_load_driven_joint(const MachineDescription& d, int joint,
                                       const MotionProfileSpec& spec,
                                       const std::vector<std::pair<int, int>>& links);

/// Inertia of `inertial` on link `link` about (revolute) or along (prismatic: its mass) the
/// axis of `joint`, for a link rigidly carried by that joint (kg or kg m^2): a^T R I R^T a +
/// m |r_perp|^2 (parallel axes), r_perp the centre of mass's distance from the axis.
double inertia_about_joint(const MachineDescription& d, int joint, int link,
                           const LinkInertial& inertial);

}  // namespace stemsim
