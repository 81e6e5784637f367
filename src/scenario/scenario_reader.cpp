#include "scenario/scenario_reader.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "core/content_hash.hpp"
#include "core/input_error.hpp"
#include "core/read_whole_file.hpp"
#include "scenario/overrides.hpp"
#include "scenario/section_readers.hpp"
#include "scenario/yaml_document.hpp"

namespace stemsim {

namespace {

std::map<std::string, std::string> read_packages(const YamlValue& value,
                                                 const std::filesystem::path& base_dir) {
  std::map<std::string, std::string> out;
  for (const auto& [name, folder] : value.map().entries()) {
    const std::filesystem::path p = resolve_path(folder, base_dir, false);
    std::error_code ec;
    if (!std::filesystem::is_directory(p, ec))
      folder.fail("an existing folder", fmt::format("'{}' (not found)", p.string()));
    out.emplace(name, p.string());
  }
  return out;
}

std::map<std::string, std::string> read_link_materials(const YamlValue& value) {
  std::map<std::string, std::string> out;
  for (const auto& [link, material] : value.map().entries()) {
    const std::string name = material.text();
    if (name.empty()) material.fail("a material name");
    out.emplace(link, name);
  }
  return out;
}

/// Smallest nominal outer diameter among the stem groups of each material (m).
std::map<std::string, double> smallest_diameters(const std::vector<StemGroupSpec>& stems) {
  std::map<std::string, double> out;
  for (const auto& g : stems) {
    const double d = g.outer_diameter.nominal();
    auto [it, inserted] = out.emplace(g.material, d);
    if (!inserted) it->second = std::min(it->second, d);
  }
  return out;
}

/// Hash of what the run depends on: the scenario tree after the overrides (without
/// output.checkpoint_every, which changes no result), the params files as overridden, the
/// machine's URDF and the motion tables, byte for byte.
std::string content_hash(const YamlDocument& doc, const ParamsDocuments& params, const Scenario& s) {
  YAML::Node root = YAML::Clone(doc.root);
  if (root.IsMap() && root["output"] && root["output"].IsMap()) root["output"].remove("checkpoint_every");
  ContentHash h;
  h.field(YAML::Dump(root));
  for (const auto& [key, params_doc] : params.documents()) h.field(key).field(YAML::Dump(params_doc.root));
  if (!s.machine_file.empty()) h.field(read_whole_file(s.machine_file));
  for (const MotionSpec& m : s.motion)
    if (!m.profile.table_file.empty()) h.field(read_whole_file(m.profile.table_file));
  return h.hex();
}

}  // namespace

Scenario read_scenario(const std::filesystem::path& file,
                       const std::vector<std::string>& overrides) {
  YamlDocument doc = load_yaml_document(file, file.string());
  ParamsDocuments params;
  OverrideSet applied;
  apply_overrides(doc, params, overrides, applied);

  const YamlValue root(doc.root, doc.file, "", &applied);
  const YamlMap top = root.map();
  top.keys({"name", "machine", "packages", "link_materials", "motion", "materials", "stems",
            "simulation", "output", "expect", "phases", "bulk", "feed"});

  Scenario s;
  s.file = std::filesystem::absolute(file).lexically_normal().string();
  s.name = top.text("name");
  if (s.name.empty()) top.required("name").fail("a scenario name");
  if (const auto v = top.optional("machine"))
    s.machine_file = resolve_path(*v, doc.dir, true).string();
  if (const auto v = top.optional("packages")) s.packages = read_packages(*v, doc.dir);
  if (const auto v = top.optional("link_materials")) s.link_materials = read_link_materials(*v);
  if (const auto v = top.optional("motion")) {
    if (s.machine_file.empty()) v->fail("no motion without a machine: (motion drives its joints)");
    for (const auto& item : v->items()) {
      MotionSpec m = read_motion(item, doc.dir);
      for (const auto& other : s.motion)
        if (other.joint == m.joint)
          item.fail(fmt::format("one motion per joint ('{}' is already driven on line {})", m.joint,
                                other.source.line));
      s.motion.push_back(std::move(m));
    }
  }

  // Stems are read before materials: a plastic curve's d_touch is checked against the
  // diameters of the stems that use it.
  ReadContext ctx{doc, params, applied, {}, {"steel"}, {}};
  const YamlValue materials = top.required("materials");
  const auto material_entries = materials.map().entries();
  if (material_entries.empty()) materials.fail("at least one material");
  for (const auto& [name, value] : material_entries) {
    ctx.material_names.insert(name);
    ctx.partner_names.insert(name);
  }
  for (const auto& [link, material] : s.link_materials) ctx.partner_names.insert(material);

  const YamlValue stems = top.required("stems");
  for (const auto& item : stems.items()) s.stems.push_back(read_stem_group(item, ctx));
  if (s.stems.empty()) stems.fail("at least one stem group");
  ctx.smallest_diameter = smallest_diameters(s.stems);

  for (const auto& [name, value] : material_entries)
    s.materials.emplace(name, read_material(name, value, ctx));

  if (const auto v = top.optional("phases")) s.phases = read_phases(*v);
  if (const auto v = top.optional("bulk")) {
    if (s.machine_file.empty()) v->fail("no bulk: without a machine (it measures on a machine link)");
    s.bulk = read_bulk(*v);
  }
  if (const auto v = top.optional("feed")) {
    if (!s.bulk) v->fail("a feed with a bulk: block naming the plunger link (strokes are measured on it)");
    s.feed = read_feed(*v, static_cast<int>(s.stems.size()));
    const bool driven = std::any_of(s.motion.begin(), s.motion.end(), [&](const MotionSpec& m) {
      return m.joint == s.feed->joint && m.profile.type == MotionProfileSpec::Type::Crank;
    });
    if (!driven)
      v->fail(fmt::format("a feed.joint driven by a crank profile under motion ('{}' is not)",
                          s.feed->joint));
  }
  s.simulation = read_simulation(top.required("simulation"), phases_total_time(s.phases));
  if (!s.phases.empty()) {
    double running = 0.0;
    for (const PhaseSpec& p : s.phases)
      if (p.motions_run) running += p.has_until ? p.max_time : p.duration;
    s.simulation.motion_duration = std::min(running, s.simulation.duration);
    if (s.simulation.motion_duration <= 0.0) s.simulation.motion_duration = 1e-300;  // never run
  }
  // A bulk run checks that it stays quasi-static (README "Quasi-static control").
  if (s.bulk && s.simulation.max_kinetic_to_elastic == 0.0) s.simulation.max_kinetic_to_elastic = 0.1;
  if (const auto v = top.optional("output")) s.output = read_output(*v);
  if (const auto v = top.optional("expect"))
    for (const auto& item : v->items()) s.expect.push_back(read_expect(item, doc.dir));
  s.content_hash = content_hash(doc, params, s);
  return s;
}

}  // namespace stemsim
