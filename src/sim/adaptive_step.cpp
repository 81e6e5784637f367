#include "sim/adaptive_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stemsim {

AdaptiveStep adaptive_time_step(const StepBounds& b, std::span<const double> contact_lambda,
                                double previous) {
  double with_margin = 0.0, now = 0.0;  // 1/s^2
  for (std::size_t s = 0; s < b.joint_lambda.size(); ++s) {
    const double contact = s < contact_lambda.size() ? contact_lambda[s] : 0.0;
    with_margin = std::max(with_margin,
                           b.joint_lambda[s] + std::max(kStiffeningMargin * contact, b.touch_lambda[s]));
    now = std::max(now, b.joint_lambda[s] + contact);
  }
  constexpr double inf = std::numeric_limits<double>::infinity();
  AdaptiveStep r;
  r.limit_now = std::min(now > 0.0 ? 2.0 / std::sqrt(now) : inf, b.machine_limit);
  const double limit = std::min(with_margin > 0.0 ? 2.0 / std::sqrt(with_margin) : inf, b.machine_limit);
  r.step = b.safety_factor * limit;
  if (previous > 0.0) r.step = std::min(r.step, kGrowth * previous);
  return r;
}

}  // namespace stemsim
