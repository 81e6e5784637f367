#pragma once
// Hollow circular tube cross-section and segment inertia (physics.md §1).
#include <algorithm>
#include <numbers>

#include "core/vec.hpp"

namespace stemsim {

struct TubeSection {
  double outer_radius = 0.0;  // R, m
  double wall = 0.0;          // t, m

  double inner_radius() const { return std::max(outer_radius - wall, 0.0); }
  /// A = pi (R^2 - Ri^2), m^2
  double area() const {
    const double ri = inner_radius();
    return std::numbers::pi * (outer_radius * outer_radius - ri * ri);
  }
  /// I = pi/4 (R^4 - Ri^4), m^4 (about a diameter)
  double second_moment() const {
    const double ri = inner_radius();
    const double r2 = outer_radius * outer_radius, ri2 = ri * ri;
    return std::numbers::pi / 4.0 * (r2 * r2 - ri2 * ri2);
  }
  /// J = 2 I, m^4 (polar)
  double polar_moment() const { return 2.0 * second_moment(); }
  /// k_end = E A / D (N/m, E in Pa): the end-contact law's stiffness, the wall bearing axially
  /// over the zone of one diameter D = 2 R that an end load spreads over (Saint-Venant) before
  /// it is the tube's axial spring E A / l of the joints (contact/end_bearing.hpp).
  double end_bearing_stiffness(double youngs_modulus) const {
    return youngs_modulus * area() / (2.0 * outer_radius);
  }
};

/// Mass (kg) of a hollow segment of length l: m = rho_wall A l.
inline double segment_mass(const TubeSection& s, double wall_density, double length) {
  return wall_density * s.area() * length;
}

/// Principal inertia (kg m^2) of a hollow cylinder of mass m and length l about its centre,
/// body x along the axis: I_x = m (R^2 + Ri^2)/2, I_y = I_z = m (3 (R^2 + Ri^2) + l^2)/12.
inline Vec3 hollow_cylinder_inertia(const TubeSection& s, double mass, double length) {
  const double ri = s.inner_radius();
  const double r2sum = s.outer_radius * s.outer_radius + ri * ri;
  const double axial = 0.5 * mass * r2sum;
  const double transverse = mass * (3.0 * r2sum + length * length) / 12.0;
  return {axial, transverse, transverse};
}

}  // namespace stemsim
