#pragma once
// Shared helpers of the plastic-law system tests (physics.md §2): scenario files, the
// plate-press load cell, and the contact laws compiled from the scenario (src/contact/).
#include <filesystem>
#include <string>
#include <vector>

#include "contact/plastic_law.hpp"
#include "scenario/scenario.hpp"
#include "scenario/scenario_reader.hpp"
#include "sim/model_builder.hpp"
#include "sim/simulation.hpp"

namespace stemsim::test {

inline std::filesystem::path source_path(const std::string& relative) {
  return std::filesystem::path(STEMSIM_SOURCE_DIR) / relative;
}

/// A scenario of tests/plastic/data (or any repository path) with `--set` overrides.
inline Scenario load_scenario(const std::string& relative,
                              const std::vector<std::string>& overrides = {}) {
  return read_scenario(source_path(relative), overrides);
}

/// The plastic law the scenario gives `material` against `partner`, built for the section
/// of the scenario's first stem group (independently of the solver's material matrix).
inline PlasticLaw scenario_law(const Scenario& sc, const std::string& material,
                               const std::string& partner, int group = 0) {
  const MaterialSpec& m = sc.materials.at(material);
  const StemGroupSpec& g = sc.stems.at(group);
  const StemSection section{g.outer_diameter.nominal(), g.wall_thickness.nominal()};
  return PlasticLaw(m.contact.at(partner), section, m);
}

/// One step of a plate test: the top plate's gap reduction and the force the stems push it
/// with (load cell, +z = pushing the plate open).
struct PlateSample {
  double time = 0.0;           // s
  double gap_reduction = 0.0;  // m, -position of top_plate_slide
  double closing_speed = 0.0;  // m/s, d(gap_reduction)/dt
  double force = 0.0;          // N
};

inline PlateSample plate_sample(const Simulation& sim) {
  PlateSample s;
  s.time = sim.state().time;
  s.gap_reduction = -sim.state().machine_position.at(0);
  s.closing_speed = -sim.state().machine_velocity.at(0);
  s.force = sim.link_loads().at(0).force.z();
  return s;
}

/// Sum of the contact, joint and body forces on the segments of one stem (N), as computed
/// for the current state.
inline Vec3 stem_force(const Simulation& sim, int stem) {
  const StemInfo& info = sim.model().stems.at(stem);
  Vec3 f = Vec3::Zero();
  for (int i = 0; i < info.segment_count; ++i) f += sim.state().force[info.first_segment + i];
  return f;
}

/// Rigidly moves one stem of a state (positions and orientations), keeping velocities.
inline void place_stem_rigidly(const Model& model, State& state, int stem, const Quat& rotation,
                               const Vec3& translation) {
  const StemInfo& info = model.stems.at(stem);
  for (int i = 0; i < info.segment_count; ++i) {
    const int s = info.first_segment + i;
    state.position[s] = rotation * state.position[s] + translation;
    state.orientation[s] = (rotation * state.orientation[s]).normalized();
  }
}

/// Stations of a stem: [first, last).
inline std::pair<int, int> stem_stations(const Model& model, int stem) {
  const StemInfo& info = model.stems.at(stem);
  const int k = model.stations_per_segment;
  return {info.first_segment * k, (info.first_segment + info.segment_count) * k};
}

}  // namespace stemsim::test
