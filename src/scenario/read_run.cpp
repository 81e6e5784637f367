// Run settings: `simulation`, `output`, `expect` (interface.md; physics.md §5).
#include <fmt/format.h>

#include <limits>

#include "scenario/section_readers.hpp"

namespace stemsim {

namespace {
// An absent curve tolerance: that error is not bounded.
constexpr double kNoTolerance = std::numeric_limits<double>::infinity();
}  // namespace

SimulationSpec read_simulation(const YamlValue& value, double phases_total) {
  const YamlMap m = value.map();
  m.keys({"duration", "time_step", "safety_factor", "mass_scaling", "gravity", "global_damping",
          "seed", "history_stations", "max_kinetic_to_elastic"});
  SimulationSpec s;
  // With phases, a given duration caps the run; left out, the run lasts as long as they do.
  s.duration_given = phases_total <= 0.0 || m.has("duration");
  s.duration = s.duration_given ? m.number("duration", Range::positive()) : phases_total;
  // Left out, the step is `adaptive` (README "Time step"): it gives the fixed step's results on
  // every shipped scenario in a third to a seventh of the steps. `auto` is asked for by name.
  const auto dt = m.optional("time_step");
  if (!dt || dt->is_word("adaptive")) {
    s.adaptive_time_step = true;  // the first step and the fixed-step reference as auto
  } else if (!dt->is_word("auto")) {
    if (!dt->is_scalar()) dt->fail("auto, adaptive or a number > 0");
    s.auto_time_step = false;
    s.time_step = dt->number(Range::positive());
  }
  s.safety_factor = m.number_or("safety_factor", Range::open_closed(0.0, 1.0), s.safety_factor);
  s.mass_scaling = m.number_or("mass_scaling", Range::at_least(1.0), s.mass_scaling);
  if (const auto g = m.optional("gravity")) s.gravity = g->vec3();
  s.global_damping = m.number_or("global_damping", Range::non_negative(), 0.0);
  if (const auto seed = m.optional("seed")) s.seed = seed->unsigned_integer();
  if (const auto h = m.optional("history_stations")) s.history_stations = h->integer(1, SimulationSpec::kMaxHistoryStations);
  s.max_kinetic_to_elastic = m.number_or("max_kinetic_to_elastic", Range::positive(), 0.0);
  return s;
}

OutputSpec read_output(const YamlValue& value) {
  const YamlMap m = value.map();
  m.keys({"every", "vtk", "plots", "probes", "checkpoint_every"});
  OutputSpec o;
  o.every = m.number_or("every", Range::non_negative(), 0.0);
  o.checkpoint_every = m.number_or("checkpoint_every", Range::non_negative(), 0.0);
  if (const auto v = m.optional("vtk")) o.vtk = v->boolean();
  if (const auto v = m.optional("plots")) o.plots = v->boolean();
  if (const auto probes = m.optional("probes")) {
    for (const YamlValue& item : probes->items()) {
      const YamlMap pm = item.map();
      pm.keys({"name", "stem", "at"});
      ProbeSpec probe;
      probe.source = item.source();
      probe.name = pm.text("name");
      if (probe.name.empty()) pm.required("name").fail("a probe name, e.g. tip");
      if (const auto st = pm.optional("stem")) probe.stem = st->integer(0, 1 << 30);
      probe.at = pm.number("at", Range::closed(0.0, 1.0));
      o.probes.push_back(probe);
    }
  }
  return o;
}

ExpectSpec read_expect(const YamlValue& value, const std::filesystem::path& base_dir) {
  const YamlMap m = value.map();
  ExpectSpec e;
  e.source = value.source();
  if (m.has("curve")) {
    m.keys({"curve", "x", "reference", "rms_tol", "max_tol"});
    e.kind = ExpectSpec::Kind::Curve;
    e.curve = m.text("curve");
    e.x = m.text("x");
    if (e.curve.empty()) m.required("curve").fail("a sensors.csv column, e.g. top_plate.fz");
    if (e.x.empty()) m.required("x").fail("a sensors.csv column, e.g. time");
    // The reference may not exist yet: `regress --update` writes it.
    e.reference = resolve_path(m.required("reference"), base_dir, false).string();
    if (!m.has("rms_tol") && !m.has("max_tol")) value.fail("rms_tol and/or max_tol (> 0)");
    e.rms_tol = m.number_or("rms_tol", Range::positive(), kNoTolerance);
    e.max_tol = m.number_or("max_tol", Range::positive(), kNoTolerance);
    return e;
  }
  e.metric = m.text("metric");
  if (e.metric.empty()) m.required("metric").fail("a metric name, e.g. peak_force.top_plate");
  if (m.has("min") || m.has("max")) {
    m.keys({"metric", "min", "max"});
    e.kind = ExpectSpec::Kind::Range;
    if (const auto v = m.optional("min")) e.min = v->number();
    if (const auto v = m.optional("max")) e.max = v->number();
    if (e.min && e.max && *e.min > *e.max)
      m.required("max").fail(fmt::format("a number >= min ({})", *e.min));
    return e;
  }
  m.keys({"metric", "value", "rel_tol", "abs_tol"});
  e.value = m.number("value", Range::any());
  e.rel_tol = m.number_or("rel_tol", Range::non_negative(), 0.0);
  e.abs_tol = m.number_or("abs_tol", Range::non_negative(), 0.0);
  return e;
}

}  // namespace stemsim
