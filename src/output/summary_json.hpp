#pragma once
// summary.json (interface.md "Outputs"): what a run did, how fast, its energy balance, the
// per-link peak forces and every `expect` result. Plain struct in, pretty JSON out.
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace stemsim {

/// Energy bookkeeping at the end of the run (physics.md, energy), all in J.
struct EnergySummary {
  double kinetic = 0.0;        // J
  double elastic = 0.0;        // J, bonds + contacts
  double damping = 0.0;        // J, dissipated by viscous damping (contact, joint, global)
  double friction = 0.0;       // J, dissipated by friction
  double plastic = 0.0;        // J, dissipated by plastic crushing
  double fracture = 0.0;       // J, bending energy released by damage and buckling
  double external_work = 0.0;  // J, done by machines, loads and gravity on the stems
  double balance_error = 0.0;  // relative: |E_in - E_stored - E_dissipated| / max(E)
};

/// One checked expectation (`expect:` block of a scenario).
struct ExpectResult {
  std::string metric;           // dotted key into the summary, e.g. "peak_force.top_plate"
  std::optional<double> value;  // what the run gave; nullopt = metric missing in the summary
  double expected = 0.0;
  double rel_tol = 0.0;
  double abs_tol = 0.0;
  bool passed = false;
};

struct Summary {
  std::string scenario;                   // scenario name
  std::string version = STEMSIM_VERSION;  // program version
  double time_step = 0.0;                 // s, used (adaptive: the mean step)
  double time_step_limit = 0.0;           // s, estimated stable limit (of the laws' stiffest state)
  std::string time_step_mode = "auto";    // auto | fixed | adaptive
  double time_step_min = 0.0, time_step_max = 0.0;  // s, shortest and longest step taken
  long long steps = 0;
  double simulated_time = 0.0;  // s
  double wall_time = 0.0;       // s
  long long segments = 0;       // number of stem segments
  int threads = 1;
  EnergySummary energy;
  std::map<std::string, double> peak_force;  // link -> N, along its joint axis
  std::map<std::string, double> stage_time;  // stage -> s of wall time
  double damaged_length_fraction = 0.0;      // damaged stem length / total stem length
  std::optional<double> bulk_density;        // kg/m^3 in the fill region, if there is one
  double mass_scaling = 1.0;                 // density factor used
  double kinetic_to_elastic_ratio = 0.0;     // quasi-static check (physics.md, mass scaling)
  std::vector<ExpectResult> expect;
  nlohmann::json extra = nlohmann::json::object();  // scenario-specific results
};

/// The JSON document. Derived keys: `segment_steps_per_second` = segments * steps / wall_time
/// (0 when wall_time <= 0), `plastic_work` = energy.dissipated.plastic. `bulk_density` is
/// present only when set; non-finite numbers become null.
nlohmann::json summary_to_json(const Summary& summary);

/// Writes the JSON pretty-printed (2 spaces) atomically; throws naming the path on failure.
void write_summary(const std::filesystem::path& path, const nlohmann::json& summary);
void write_summary(const std::filesystem::path& path, const Summary& summary);

/// The number at a dotted key ("peak_force.top_plate", "energy.dissipated.plastic",
/// "extra.tip_deflection", "expect.0.value"); keys that themselves contain dots are matched
/// too. Booleans give 0/1. nullopt when the key is missing or not a number.
std::optional<double> summary_metric(const nlohmann::json& summary, const std::string& dotted);

/// Looks `metric` up in `summary` and compares with `expected`: passes when the metric exists,
/// is finite and |value - expected| <= max(abs_tol, rel_tol * |expected|).
ExpectResult evaluate_expectation(const nlohmann::json& summary, const std::string& metric,
                                  double expected, double rel_tol, double abs_tol);

}  // namespace stemsim
