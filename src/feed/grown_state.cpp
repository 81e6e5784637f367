#include "feed/grown_state.hpp"

#include <algorithm>
#include <stdexcept>

namespace stemsim {

namespace {

template <class T>
void take_prefix(const std::vector<T>& from, std::vector<T>& to) {
  if (from.size() > to.size()) throw std::logic_error("grow_state: the grown model is smaller");
  std::copy(from.begin(), from.end(), to.begin());
}

}  // namespace

State grow_state(const Model& old_model, const State& old, const Model& grown_model, State s) {
  const std::size_t first_new = old_model.segments.size();
  take_prefix(old.position, s.position);
  take_prefix(old.orientation, s.orientation);
  take_prefix(old.velocity, s.velocity);
  take_prefix(old.angular_momentum, s.angular_momentum);
  take_prefix(old.angular_velocity, s.angular_velocity);
  take_prefix(old.force, s.force);
  take_prefix(old.torque, s.torque);
  take_prefix(old.d_max, s.d_max);
  take_prefix(old.damaged, s.damaged);
  take_prefix(old.d_max_partner, s.d_max_partner);
  take_prefix(old.joint_buckled, s.joint_buckled);
  double arriving_kinetic = 0.0;  // J
  const SegmentParams& seg = grown_model.segments;
  for (std::size_t i = first_new; i < seg.size(); ++i) {
    s.force[i] = seg.mass[i] * grown_model.gravity;
    s.torque[i] = Vec3::Zero();
    arriving_kinetic += 0.5 * seg.mass[i] * s.velocity[i].squaredNorm();
  }
  s.time = old.time;
  s.step = old.step;
  s.time_step = old.time_step;
  s.stable_limit_now = old.stable_limit_now;
  s.shortest_step = old.shortest_step;
  s.longest_step = old.longest_step;
  s.machine_position = old.machine_position;
  s.machine_velocity = old.machine_velocity;
  s.machine_force = old.machine_force;  // load-driven joints (recomputed with the new stems)
  s.motion_time = old.motion_time;
  s.motions_running = old.motions_running;
  s.phase_damping = old.phase_damping;
  s.energy = old.energy;
  // The feeder's work: the charge's motion as it arrives.
  s.energy.external_work += arriving_kinetic;
  s.energy.kinetic += arriving_kinetic;
  return s;
}

}  // namespace stemsim
