// Joins contacts and machines to the model (physics.md §2-4): loads the URDF, binds the
// scenario's motions to joints, compiles the contact material matrix.
#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "core/input_error.hpp"
#include "machine/urdf_machine.hpp"
#include "contact_stage/contact_matrix.hpp"
#include "model/machine_model.hpp"
#include "contact_stage/contact_setup.hpp"

namespace stemsim {

namespace {

constexpr const char* kDefaultLinkMaterial = "steel";

/// A motion may not take its joint past the URDF <limit lower upper> within the run (the
/// machine cannot go there: a stroke longer than the part's travel is a scenario error). A
/// zero range (lower = upper, urdfdom's value when the attributes are left out) and a
/// continuous joint have no position limit. With `source`, `joint` mimics that driven joint
/// (URDF <mimic>) and is checked against its own limits at q = multiplier q_source + offset.
void check_within_limits(const Scenario& sc, const MachineJoint& joint, const MotionProfile& motion,
                         const std::string& key, int line, const MachineJoint* source = nullptr) {
  const double multiplier = source ? joint.mimic_multiplier : 1.0;
  const double offset = source ? joint.mimic_offset : 0.0;
  if (!(joint.upper > joint.lower)) return;
  MotionProfile::Range r = motion.position_range(sc.simulation.motion_end());
  r.lowest = multiplier * r.lowest + offset;
  r.highest = multiplier * r.highest + offset;
  if (multiplier < 0.0) {
    std::swap(r.lowest, r.highest);
    std::swap(r.t_lowest, r.t_highest);
  }
  const double tolerance = 1e-9 * std::max({1.0, std::abs(joint.lower), std::abs(joint.upper)});
  const char* unit = joint.type == JointType::Revolute ? "rad" : "m";
  auto fail = [&](double x, double t) {
    throw InputError(sc.file, line, key,
                     fmt::format("a motion within the limits of joint {}{} in {}: [{:.6g}, {:.6g}] {} "
                                 "(or a shorter simulation.duration)",
                                 joint.name, source ? " (it mimics " + source->name + ")" : std::string(),
                                 sc.machine_file, joint.lower, joint.upper, unit),
                     fmt::format("{:.6g} {} at t = {:.6g} s", x, unit, t));
  };
  if (r.lowest < joint.lower - tolerance) fail(r.lowest, r.t_lowest);
  if (r.highest > joint.upper + tolerance) fail(r.highest, r.t_highest);
}

std::shared_ptr<MachineModel> load_machine(const Scenario& sc) {
  auto machine = std::make_shared<MachineModel>();
  machine->description = load_urdf(sc.machine_file, sc.packages);
  const MachineDescription& d = machine->description;
  const std::size_t links = d.links.size();

  machine->link_mesh.resize(links);
  for (std::size_t l = 0; l < links; ++l) {
    const WeldedMesh& m = d.links[l].mesh_in_link_frame;
    if (!m.triangles.empty()) {
      machine->link_mesh[l] = std::make_shared<const TriangleMesh>(m.vertices, m.triangles);
    }
  }

  machine->link_material.assign(links, kDefaultLinkMaterial);
  for (const auto& [link, material] : sc.link_materials) {
    const int l = d.find_link(link);
    if (l < 0) {
      throw InputError(sc.file, sc.line_of("link_materials." + link), "link_materials." + link,
                       "the name of a link of " + sc.machine_file, link);
    }
    machine->link_material[l] = material;
  }

  machine->joint_motion.resize(d.joints.size());
  machine->joint_load.resize(d.joints.size());
  std::vector<const MotionProfileSpec*> load_driven_spec(d.joints.size(), nullptr);
  for (std::size_t i = 0; i < sc.motion.size(); ++i) {
    const MotionSpec& m = sc.motion[i];
    const std::string key = "motion." + std::to_string(i) + ".joint";
    const int j = d.find_joint(m.joint);
    const int line = m.source.line > 0 ? m.source.line : sc.line_of(key);
    if (j < 0) {
      std::string known;
      for (const MachineJoint& joint : d.joints) {
        if (joint.type != JointType::Fixed) known += (known.empty() ? "" : ", ") + joint.name;
      }
      throw InputError(sc.file, line, key,
                       "a movable joint of " + sc.machine_file + " (" + known + ")", m.joint);
    }
    if (d.joints[j].type == JointType::Fixed) {
      throw InputError(sc.file, line, key, "a prismatic or revolute joint", m.joint + " is fixed");
    }
    if (d.joints[j].mimic_of >= 0) {
      const std::string& source = d.joints[d.joints[j].mimic_of].name;
      throw InputError(sc.file, line, key, "a joint that mimics no other (give the motion to " + source + ")",
                       m.joint + " follows " + source + " by its <mimic> in " + sc.machine_file);
    }
    if (machine->joint_motion[j] || load_driven_spec[j]) {
      throw InputError(sc.file, line, key, "one motion per joint", m.joint + " has two");
    }
    if (m.profile.load_driven()) {
      // Follows a load: no prescribed motion, URDF limits are hard stops (machine_dynamics).
      load_driven_spec[j] = &m.profile;
      continue;
    }
    machine->joint_motion[j].emplace(m.profile);
    const SourceRef& at = m.profile.source;
    const std::string profile_key = at.key.empty() ? "motion." + std::to_string(i) + ".profile" : at.key;
    const int profile_line = at.line > 0 ? at.line : line;
    check_within_limits(sc, d.joints[j], *machine->joint_motion[j], profile_key, profile_line);
    for (const MachineJoint& follower : d.joints) {
      if (follower.mimic_of == j)
        check_within_limits(sc, follower, *machine->joint_motion[j], profile_key, profile_line,
                            &d.joints[j]);
    }
  }

  // A link moves when a driven joint lies on its chain to the root (joints are in topological
  // order: a child's joint comes after its parent's). The load-driven joints are known before
  // (MachineModel::driven), their laws and inertias are made after (the links they carry).
  for (std::size_t j = 0; j < d.joints.size(); ++j)
    if (load_driven_spec[j]) machine->joint_load[j].emplace();
  std::vector<int> carrier(links, -1);
  for (std::size_t j = 0; j < d.joints.size(); ++j) {
    const MachineJoint& joint = d.joints[j];
    carrier[joint.child_link] = machine->driven(j) ? static_cast<int>(j) : carrier[joint.parent_link];
  }
  for (std::size_t j = 0; j < d.joints.size(); ++j) {
    if (!load_driven_spec[j]) continue;
    std::vector<std::pair<int, int>> carried;  // (link, carrying joint: j or a mimic of j)
    for (std::size_t l = 0; l < links; ++l) {
      const int c = carrier[l];
      if (c == static_cast<int>(j) || (c >= 0 && d.joints[c].mimic_of == static_cast<int>(j)))
        carried.emplace_back(static_cast<int>(l), c);
    }
    machine->joint_load[j] = make_load_driven_joint(d, static_cast<int>(j), *load_driven_spec[j], carried);
  }
  for (std::size_t l = 0; l < links; ++l) {
    if (carrier[l] >= 0) {
      machine->moving_links.push_back(static_cast<int>(l));
      machine->moving_link_joint.push_back(carrier[l]);
    }
  }
  return machine;
}

bool any_contact_law(const Scenario& sc) {
  for (const auto& [name, m] : sc.materials) {
    if (!m.contact.empty()) return true;
  }
  return false;
}

}  // namespace

void attach_contacts_and_machine(const Scenario& sc, Model& model, State& state,
                                 std::vector<double>& contact_stiffness) {
  std::shared_ptr<MachineModel> machine;
  if (!sc.machine_file.empty()) machine = load_machine(sc);
  std::vector<std::string> link_materials;
  if (machine) {
    std::set<std::string> unique(machine->link_material.begin(), machine->link_material.end());
    link_materials.assign(unique.begin(), unique.end());
  }
  if (machine || any_contact_law(sc)) {
    auto matrix = std::make_shared<ContactMatrix>(sc, model, link_materials);
    if (machine) {
      for (const std::string& m : machine->link_material) {
        machine->link_partner.push_back(matrix->partner_index(m));
      }
    }
    contact_stiffness = matrix->max_contact_stiffness(model);
    model.contacts = std::move(matrix);
  }
  if (machine) {
    machine->joint_state(0.0, state.machine_position, state.machine_velocity);
    state.machine_force.assign(state.machine_position.size(), 0.0);
    model.machine = std::move(machine);
  }
}

}  // namespace stemsim
