#pragma once
// Prescribed joint motion (physics.md §4, interface.md `motion`): position and its exact time
// derivative, so contacts see the true relative velocity of machine parts.
#include <vector>

#include "scenario/scenario.hpp"

namespace stemsim {

/// All profiles hold their start position before `start_time` t0 and then use tau = t - t0:
/// - ramp:   x = v tau.
/// - cycles: triangle wave at speed |v| from 0 to sign(v) A_1, back to 0, to sign(v) A_2, back
///           to 0, ...; then holds 0.
/// - table:  linear interpolation of (time, position) in tau; holds the first and last
///           positions outside the table; velocity = slope of the segment.
/// - crank:  slider-crank x(theta) = r cos theta + sqrt(l^2 - r^2 sin^2 theta), shifted by
///           its start value: position = x(theta(tau)) - x(phase), theta = phase + 2 pi rpm/60
///           tau. With phase 0 the slider starts at top dead centre (x = r + l, position 0) and
///           moves to position -2 r at theta = pi.
/// - hold:   0.
/// At a kink (cycles turn, table row) velocity is the one of the segment that starts there.
class MotionProfile {
 public:
  /// Throws InputError at spec.source for impossible specs: cycles with zero velocity or a
  /// non-positive amplitude, a table with no rows, unequal columns or non-increasing times,
  /// a crank with radius <= 0, rod <= radius or rpm < 0.
  explicit MotionProfile(const MotionProfileSpec& spec);

  double position(double t) const;  // m or rad, t in s
  double velocity(double t) const;  // m/s or rad/s, exact derivative of position

  /// Time (s, including start_time) at which the profile naturally ends: end of the last
  /// cycle, last table row, one crank revolution; 0 for ramp and hold (no natural end).
  double duration_hint() const;

  /// Smallest and largest position over [0, t_end] (s) and when they are reached: exact, from
  /// the times where the profile can turn (start, cycle turns, table rows, crank dead
  /// centres, the ends), between which it is monotone.
  struct Range {
    double lowest = 0.0, highest = 0.0;  // m or rad
    double t_lowest = 0.0, t_highest = 0.0;  // s
  };
  Range position_range(double t_end) const;

  const MotionProfileSpec& spec() const { return spec_; }

 private:
  double cycles_position(double tau) const;
  double cycles_velocity(double tau) const;
  double crank_x(double theta) const;
  double crank_dx_dtheta(double theta) const;

  MotionProfileSpec spec_;
  std::vector<double> turn_time_;  // cycles: tau at which each half-cycle ends (s)
};

}  // namespace stemsim
