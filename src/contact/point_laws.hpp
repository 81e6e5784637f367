#pragma once
// Point contact laws of the seed paper (Leblicq 2016 §1.2), for comparison with the
// data-based line law. delta = overlap (m), delta_dot = its rate (m/s, > 0 approaching).
// The total force is never attractive (physics.md §2): max(0, ...), and 0 for delta <= 0.
#include <algorithm>
#include <cmath>

namespace stemsim {

/// Eq. (1): F = k delta + gamma delta_dot.
class LinearLaw {
 public:
  LinearLaw() = default;  // k = 0: no force (lets NormalLaw be default-constructed)
  /// k in N/m; zeta = damping ratio (see damping.hpp).
  LinearLaw(double k, double zeta) : k_(k), zeta_(zeta) {}

  double elastic_force(double delta) const { return delta > 0.0 ? k_ * delta : 0.0; }  // N
  double force(double delta, double delta_dot, double gamma) const {                   // N
    if (delta <= 0.0) return 0.0;
    return std::max(0.0, k_ * delta + gamma * delta_dot);
  }
  double slope(double delta) const { return delta > 0.0 ? k_ : 0.0; }  // N/m
  double stored_energy(double delta) const {                           // J, k delta^2 / 2
    return delta > 0.0 ? 0.5 * k_ * delta * delta : 0.0;
  }
  /// gamma = 2 zeta sqrt(k m), N s/m, for the effective mass m (kg) of the pair.
  double damping_coefficient(double effective_mass) const {
    return 2.0 * zeta_ * std::sqrt(k_ * effective_mass);
  }
  double stiffness() const { return k_; }
  double damping_ratio() const { return zeta_; }

 private:
  double k_ = 0.0;     // N/m
  double zeta_ = 0.0;  // damping ratio
};

/// Eq. (2): F = k delta^1.5 + gamma delta^0.5 delta_dot.
class HertzLaw {
 public:
  /// k in N/m^1.5; restitution e in (0, 1] (1 = no damping).
  HertzLaw(double k, double restitution);

  double elastic_force(double delta) const {  // N
    return delta > 0.0 ? k_ * delta * std::sqrt(delta) : 0.0;
  }
  double force(double delta, double delta_dot, double gamma) const {  // N
    if (delta <= 0.0) return 0.0;
    const double root = std::sqrt(delta);
    return std::max(0.0, root * (k_ * delta + gamma * delta_dot));
  }
  double slope(double delta) const { return delta > 0.0 ? 1.5 * k_ * std::sqrt(delta) : 0.0; }
  double stored_energy(double delta) const {  // J, 2/5 k delta^2.5
    return delta > 0.0 ? 0.4 * k_ * delta * delta * std::sqrt(delta) : 0.0;
  }
  /// gamma (N s/m^1.5) that gives restitution e for a collision of effective mass m (kg) at
  /// impact speed v (m/s): gamma = beta(e) m^0.4 k^0.6 v^-0.2 (damping.hpp,
  /// hertz_damping_parameter; Tsuji-type sqrt(m k) scaling, made exact for Eq. 2's delta^0.5
  /// damping, whose e depends weakly on v). v is clamped to >= 1e-6 m/s.
  double damping_coefficient(double effective_mass, double impact_speed) const {
    const double v = std::max(impact_speed, 1e-6);
    return beta_ * std::pow(effective_mass, 0.4) * std::pow(k_, 0.6) * std::pow(v, -0.2);
  }
  double stiffness() const { return k_; }
  double restitution() const { return e_; }

 private:
  double k_;     // N/m^1.5
  double e_;     // restitution
  double beta_;  // dimensionless damping for e
};

}  // namespace stemsim
