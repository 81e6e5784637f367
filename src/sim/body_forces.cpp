#include "core/parallel.hpp"
#include "sim/body_forces.hpp"

namespace stemsim {

BodyForcePower apply_body_forces(const Model& model, State& state, BookedForces* booked) {
  const auto n = static_cast<long>(model.segments.size());
  const double c = model.global_damping + state.phase_damping;
  // Power sums in index order (the same for any thread count).
  BodyForcePower power = sum_in_index_order<BodyForcePower>(n, [&](long i, BodyForcePower& sum) {
    const double m = model.segments.mass[i];
    const Vec3 gravity = m * model.gravity;
    state.force[i] += gravity;
    sum.external += gravity.dot(state.velocity[i]);
    if (booked) booked->external.force[i] += gravity;
    if (c > 0.0) {
      const Vec3 drag = -c * m * state.velocity[i];
      const Vec3 spin_drag = -c * state.angular_momentum[i];  // -c I omega
      state.force[i] += drag;
      state.torque[i] += spin_drag;
      if (booked) {
        booked->damping.force[i] += drag;
        booked->damping.torque[i] += spin_drag;
      }
      sum.damping -= drag.dot(state.velocity[i]) + spin_drag.dot(state.angular_velocity[i]);
    }
  });
  for (const PointLoad& load : model.loads) {
    const Vec3 arm = state.orientation[load.segment] * load.local_point;
    state.force[load.segment] += load.force;
    state.torque[load.segment] += arm.cross(load.force);
    if (booked) {
      booked->external.force[load.segment] += load.force;
      booked->external.torque[load.segment] += arm.cross(load.force);
    }
    const Vec3 point_velocity =
        state.velocity[load.segment] + state.angular_velocity[load.segment].cross(arm);
    power.external += load.force.dot(point_velocity);
  }
  return power;
}

}  // namespace stemsim
