#pragma once
// Normal damping from a restitution coefficient (physics.md §2 "Damping", seed Eq. 1-2).
// Linear spring-dashpot m x'' + c x' + k x = 0 that separates at x = 0:
//   e = exp(-pi zeta / sqrt(1 - zeta^2))  <=>  zeta = -ln e / sqrt(pi^2 + ln^2 e),
//   c = 2 zeta sqrt(k m).
#include <cmath>

#include "scenario/scenario.hpp"

namespace stemsim {

/// zeta(e) for e in (0, 1] (1 -> 0; e -> 0 gives zeta -> 1). e outside (0, 1] is clamped.
inline double damping_ratio_from_restitution(double e) {
  if (e >= 1.0) return 0.0;
  if (e <= 0.0) return 1.0;
  const double ln_e = std::log(e);
  return -ln_e / std::sqrt(M_PI * M_PI + ln_e * ln_e);
}

/// Inverse of the above: e(zeta) = exp(-pi zeta / sqrt(1 - zeta^2)), 0 for zeta >= 1.
inline double restitution_from_damping_ratio(double zeta) {
  if (zeta <= 0.0) return 1.0;
  if (zeta >= 1.0) return 0.0;
  return std::exp(-M_PI * zeta / std::sqrt(1.0 - zeta * zeta));
}

/// Dashpot coefficient c = 2 zeta(e) sqrt(k m): N s/m for k in N/m and m in kg (per length
/// if k is per length and m is a mass per length).
inline double restitution_damping(double e, double tangent_stiffness, double effective_mass) {
  return 2.0 * damping_ratio_from_restitution(e) *
         std::sqrt(std::max(tangent_stiffness, 0.0) * std::max(effective_mass, 0.0));
}

/// zeta for a DampingSpec: from the restitution, the ratio itself, or 0 for None.
inline double damping_ratio(const DampingSpec& d) {
  switch (d.kind) {
    case DampingSpec::Kind::Restitution:
      return damping_ratio_from_restitution(d.value);
    case DampingSpec::Kind::Ratio:
      return d.value;
    case DampingSpec::Kind::None:
      return 0.0;
  }
  return 0.0;
}

/// Refuses restitution outside (0, 1] (key "<where>.damping.restitution") and a negative ratio
/// ("<where>.damping.ratio").
void check_damping(const DampingSpec& d, const SourceRef& where);

/// The same linear spring-dashpot when the force is never attractive, F = max(0, k x + c x')
/// (physics.md §2): the contact ends when the force reaches 0, before x = 0, so for the same c
/// the restitution is higher than above. zeta such that this clamped oscillator restitutes e
/// (solved numerically, 1e-9 relative). Use it when the solver clamps, and the user's e must hold.
double damping_ratio_from_restitution_no_attraction(double e);

/// Dimensionless damping of the seed Eq. (2) Hertz law F = max(0, k x^1.5 + g x^0.5 x'):
/// scaling x by (m v^2 / k)^(2/5) and time by that over v gives x'' = -max(0, x^1.5 +
/// beta x^0.5 x') with beta = g m^-0.4 k^-0.6 v^0.2, so e depends on beta only. beta(e) by
/// bisection on a numerical collision (1e-9 relative). (Kuwabara–Kono form: unlike Tsuji's
/// x^(1/4) damping, e of Eq. 2 depends weakly on the impact speed v, hence the v^0.2.)
double hertz_damping_parameter(double e);

}  // namespace stemsim
