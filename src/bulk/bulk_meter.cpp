#include "bulk/bulk_meter.hpp"

#include <fmt/format.h>

#include "core/input_error.hpp"
#include "model/machine_model.hpp"

namespace stemsim {

BulkMeter::BulkMeter(const BulkSpec& spec, const Model& model, const State& state,
                     const std::vector<Eigen::Isometry3d>& link_poses)
    : spec_(spec) {
  const auto fail = [&](const std::string& expected) {
    throw InputError(spec.source.file, spec.source.line, spec.source.key + ".link", expected,
                     "'" + spec.link + "'");
  };
  if (!model.machine) fail("a link of the scenario's machine (there is none)");
  const MachineModel& machine = *model.machine;
  link_ = machine.description.find_link(spec.link);
  if (link_ < 0) fail("the name of a link of " + machine.description.file);
  std::string moving;
  for (std::size_t k = 0; k < machine.moving_links.size(); ++k) {
    if (machine.moving_links[k] == link_) {
      moving_index_ = k;
      joint_ = machine.moving_link_joint[k];
    }
    moving += (moving.empty() ? "" : ", ") + machine.description.links[machine.moving_links[k]].name;
  }
  if (joint_ < 0)
    fail(fmt::format("a link moved by a motion (moving links: {})", moving.empty() ? "none" : moving));
  if (machine.description.joints[joint_].type != JointType::Prismatic)
    fail("a link on a prismatic joint (its travel is a length)");

  // The chamber lies on the side of the stems' centre of mass.
  double mass = 0.0;
  Vec3 centre = Vec3::Zero();
  for (std::size_t i = 0; i < model.segments.size(); ++i) {
    mass += model.segments.mass[i];
    centre += model.segments.mass[i] * state.position[i];
  }
  if (mass > 0.0) {
    const Vec3 axis = joint_axis_world(model, link_poses);
    side_ = (centre / mass - link_poses[link_].translation()).dot(axis) >= 0.0 ? 1.0 : -1.0;
  }
}

Vec3 BulkMeter::joint_axis_world(const Model& model,
                                 const std::vector<Eigen::Isometry3d>& poses) const {
  const MachineJoint& joint = model.machine->description.joints[joint_];
  return ((poses[joint.parent_link] * joint.parent_T_joint).linear() * joint.axis).normalized();
}

BulkReading BulkMeter::read(const Model& model, const State& state,
                            const std::vector<Eigen::Isometry3d>& link_poses,
                            const Vec3& link_force) const {
  BulkReading r;
  const Vec3 n = side_ * joint_axis_world(model, link_poses);
  const Vec3 face = link_poses[link_].translation();
  const double unscale = 1.0 / model.mass_scaling;
  std::vector<char> behind(model.stems.size(), 0);
  for (std::size_t i = 0; i < model.segments.size(); ++i) {
    const double m = model.segments.mass[i] * unscale;
    r.mass_total += m;
    if ((state.position[i] - face).dot(n) > 0.0) {
      r.mass_ahead += m;
    } else {
      behind[model.segments.stem[i]] = 1;
    }
  }
  for (const char b : behind) r.stems_behind += b;
  r.travel = side_ * state.machine_position[joint_];
  const double volume = spec_.area * (spec_.height_at_zero - r.travel);
  r.density = volume > 0.0 ? r.mass_ahead / volume : 0.0;
  r.pressure = -link_force.dot(n) / spec_.area;
  return r;
}

}  // namespace stemsim
