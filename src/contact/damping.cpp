#include "contact/damping.hpp"

#include <algorithm>
#include <map>
#include <mutex>

#include "contact/input_blame.hpp"

namespace stemsim {

void check_damping(const DampingSpec& d, const SourceRef& where) {
  if (d.kind == DampingSpec::Kind::Restitution && !(d.value > 0.0 && d.value <= 1.0))
    refuse(where, "damping.restitution", "a coefficient in (0, 1]", number_text(d.value));
  if (d.kind == DampingSpec::Kind::Ratio && !(d.value >= 0.0 && std::isfinite(d.value)))
    refuse(where, "damping.ratio", "a damping ratio >= 0", number_text(d.value));
}

namespace {

/// Dimensionless one-sided collision x'' = -max(0, force(x, v)), x(0) = 0, v(0) = 1, RK4.
/// Returns the rebound speed: -v when the force vanishes with v < 0 (free flight after) or
/// when x returns to 0.
template <class Force>
double rebound_speed(Force force) {
  constexpr double dt = 2e-4;
  auto acc = [&](double x, double v) { return -std::max(0.0, force(std::max(x, 0.0), v)); };
  double x = 0.0, v = 1.0;
  for (int step = 0; step < 2000000; ++step) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * dt * k1v, k2v = acc(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v);
    const double k3x = v + 0.5 * dt * k2v, k3v = acc(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v);
    const double k4x = v + dt * k3v, k4v = acc(x + dt * k3x, v + dt * k3v);
    const double x_new = x + dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    const double v_new = v + dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    if (v_new < 0.0) {
      const double f_old = force(x, v), f_new = force(std::max(x_new, 0.0), v_new);
      if (x_new <= 0.0 || f_new <= 0.0) {
        // Interpolate the velocity at the crossing of whichever event came first.
        const double s_f = f_old > f_new ? f_old / (f_old - f_new) : 1.0;
        const double s_x = x > x_new ? x / (x - x_new) : 1.0;
        const double s = std::clamp(std::min(s_f, s_x), 0.0, 1.0);
        return -(v + s * (v_new - v));
      }
    }
    x = x_new;
    v = v_new;
  }
  return 0.0;
}

/// Largest p >= 0 with restitution(p) >= e, by bisection (restitution decreasing in p).
template <class Restitution>
double solve_decreasing(Restitution restitution, double e) {
  if (e >= 1.0) return 0.0;
  double lo = 0.0, hi = 1.0;
  while (restitution(hi) > e && hi < 1e6) {
    lo = hi;
    hi *= 2.0;
  }
  while (hi - lo > 1e-9 * hi) {
    const double mid = 0.5 * (lo + hi);
    (restitution(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// Solutions of the dimensionless restitution equations, kept by e: each solve integrates
/// ~10^5 RK4 steps per bisection step (8 ms), and a bed compiles a law per stem (each stem its
/// own diameter), so 525 stems took 4 s of set-up before they were kept. Thread-safe.
class RestitutionCache {
 public:
  template <class Solve>
  double get(double e, Solve&& solve) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (const auto it = solved_.find(e); it != solved_.end()) return it->second;
    }
    const double value = solve(e);
    const std::lock_guard<std::mutex> lock(mutex_);
    solved_.emplace(e, value);
    return value;
  }

 private:
  std::mutex mutex_;
  std::map<double, double> solved_;
};

}  // namespace

double damping_ratio_from_restitution_no_attraction(double e) {
  static RestitutionCache cache;
  return cache.get(e, [](double r) {
    return solve_decreasing(
        [](double z) {
          return rebound_speed([z](double x, double v) { return x + 2.0 * z * v; });
        },
        std::max(r, 1e-6));
  });
}

double hertz_damping_parameter(double e) {
  static RestitutionCache cache;
  return cache.get(e, [](double r) {
    return solve_decreasing(
        [](double beta) {
          return rebound_speed([beta](double x, double v) {
            return std::sqrt(x) * (x + beta * v);  // x^1.5 + beta x^0.5 v
          });
        },
        std::max(r, 1e-6));
  });
}

}  // namespace stemsim
