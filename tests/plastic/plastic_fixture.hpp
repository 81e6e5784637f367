#pragma once
// Shared helpers of the plastic-law system tests (physics.md §2): scenario files, the
// plate-press load cell, and the contact laws compiled from the scenario (src/contact/).
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "contact/plastic_law.hpp"
#include "repo_paths.hpp"
#include "scenario/scenario.hpp"
#include "scenario/scenario_reader.hpp"
#include "sim/model_builder.hpp"
#include "sim/simulation.hpp"

namespace stemsim::test {

/// Built with STEMSIM_SANITIZE: the long plate runs are shortened (fewer cycles, larger mass
/// scaling); the precision checks they would lose are made in the normal build.
#ifdef PLASTIC_TESTS_SANITIZED
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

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

/// Where an unloading branch of the plate force returns to 0 (m of gap reduction), measured
/// from the branch itself: F^(1/n_u) is linear in Delta on the law's unloading branch
/// (physics.md §2, f_u ~ (d - d_p)^n_u with d = Delta / 2), so a straight-line fit of
/// F^(1/n_u) over the samples with F between 5% and 40% of the branch's peak, extrapolated to
/// F = 0, gives the gap reduction 2 d_p at which the elastic force vanishes.
/// Why not the first sample with F = 0: the contact damping c v (c = 2 zeta sqrt(k_t m) on the
/// tangent stiffness) pulls the force down while the plate opens, and near d_p the elastic part
/// falls like (d - d_p)^n_u but the damping only like (d - d_p)^(1/2), so the clamp "never
/// attractive" zeroes the force some 10-25 um of gap early at 5 mm/s, mass scaling 100.
/// In the fit range the damping is below 4% of the force.
class UnloadingZero {
 public:
  explicit UnloadingZero(double unload_exponent) : n_u_(unload_exponent) {}
  /// One sample on the opening branch whose peak force is `peak` (N).
  void add(double gap_reduction, double force, double peak) {
    if (force < 0.05 * peak || force > 0.4 * peak) return;
    const double y = std::pow(force, 1.0 / n_u_);
    ++n_;
    sx_ += gap_reduction;
    sy_ += y;
    sxx_ += gap_reduction * gap_reduction;
    sxy_ += gap_reduction * y;
  }
  int samples() const { return n_; }
  /// The extrapolated gap reduction at F = 0 (m); -1 without samples.
  double zero() const {
    if (n_ < 2) return -1.0;
    const double slope = (n_ * sxy_ - sx_ * sy_) / (n_ * sxx_ - sx_ * sx_);
    const double intercept = (sy_ - slope * sx_) / n_;
    return -intercept / slope;
  }

 private:
  double n_u_;
  int n_ = 0;
  double sx_ = 0.0, sy_ = 0.0, sxx_ = 0.0, sxy_ = 0.0;
};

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
