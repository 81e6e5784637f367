#pragma once
// Quasi-static control (physics.md §5, README "Quasi-static control"): while a machine moves,
// kinetic / elastic energy must stay below a stated bound, else the mass scaling is too high
// for that speed (inertia, not the stems' stiffness, carries the load). Checked every step.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/state.hpp"

namespace stemsim {

class QuasiStaticWatch {
 public:
  /// `bound` 0: nothing is checked.
  explicit QuasiStaticWatch(double bound) : bound_(bound) {}

  /// One step: counts the steps during which a machine joint moves and the ratio exceeds the
  /// bound. Needs elastic energy to compare with (a stem that nothing presses yet is not
  /// checked).
  void observe(const State& state);

  double bound() const { return bound_; }
  long long moving_steps() const { return moving_steps_; }
  long long exceeded_steps() const { return exceeded_steps_; }
  double largest_ratio() const { return largest_; }       // while moving
  double time_of_largest() const { return t_largest_; }   // s
  double first_exceeded() const { return t_first_; }      // s, -1 = never
  /// A warning line when the bound was exceeded, else empty.
  std::vector<std::string> warnings(double mass_scaling) const;
  /// The counters, for a checkpoint, and back.
  nlohmann::json save() const;
  void restore(const nlohmann::json& saved);

 private:
  double bound_;
  long long moving_steps_ = 0, exceeded_steps_ = 0;
  double largest_ = 0.0, t_largest_ = 0.0, t_first_ = -1.0;
};

}  // namespace stemsim
