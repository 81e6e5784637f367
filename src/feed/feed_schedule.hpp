#pragma once
// When a baler is fed (README "Square baler"): each time the crank of feed.joint passes the
// dead centre at which the plunger is retracted. The crank drives the plunger from behind, so
// retracted is the slider nearest the crank axle: in MotionProfile's slider-crank
// x(theta) = r cos theta + sqrt(l^2 - r^2 sin^2 theta), theta_r = pi (x = l - r), and the
// front dead centre (the plunger furthest in) is theta = 0. The joint's axis points into the
// chamber. The charges arrive at motion times tau_n = t0 + (wrap(pi - phase) + 2 pi n) / omega.
#include "model/model.hpp"
#include "scenario/scenario.hpp"

namespace stemsim {

class FeedSchedule {
 public:
  /// Throws InputError at feed.joint when the joint is not in the machine or its crank
  /// does not turn (rpm 0).
  FeedSchedule(const Scenario& scenario, const Model& model);

  /// Motion time (s) at which charge n (0, 1, ...) arrives.
  double charge_time(int n) const;
  /// Charges due by motion time t (s): those with charge_time <= t + tolerance.
  int charges_due(double motion_time, double tolerance) const;
  /// Crank angle past the retracted dead centre (rad, [0, 2 pi)) at motion time t: 0 when
  /// the charge arrives, pi at the front dead centre (the plunger furthest in).
  double angle_from_retracted(double motion_time) const;
  /// Stroke number (0 before the first charge arrives; stroke n runs from charge n-1 to n).
  int stroke_at(double motion_time) const;
  int joint() const { return joint_; }
  double period() const;  // s per crank revolution

 private:
  int joint_ = -1;
  double start_ = 0.0;     // s, crank start_time
  double omega_ = 0.0;     // rad/s
  double phase_ = 0.0;     // rad
  double retracted_ = 0.0; // rad, theta_r
  double first_ = 0.0;     // s, tau_0
};

}  // namespace stemsim
