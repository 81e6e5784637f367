#include "sim/stable_time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
  for (const JointParams& j : model.joints) {
    const double point = j.k_spring * (translational(j.a, j.a_local) + translational(j.b, j.b_local));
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
