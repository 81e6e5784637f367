#pragma once
// The adaptive time step (`simulation.time_step: adaptive`, README "Time step"): each step's
// length from the stiffness the state uses now, not the stiffest the laws could ever reach.
#include <span>

#include "model/model.hpp"

namespace stemsim {

struct AdaptiveStep {
  double step = 0.0;       // s, the next step
  double limit_now = 0.0;  // s, the stable limit of the state as it is (no margins)
};

/// Central-difference (velocity-Verlet) stability, physics.md §5: dt <= 2 / omega_max, with
/// omega_max^2 bounded by the largest per-segment Gershgorin sum
///   lambda_s = joint_lambda_s + max(kStiffeningMargin * contact_lambda_s, touch_lambda_s),
/// contact_lambda_s (1/s^2) the sum over the contacts acting on segment s now of their tangent
/// stiffness times both bodies' contact mobility (ContactStage::contact_lambda), touch_lambda_s
/// a contact that may begin before the next check. The step is safety_factor of that limit, at
/// most safety_factor of the load-driven joints' own limit, and at most kGrowth times
/// `previous` (> 0), so a step that a contact's release lengthened grows back gradually.
/// limit_now is 2 / omega_max without the margin and the touch allowance.
AdaptiveStep adaptive_time_step(const StepBounds& bounds, std::span<const double> contact_lambda,
                                double previous);

/// The stiffening a contact's tangent may undergo between two checks (one step): factor 2.
inline constexpr double kStiffeningMargin = 2.0;
/// The most a step may grow over the previous one.
inline constexpr double kGrowth = 1.1;

}  // namespace stemsim
