#include "machine/load_driven_joint.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/input_error.hpp"

namespace stemsim {

namespace {

[[noreturn]] void reject(const MotionProfileSpec& spec, const std::string& field,
                         const std::string& expected, double got) {
  const std::string key = spec.source.key.empty() ? field : spec.source.key + "." + field;
  throw InputError(spec.source.file, spec.source.line, key, expected, fmt::format("{}", got));
}

}  // namespace

LoadDrivenLaw LoadDrivenLaw::from_spec(const MotionProfileSpec& spec) {
  LoadDrivenLaw law;
  switch (spec.type) {
    case MotionProfileSpec::Type::Force:
      if (!std::isfinite(spec.force)) reject(spec, "force", "a finite force (N or N m)", spec.force);
      law.force = spec.force;
      return law;
    case MotionProfileSpec::Type::Spring:
      if (!(spec.k >= 0.0) || !std::isfinite(spec.k))
        reject(spec, "k", "a finite stiffness >= 0 (N/m or N m/rad)", spec.k);
      if (!(spec.damping >= 0.0) || !std::isfinite(spec.damping))
        reject(spec, "damping", "a finite damping >= 0 (N s/m or N m s/rad)", spec.damping);
      if (!std::isfinite(spec.preload))
        reject(spec, "preload", "a finite preload (N or N m)", spec.preload);
      law.k = spec.k;
      law.damping = spec.damping;
      law.preload = spec.preload;
      return law;
    default:
      throw std::invalid_argument("LoadDrivenLaw: a prescribed motion profile follows no load");
  }
}

double LoadDrivenLaw::stable_step(double inertia) const {
  if (k > 0.0) {
    const double omega = std::sqrt(k / inertia);
    const double zeta = damping / (2.0 * std::sqrt(k * inertia));
    return 2.0 / omega * (std::sqrt(1.0 + zeta * zeta) - zeta);
  }
  if (damping > 0.0) return 2.0 * inertia / damping;
  return std::numeric_limits<double>::infinity();
}

double inertia_about_joint(const MachineDescription& d, int joint, int link,
                           const LinkInertial& inertial) {
  const MachineJoint& j = d.joints[joint];
  if (j.type == JointType::Prismatic) return inertial.mass;
  // In the frame of the joint's child link (at any position: the axis is fixed in it and
  // passes through its origin); the carried link is rigid in it.
  const std::vector<double> zero(d.joints.size(), 0.0);
  const std::vector<Eigen::Isometry3d> poses = d.link_poses(zero);
  const Eigen::Isometry3d child_T_com =
      poses[j.child_link].inverse() * poses[link] * inertial.link_T_com;
  const Eigen::Matrix3d R = child_T_com.linear();
  const Vec3 a = j.axis;
  const Vec3 c = child_T_com.translation();
  const Vec3 c_perp = c - c.dot(a) * a;
  return a.dot(R * inertial.inertia * R.transpose() * a) + inertial.mass * c_perp.squaredNorm();
}

LoadDrivenJoint make_load_driven_joint(const MachineDescription& d, int joint,
                                       const MotionProfileSpec& spec,
                                       const std::vector<std::pair<int, int>>& links) {
  LoadDrivenJoint out;
  out.law = LoadDrivenLaw::from_spec(spec);
  const MachineJoint& j = d.joints[joint];
  if (j.upper > j.lower) {  // a zero range (<limit> left out) has no stops, as for motions
    out.lower = j.lower;
    out.upper = j.upper;
  }
  const MachineLink& child = d.links[j.child_link];
  const std::string key = "link[" + child.name + "].inertial";
  const char* unit = j.type == JointType::Revolute ? "kg m^2 about its axis" : "kg";
  if (!child.inertial || !(child.inertial->mass > 0.0)) {
    throw InputError(d.file, child.inertial_line, key,
                     fmt::format("an <inertial> with a positive <mass value=\"...\"/> (kg): joint "
                                 "{} follows a load ({}), so its link {} moves with its mass",
                                 j.name, spec.source.key, child.name),
                     child.inertial ? fmt::format("mass {}", child.inertial->mass)
                                    : std::string("no <inertial> element"));
  }
  for (const auto& [link, carrier] : links) {
    CarriedLink c;
    c.link = link;
    c.joint = carrier;
    c.multiplier = carrier == joint ? 1.0 : d.joints[carrier].mimic_multiplier;
    if (const auto& in = d.links[link].inertial) {
      c.mass = in->mass;
      c.com = in->link_T_com.translation();
      c.inertia = inertia_about_joint(d, carrier, link, *in);
    }
    out.inertia += c.multiplier * c.multiplier * c.inertia;
    out.carried.push_back(c);
  }
  if (!(out.inertia > 0.0) || !std::isfinite(out.inertia)) {
    throw InputError(d.file, child.inertial_line, key,
                     fmt::format("an <inertial> that gives joint {} a positive inertia ({})",
                                 j.name, unit),
                     fmt::format("{:.6g} {}", out.inertia, unit));
  }
  return out;
}

}  // namespace stemsim
