#include "core/parallel.hpp"
#include "sim/integrator.hpp"

#include "model/rotation.hpp"

namespace stemsim {

namespace {
Vec3 world_inverse_inertia_times(const Quat& q, const Vec3& inertia_body, const Vec3& v) {
  const Vec3 body = q.conjugate() * v;
  return q * Vec3(body.cwiseQuotient(inertia_body));
}
Vec3 world_inertia_times(const Quat& q, const Vec3& inertia_body, const Vec3& v) {
  const Vec3 body = q.conjugate() * v;
  return q * Vec3(body.cwiseProduct(inertia_body));
}
}  // namespace

void update_angular_velocity(const Model& model, State& state) {
  const auto n = static_cast<long>(model.segments.size());
parallel_for(n, [&](long i) {
    state.angular_velocity[i] = world_inverse_inertia_times(
        state.orientation[i], model.segments.inertia_body[i], state.angular_momentum[i]);
  });
}

void angular_momentum_from_velocity(const Model& model, State& state) {
  for (std::size_t i = 0; i < model.segments.size(); ++i) {
    state.angular_momentum[i] = world_inertia_times(
        state.orientation[i], model.segments.inertia_body[i], state.angular_velocity[i]);
  }
}

void kick(const Model& model, State& state, double dt_half) {
  const auto n = static_cast<long>(model.segments.size());
parallel_for(n, [&](long i) {
    state.velocity[i] += state.force[i] * (dt_half / model.segments.mass[i]);
    state.angular_momentum[i] += state.torque[i] * dt_half;
    state.angular_velocity[i] = world_inverse_inertia_times(
        state.orientation[i], model.segments.inertia_body[i], state.angular_momentum[i]);
  });
}

void drift(const Model& model, State& state, double dt) {
  const auto n = static_cast<long>(model.segments.size());
parallel_for(n, [&](long i) {
    state.position[i] += state.velocity[i] * dt;
    state.orientation[i] =
        (quat_from_rotation_vector(state.angular_velocity[i] * dt) * state.orientation[i])
            .normalized();
  });
}

double kinetic_energy(const Model& model, const State& state) {
  double e = 0.0;
  for (std::size_t i = 0; i < model.segments.size(); ++i) {
    e += 0.5 * model.segments.mass[i] * state.velocity[i].squaredNorm() +
         0.5 * state.angular_velocity[i].dot(state.angular_momentum[i]);
  }
  return e;
}

}  // namespace stemsim
