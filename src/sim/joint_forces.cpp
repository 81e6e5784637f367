#include "core/parallel.hpp"
#include "sim/joint_forces.hpp"

#include "model/rotation.hpp"

namespace stemsim {

namespace {

struct BodyView {
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
};

BodyView body(int id, const Quat& world_orientation, const State& s) {
  BodyView v;
  if (id < 0) {
    v.orientation = world_orientation;
    return v;
  }
  v.position = s.position[id];
  v.orientation = s.orientation[id];
  v.velocity = s.velocity[id];
  v.angular_velocity = s.angular_velocity[id];
  return v;
}

}  // namespace

double joint_bending_factor(const JointParams& joint, const State& state, std::size_t joint_id) {
  double factor = 1.0;
  const bool damaged = (joint.station_a >= 0 && state.damaged[joint.station_a]) ||
                       (joint.station_b >= 0 && state.damaged[joint.station_b]);
  if (damaged) factor *= joint.damaged_factor;
  if (!state.joint_buckled.empty() && state.joint_buckled[joint_id]) factor *= joint.buckled_factor;
  return factor;
}

JointResult evaluate_joint(const JointParams& joint, double bending_factor, const State& state) {
  JointResult r;
  const BodyView a = body(joint.a, joint.world_orientation_a, state);
  const BodyView b = body(joint.b, joint.world_orientation_b, state);

  // Point spring: zero rest length between the attachment points, k_t = E A / l.
  const Vec3 arm_a = joint.a < 0 ? Vec3::Zero() : Vec3(a.orientation * joint.a_local);
  const Vec3 arm_b = joint.b < 0 ? Vec3::Zero() : Vec3(b.orientation * joint.b_local);
  const Vec3 point_a = joint.a < 0 ? joint.a_local : Vec3(a.position + arm_a);
  const Vec3 point_b = joint.b < 0 ? joint.b_local : Vec3(b.position + arm_b);
  Vec3 gap = point_b - point_a;  // m
  Vec3 gap_rate = (b.velocity + b.angular_velocity.cross(arm_b)) -
                  (a.velocity + a.angular_velocity.cross(arm_a));  // m/s
  if (joint.slides_along_b_axis) {
    const Vec3 axis = b.orientation * Vec3::UnitX();
    gap -= gap.dot(axis) * axis;
    gap_rate -= gap_rate.dot(axis) * axis;
  }
  Vec3 force_a, damping_a;
  if (joint.k_shear == joint.k_spring && joint.c_shear == joint.c_spring) {  // one spring every way
    damping_a = joint.c_spring * gap_rate;
    force_a = joint.k_spring * gap + damping_a;
    r.energy = 0.5 * joint.k_spring * gap.squaredNorm();
    r.damping_power = joint.c_spring * gap_rate.squaredNorm();
  } else {
    // Along the joint axis n (the mean of both segments' axes) k_t, across it k_shear:
    // F = (k_t g_n + c_t r_n) n + k_s g_s + c_s r_s, g_s = g - g_n n.
    const Vec3 n = (a.orientation * Vec3::UnitX() + b.orientation * Vec3::UnitX()).normalized();
    const double g_n = n.dot(gap), r_n = n.dot(gap_rate);
    const Vec3 g_s = gap - g_n * n, r_s = gap_rate - r_n * n;
    force_a = (joint.k_spring * g_n + joint.c_spring * r_n) * n + joint.k_shear * g_s + joint.c_shear * r_s;
    damping_a = joint.c_spring * r_n * n + joint.c_shear * r_s;
    r.energy = 0.5 * (joint.k_spring * g_n * g_n + joint.k_shear * g_s.squaredNorm());
    r.damping_power = joint.c_spring * r_n * r_n + joint.c_shear * r_s.squaredNorm();
  }
  r.force_a = force_a;
  r.torque_a = arm_a.cross(force_a);
  r.torque_b = arm_b.cross(-force_a);
  r.damping_force_a = damping_a;
  r.damping_torque_a = arm_a.cross(damping_a);
  r.damping_torque_b = arm_b.cross(-damping_a);

  if (!joint.transmits_moment) return r;

  // Relative rotation: theta = log(q_rest^-1 q_a^-1 q_b), components in the joint frame
  // (x along the stem). The rotation vector is the same seen from a (rest) and from b.
  const Quat rest_frame = a.orientation * joint.rest_rotation;
  const Quat error = rest_frame.conjugate() * b.orientation;
  const Vec3 theta = rotation_vector_from_quat(error);  // rad
  const Quat mid = rest_frame * quat_from_rotation_vector(0.5 * theta);
  const Mat3 mid_R = mid.toRotationMatrix();
  const double k_bend = joint.k_bend * bending_factor;
  const Vec3 elastic(joint.k_torsion * theta.x(), k_bend * theta.y(), k_bend * theta.z());
  const Vec3 spin_mid = mid_R.transpose() * (b.angular_velocity - a.angular_velocity);
  const Vec3 viscous(joint.c_torsion * spin_mid.x(), joint.c_bend * spin_mid.y(),
                     joint.c_bend * spin_mid.z());
  const Vec3 moment = mid_R * (elastic + viscous);  // N m, acts on a, minus on b
  r.torque_a += moment;
  r.torque_b -= moment;
  const Vec3 viscous_moment = mid_R * viscous;  // N m, the dampers' share
  r.damping_torque_a += viscous_moment;
  r.damping_torque_b -= viscous_moment;
  r.energy += 0.5 * theta.dot(elastic);
  r.damping_power += spin_mid.dot(viscous);
  r.bending_moment = std::hypot(elastic.y(), elastic.z());
  r.bending_energy = 0.5 * (theta.y() * elastic.y() + theta.z() * elastic.z());
  r.bending_factor = bending_factor;
  return r;
}

void apply_joint_forces(const Model& model, State& state, std::vector<JointResult>& results,
                        BookedForces::Category* damping) {
  const auto joint_count = static_cast<long>(model.joints.size());
  results.resize(model.joints.size());
  parallel_for(joint_count, [&](long j) {
    const auto& joint = model.joints[j];
    results[j] = evaluate_joint(joint, joint_bending_factor(joint, state, j), state);
  });
  const auto segment_count = static_cast<long>(model.segments.size());
  parallel_for(segment_count, [&](long s) {
    Vec3 f = Vec3::Zero(), t = Vec3::Zero(), fd = Vec3::Zero(), td = Vec3::Zero();
    for (int e = model.joint_offsets[s]; e < model.joint_offsets[s + 1]; ++e) {
      const int entry = model.joint_entries[e];
      const JointResult& r = results[entry / 2];
      if (entry % 2 == 0) {
        f += r.force_a;
        t += r.torque_a;
        fd += r.damping_force_a;
        td += r.damping_torque_a;
      } else {
        f -= r.force_a;
        t += r.torque_b;
        fd -= r.damping_force_a;
        td += r.damping_torque_b;
      }
    }
    state.force[s] += f;
    state.torque[s] += t;
    if (damping != nullptr) {
      damping->force[s] += fd;
      damping->torque[s] += td;
    }
  });
}

void update_joint_buckling(const Model& model, const std::vector<JointResult>& results,
                           State& state) {
  const auto n = static_cast<long>(model.joints.size());
  parallel_for(n, [&](long j) {
    const auto& joint = model.joints[j];
    if (joint.critical_moment > 0.0 && !state.joint_buckled[j] &&
        results[j].bending_moment > joint.critical_moment) {
      state.joint_buckled[j] = 1;
    }
  });
}

double bending_energy_released(const Model& model, const std::vector<JointResult>& results,
                               const State& state) {
  if (results.size() != model.joints.size()) return 0.0;
  double released = 0.0;  // in joint order: the same sum for any thread count
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const JointResult& r = results[j];
    if (r.bending_energy <= 0.0 || r.bending_factor <= 0.0) continue;
    const double factor = joint_bending_factor(model.joints[j], state, j);
    if (factor < r.bending_factor) released += r.bending_energy * (1.0 - factor / r.bending_factor);
  }
  return released;
}

}  // namespace stemsim
