#include "sim/model_builder.hpp"

#include <cmath>
#include <numeric>
#include <fmt/format.h>

#include "core/input_error.hpp"
#include "stems/history_nodes.hpp"
#include "sim/integrator.hpp"
#include "sim/stable_time_step.hpp"
#include "stems/stem_builder.hpp"
#include "stems/stem_placement.hpp"
#include "contact_stage/contact_setup.hpp"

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

StemProperties sample_stem(const StemGroupSpec& g, std::mt19937_64& rng) {
  StemProperties p;
  p.length = g.length.sample(rng);
  p.outer_diameter = g.outer_diameter.sample(rng);
  p.wall_thickness = g.wall_thickness.sample(rng);
  p.curvature = g.curvature.sample(rng);
  p.taper = g.taper.sample(rng);
  p.segments = g.segments;
  return p;
}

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

}  // namespace

BuiltScenario build_scenario(const Scenario& sc) {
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
  index_joints(model);
  state.joint_buckled.assign(model.joints.size(), 0);
  angular_momentum_from_velocity(model, state);

  // Contacts and machine (later capabilities) add their parts and their stiffness.
  std::vector<double> contact_stiffness(model.segments.size(), 0.0);
  attach_contacts_and_machine(sc, model, state, contact_stiffness);

  model.time_step_limit = critical_time_step(model, contact_stiffness);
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
