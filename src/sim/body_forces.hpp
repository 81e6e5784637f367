#pragma once
// Forces that act on single segments: gravity, constant point loads, global damping.
#include "model/booked_forces.hpp"
#include "model/model.hpp"
#include "model/state.hpp"

namespace stemsim {

struct BodyForcePower {
  double external = 0.0;  // W, gravity and point loads on the stems
  double damping = 0.0;   // W, dissipated by global damping (>= 0)
  BodyForcePower& operator+=(const BodyForcePower& o) {
    external += o.external;
    damping += o.damping;
    return *this;
  }
};

/// Adds m g, the point loads (with r x F) and the global drag -c m v, -c I omega
/// (velocity-proportional, c = `global_damping` + State::phase_damping in 1/s) to the segment
/// forces; `booked` (optional) gets the drag as damping and the loads as external forces.
BodyForcePower apply_body_forces(const Model& model, State& state, BookedForces* booked = nullptr);

}  // namespace stemsim
