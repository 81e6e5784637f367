// `phases:` and `bulk:` (interface.md "Bulk, baler and restart"; README "Phases and bulk").
#include <fmt/format.h>

#include <set>

#include "scenario/section_readers.hpp"

namespace stemsim {

namespace {

PhaseSpec read_phase(const YamlValue& value) {
  const YamlMap m = value.map();
  m.keys({"name", "duration", "until", "motions", "global_damping"});
  PhaseSpec p;
  p.source = value.source();
  p.name = m.text("name");
  if (p.name.empty()) m.required("name").fail("a phase name, e.g. settle");
  if (m.has("duration") == m.has("until")) {
    value.fail("exactly one of duration (s) or until: {kinetic_to_elastic, max_time}",
               m.has("duration") ? "both" : "neither");
  }
  if (const auto until = m.optional("until")) {
    const YamlMap u = until->map();
    u.keys({"kinetic_to_elastic", "max_time", "min_time"});
    p.has_until = true;
    p.until_kinetic_to_elastic = u.number("kinetic_to_elastic", Range::positive());
    p.max_time = u.number("max_time", Range::positive());
    p.min_time = u.number_or("min_time", Range::half_open(0.0, p.max_time), 0.0);
    p.motions_run = false;
  } else {
    p.duration = m.number("duration", Range::positive());
  }
  p.global_damping = m.number_or("global_damping", Range::non_negative(), 0.0);
  if (const auto motions = m.optional("motions")) p.motions_run = motions->choice({"run", "hold"}) == "run";
  return p;
}

}  // namespace

std::vector<PhaseSpec> read_phases(const YamlValue& value) {
  std::vector<PhaseSpec> out;
  std::set<std::string> names;
  for (const YamlValue& item : value.items()) {
    PhaseSpec p = read_phase(item);
    if (!names.insert(p.name).second) {
      item.map().required("name").fail("a name not used by an earlier phase", "'" + p.name + "'");
    }
    out.push_back(std::move(p));
  }
  if (out.empty()) value.fail("a list of at least one phase, e.g. [{name: settle, until: ...}]");
  return out;
}

double phases_total_time(const std::vector<PhaseSpec>& phases) {
  double total = 0.0;
  for (const PhaseSpec& p : phases) total += p.has_until ? p.max_time : p.duration;
  return total;
}

BulkSpec read_bulk(const YamlValue& value) {
  const YamlMap m = value.map();
  m.keys({"link", "area", "height_at_zero"});
  BulkSpec b;
  b.source = value.source();
  b.link = m.text("link");
  if (b.link.empty()) m.required("link").fail("the name of the pressing link, e.g. plate");
  b.area = m.number("area", Range::positive());
  b.height_at_zero = m.number("height_at_zero", Range::positive());
  return b;
}

}  // namespace stemsim
