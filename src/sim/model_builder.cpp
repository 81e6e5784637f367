#include "sim/model_builder.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <fmt/format.h>

#include "core/input_error.hpp"
#include "stems/history_nodes.hpp"
#include "contact_stage/contact_matrix.hpp"
#include "sim/integrator.hpp"
#include "sim/stable_time_step.hpp"
#include "stems/stem_builder.hpp"
#include "stems/stem_placement.hpp"
#include "contact_stage/contact_setup.hpp"
#include "feed/fed_charge.hpp"

namespace stemsim {

void index_joints(Model& model) {
  const std::size_t n = model.segments.size();
  std::vector<int> count(n + 1, 0);
  for (const JointParams& j : model.joints) {
    if (j.a >= 0) ++count[j.a + 1];
    if (j.b >= 0) ++count[j.b + 1];
  }
  model.joint_offsets.assign(n + 1, 0);
  for (std::size_t s = 0; s < n; ++s) model.joint_offsets[s + 1] = model.joint_offsets[s] + count[s + 1];
  model.joint_entries.assign(model.joint_offsets[n], 0);
  std::vector<int> fill(model.joint_offsets.begin(), model.joint_offsets.end() - 1);
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const JointParams& joint = model.joints[j];
    if (joint.a >= 0) model.joint_entries[fill[joint.a]++] = static_cast<int>(2 * j);
    if (joint.b >= 0) model.joint_entries[fill[joint.b]++] = static_cast<int>(2 * j + 1);
  }
}

