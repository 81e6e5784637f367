#include "sim/stable_time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/end_bearing.hpp"
#include "model/machine_model.hpp"

namespace stemsim {

std::vector<double> joint_lambda(const Model& model) {
  const auto& seg = model.segments;
  std::vector<double> lambda_sum(seg.size(), 0.0);  // 1/s^2
  auto translational = [&](int body, const Vec3& arm) {
    if (body < 0) return 0.0;
    return 1.0 / seg.mass[body] + arm.squaredNorm() / seg.inertia_body[body].y();
  };
  auto rotational = [&](int body, int axis) {
    return body < 0 ? 0.0 : 1.0 / seg.inertia_body[body][axis];
  };
  // The joint point's mobility along the joint axis n: 1/m plus the turn an arm off n gives
  // (none for a straight stem; half the kink of a curved one).
  auto axial = [&](int body, const Vec3& arm, const Vec3& n_body) {
    if (body < 0) return 0.0;
    return 1.0 / seg.mass[body] + arm.cross(n_body).squaredNorm() / seg.inertia_body[body].y();
  };
  for (const JointParams& j : model.joints) {
    // The point spring: k_t along n on the axial mobility, k_shear across on the full one
    // (stems' joints, stem_builder.hpp); one spring every way: k on the full mobility.
    double point = j.k_spring * (translational(j.a, j.a_local) + translational(j.b, j.b_local));
    if (j.a >= 0 && j.b >= 0 && j.k_shear != j.k_spring) {
      const Vec3 b_axis_in_a = j.rest_rotation * Vec3::UnitX();
      const Vec3 n_a = (Vec3::UnitX() + b_axis_in_a).normalized();  // n at rest, a's frame
      const Vec3 n_b = j.rest_rotation.conjugate() * n_a;           // and b's
      point = std::max(j.k_spring * (axial(j.a, j.a_local, n_a) + axial(j.b, j.b_local, n_b)),
                       j.k_shear * (translational(j.a, j.a_local) + translational(j.b, j.b_local)));
    }
    double lambda = point;
    if (j.transmits_moment) {
      const double bend = j.k_bend * (rotational(j.a, 1) + rotational(j.b, 1));
      const double twist = j.k_torsion * (rotational(j.a, 0) + rotational(j.b, 0));
      lambda = point + std::max(bend, twist);
    }
    if (j.a >= 0) lambda_sum[j.a] += lambda;
    if (j.b >= 0) lambda_sum[j.b] += lambda;
  }
  return lambda_sum;
}

std::vector<double> contact_mobility(const Model& model) {
  const auto& seg = model.segments;
  std::vector<double> mobility(seg.size());
  for (std::size_t s = 0; s < seg.size(); ++s)
    mobility[s] = 1.0 / seg.mass[s] + seg.half_length[s] * seg.half_length[s] / seg.inertia_body[s].y();
  return mobility;
}

std::vector<double> end_contact_lambda(const Model& model, const std::vector<double>& law_acts) {
  const auto& seg = model.segments;
  std::vector<double> lambda(seg.size(), 0.0);
  for (std::size_t s = 0; s < seg.size(); ++s) {
    if (seg.free_ends[s] == 0 || s >= law_acts.size() || !(law_acts[s] > 0.0)) continue;
    const double h = seg.half_length[s], m = seg.mass[s], inertia = seg.inertia_body[s].y();
    // max over c of w(c) (1/m + h^2 (1 - c^2) / I): w rises from 0 at c = 1/2 to 1 at
    // c = sqrt(3)/2 while the lever falls; sampled, 1 % added for the samples' spacing.
    constexpr int kSamples = 1000;
    double mobility = 0.0;
    for (int i = 0; i <= kSamples; ++i) {
      const double c = 0.5 + 0.5 * i / kSamples;
      mobility = std::max(mobility, end_on_weight(c) * (1.0 / m + h * h * (1.0 - c * c) / inertia));
    }
    lambda[s] = 1.01 * seg.end_stiffness[s] * mobility;
  }
  return lambda;
}

double machine_time_step_limit(const Model& model) {
  // A load-driven joint's own spring-damper on the inertia it carries (the stems' contacts
  // on it are not included: a link much heavier than a segment is bounded by the segments').
  double limit = std::numeric_limits<double>::infinity();
  if (model.machine) {
    for (const auto& joint : model.machine->joint_load)
      if (joint) limit = std::min(limit, joint->law.stable_step(joint->inertia));
  }
  return limit;
}

double critical_time_step(const Model& model, const std::vector<double>& contact_stiffness,
                          double contacts_per_segment) {
  const std::vector<double> lambda_sum = joint_lambda(model);
  const std::vector<double> mobility = contact_mobility(model);
  double lambda_max = 0.0;
  for (std::size_t s = 0; s < lambda_sum.size(); ++s) {
    double l = lambda_sum[s];
    if (s < contact_stiffness.size()) l += contacts_per_segment * contact_stiffness[s] * mobility[s];
    lambda_max = std::max(lambda_max, l);
  }
  const double limit = lambda_max > 0.0 ? 2.0 / std::sqrt(lambda_max)
                                         : std::numeric_limits<double>::infinity();
  return std::min(limit, machine_time_step_limit(model));
}

}  // namespace stemsim
