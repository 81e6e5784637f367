#pragma once
// One reader per scenario section (interface.md). Each reads its YAML value against the
// schema with `YamlMap`/`YamlValue` and returns the plain spec structs of scenario.hpp.
// Internal to the scenario module; the public entry point is scenario_reader.hpp.
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "scenario/scenario.hpp"
#include "scenario/yaml_document.hpp"
#include "scenario/yaml_value.hpp"

namespace stemsim {

/// What the section readers share while reading one scenario.
struct ReadContext {
  const YamlDocument& scenario;
  ParamsDocuments& params;
  const OverrideSet& overrides;
  std::set<std::string> material_names;  // keys of `materials`
  std::set<std::string> partner_names;   // materials, link materials and "steel"
  std::map<std::string, double>
      smallest_diameter;  // material -> smallest nominal D of its stems, m
};

/// A number or `{dist: normal|lognormal|uniform|empirical, ...}` whose values lie in `range`.
/// A normal (or lognormal) is truncated to `range` automatically when it could leave it.
Distribution read_distribution(const YamlValue& value, const Range& range);

/// `materials.<name>`; contact and friction partners must be in ctx.partner_names.
MaterialSpec read_material(const std::string& name, const YamlValue& value, ReadContext& ctx);

/// `materials.<m>.contact.<partner>`: an inline block or `{params: file, model: ...}`.
/// `smallest_diameter` (m, 0 = no stems) bounds a plastic curve's d_touch.
ContactSpec read_contact(const YamlValue& entry, ReadContext& ctx, double smallest_diameter);

/// `stems.<i>`; the material must be in ctx.material_names.
StemGroupSpec read_stem_group(const YamlValue& value, const ReadContext& ctx);

/// `motion.<i>`: {joint, profile}; table files are relative to `base_dir`.
MotionSpec read_motion(const YamlValue& value, const std::filesystem::path& base_dir);

/// Reads a CSV of time (s), position (m or rad) rows, optional header; times strictly increasing.
void read_motion_table(const std::filesystem::path& csv, MotionProfileSpec& profile);

/// `simulation`; `duration` may be left out when `phases_total` > 0 (s, the phases' longest run).
SimulationSpec read_simulation(const YamlValue& value, double phases_total = 0.0);
/// `phases`: a non-empty list, unique names, each with `duration` or `until`.
std::vector<PhaseSpec> read_phases(const YamlValue& value);
/// Sum of the phases' durations and max_times (s).
double phases_total_time(const std::vector<PhaseSpec>& phases);
/// `bulk`: {link, area, height_at_zero}.
BulkSpec read_bulk(const YamlValue& value);
/// `feed`: {joint, stems: {group, count}, region: {box}, orientation, direction, velocity};
/// the group must be one of the `group_count` stem groups.
FeedSpec read_feed(const YamlValue& value, int group_count);
/// `[[x0, y0, z0], [x1, y1, z1]]` with the second corner above the first.
Box read_box(const YamlValue& value);
OutputSpec read_output(const YamlValue& value);
/// `expect.<i>`: a value, a [min, max] range or a golden curve (reference relative to base_dir).
ExpectSpec read_expect(const YamlValue& value, const std::filesystem::path& base_dir);

}  // namespace stemsim