namespace {

/// History nodes per segment so that the node spacing is at most a quarter of
/// the smallest nominal outer radius (a crossing chord spans several nodes: README "Contact
/// laws"), at least 4, at most kMaxHistoryNodes.
int automatic_history_nodes(const Scenario& sc) {
  constexpr double kNodeSpacingPerRadius = 0.25;
  int k = 4;
  for (const StemGroupSpec& g : sc.stems) {
    const double radius = 0.5 * g.outer_diameter.nominal();
    const double segment = g.length.nominal() / std::max(g.segments, 1);
    if (!(radius > 0.0) || !(segment > 0.0)) continue;
    k = std::max(k, static_cast<int>(std::ceil(segment / (kNodeSpacingPerRadius * radius) - 1e-9)));
  }
  return std::min(k, kMaxHistoryNodes);
}

/// Stems of one fed charge, appended after the groups' stems (free: no supports or loads).
void append_charge(const Scenario& sc, const FedCharge& charge,
                   const std::map<std::string, int>& material_index, Model& model, State& state) {
  StemGroupSpec group = sc.stems[sc.feed->group];
  group.initial_velocity = sc.feed->velocity;
  group.initial_angular_velocity = Vec3::Zero();
  const MaterialSpec& material = sc.materials.at(group.material);
  for (std::size_t k = 0; k < charge.props.size(); ++k)
    append_stem(group, sc.feed->group, material_index.at(group.material), material,
                charge.props[k], charge.poses[k], model, state);
}

/// Charges a run can get: one per crank revolution of its motion time, and one more.
int most_charges(const Scenario& sc) {
  for (const MotionSpec& m : sc.motion) {
    if (m.joint != sc.feed->joint) continue;
    return static_cast<int>(std::ceil(sc.simulation.motion_end() * m.profile.rpm / 60.0 - 1e-9)) + 1;
  }
  return 0;
}

/// The model and its start state, without the time step.
BuiltScenario build_model(const Scenario& sc, std::span<const FedCharge> charges) {
  BuiltScenario built;
  built.model = std::make_shared<Model>();
  Model& model = *built.model;
  State& state = built.state;
  model.name = sc.name;
  model.stations_per_segment = sc.simulation.history_stations > 0
                                   ? sc.simulation.history_stations
                                   : automatic_history_nodes(sc);
  model.duration = sc.simulation.duration;
  model.gravity = sc.simulation.gravity;
  model.global_damping = sc.simulation.global_damping;
  model.mass_scaling = sc.simulation.mass_scaling;
  model.seed = sc.simulation.seed;
  model.output_every = sc.output.every > 0.0 ? sc.output.every : sc.simulation.duration / 100.0;

  std::map<std::string, int> material_index;
  for (const auto& [name, spec] : sc.materials) {
    material_index[name] = static_cast<int>(model.materials.size());
    model.materials.push_back(MaterialInfo{spec, 1.0});
  }

  std::mt19937_64 rng(sc.simulation.seed);
  std::vector<PlacedStem> placed;
  for (std::size_t g = 0; g < sc.stems.size(); ++g) {
    const StemGroupSpec& group = sc.stems[g];
    const auto it = material_index.find(group.material);
    if (it == material_index.end()) {
      throw InputError(group.source.file, group.source.line, group.source.key + ".material",
                       "the name of a material defined under materials", group.material);
    }
    const MaterialSpec& material = sc.materials.at(group.material);
    std::vector<StemProperties> props(group.count);
    std::vector<StemPose> poses(group.count);
    std::vector<Vec3> centres(group.count);
    for (int k = 0; k < group.count; ++k) {
      props[k] = sample_stem(group, rng);
      poses[k] = place_stem(group.placement, k, props[k], group.curvature_direction, placed, rng);
      centres[k] = poses[k].start + 0.5 * props[k].length * poses[k].direction.normalized();
    }
    // A random fill is numbered along a space-filling curve (neighbours in space are
    // neighbours in memory); a line keeps its order.
    std::vector<int> order(group.count);
    std::iota(order.begin(), order.end(), 0);
    if (group.placement.type == PlacementSpec::Type::Fill)
      order = morton_order(centres, group.placement.region);
    for (const int k : order) {
      const int stem = append_stem(group, static_cast<int>(g), it->second, material, props[k],
                                   poses[k], model, state);
      for (const SupportSpec& s : group.supports) append_support(s, stem, material, model, state);
      for (const PointLoadSpec& l : group.loads) append_point_load(l, stem, model);
    }
  }
  for (const FedCharge& charge : charges) append_charge(sc, charge, material_index, model, state);
  index_joints(model);
  state.joint_buckled.assign(model.joints.size(), 0);
  angular_momentum_from_velocity(model, state);

  // Contacts and machine (later capabilities) add their parts and their stiffness.
  std::vector<double> contact_stiffness(model.segments.size(), 0.0);
  attach_contacts_and_machine(sc, model, state, contact_stiffness);

  model.time_step_limit = critical_time_step(model, contact_stiffness);
  if (sc.simulation.adaptive_time_step) {
    StepBounds& b = model.step_bounds;
    model.adaptive_time_step = true;
    b.joint_lambda = joint_lambda(model);
    b.mobility = contact_mobility(model);
    const std::vector<double> touch =
        model.contacts ? model.contacts->touch_stiffness(model) : std::vector<double>(model.segments.size(), 0.0);
    b.touch_lambda.resize(model.segments.size());
    // A transverse contact beginning against another segment as mobile as this one (2 x its
    // mobility), or a free end's end contact beginning (its own bound).
    const std::vector<double> end = end_contact_lambda(model, touch);
    for (std::size_t s = 0; s < touch.size(); ++s)
      b.touch_lambda[s] = std::max(2.0 * touch[s] * b.mobility[s], end[s]);
    b.machine_limit = machine_time_step_limit(model);
    b.safety_factor = sc.simulation.safety_factor;
  }
  return built;
}

}  // namespace

BuiltScenario build_scenario(const Scenario& sc, std::span<const FedCharge> charges) {
  BuiltScenario built = build_model(sc, charges);
  Model& model = *built.model;
  if (sc.feed && !sc.simulation.adaptive_time_step) {
    // One time step for the whole run, whatever has been fed: the stable limit of the model
    // with every charge the run can get (their properties; where they lie does not matter).
    std::vector<FedCharge> all;
    for (int n = 0; n < most_charges(sc); ++n) all.push_back(charge_properties(sc, n));
    model.time_step_limit = std::min(model.time_step_limit, build_model(sc, all).model->time_step_limit);
  }
  const double limit = model.time_step_limit;
  if (sc.simulation.auto_time_step) {
    model.time_step = std::isfinite(limit) ? sc.simulation.safety_factor * limit
                                           : sc.simulation.duration / 1000.0;
  } else {
    if (sc.simulation.time_step > limit) {
      throw InputError(sc.file, sc.line_of("simulation.time_step"), "simulation.time_step",
                       fmt::format("a time step at most the stable limit {:.4g} s (auto would "
                                   "use {:.4g} s)",
                                   limit, sc.simulation.safety_factor * limit),
                       fmt::format("{:.4g} s", sc.simulation.time_step));
    }
    model.time_step = sc.simulation.time_step;
  }
  return built;
}

}  // namespace stemsim
