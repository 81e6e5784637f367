// Contact parameter block (interface.md "Contact parameter block"; physics.md §2).
#include <fmt/format.h>

#include "core/input_error.hpp"
#include "scenario/section_readers.hpp"

namespace stemsim {

namespace {

/// A measured curve: x strictly increasing from >= 0, y non-decreasing and >= 0, same length,
/// >= 2 points. Errors name the offending entry (`<key>.<index>`) and its line.
void read_monotone_table(const YamlMap& m, const char* x_key, const char* y_key,
                         std::vector<double>& xs, std::vector<double>& ys) {
  const YamlValue x = m.required(x_key);
  const YamlValue y = m.required(y_key);
  xs = x.numbers(Range::non_negative(), 2);
  ys = y.numbers(Range::non_negative(), 2);
  if (ys.size() != xs.size())
    y.fail(fmt::format("a list as long as {} ({} numbers)", x_key, xs.size()));
  for (std::size_t i = 1; i < xs.size(); ++i) {
    if (!(xs[i] > xs[i - 1]))
      x.items()[i].fail(fmt::format("{} strictly increasing (a table that is monotone)", x_key),
                        fmt::format("{} after {} at index {}", xs[i], xs[i - 1], i));
    if (ys[i] < ys[i - 1])
      y.items()[i].fail(fmt::format("{} non-decreasing (a table that is monotone)", y_key),
                        fmt::format("{} after {} at index {}", ys[i], ys[i - 1], i));
  }
}

/// Where the plastic-law readers put the parameters given as distributions, and which set
/// (intact or damaged) they are reading.
struct SampleSink {
  std::vector<SampledContactParameter>* sampled = nullptr;
  bool damaged_set = false;
};

/// A number, or a distribution drawn per stem (recorded in the sink; its mean returned).
double sampled_number(const YamlMap& m, const char* key, const Range& range,
                      std::optional<double> fallback, const SampleSink& sink,
                      SampledContactParameter::Field field) {
  if (!m.has(key) && fallback) return *fallback;
  const YamlValue v = m.required(key);
  if (!v.is_map()) return v.number(range);
  SampledContactParameter p;
  p.field = field;
  p.damaged_set = sink.damaged_set;
  p.distribution = read_distribution(v, range);
  sink.sampled->push_back(p);
  return p.distribution.nominal();
}

CurveSpec read_curve(const YamlValue& value, double smallest_diameter, const SampleSink& sink) {
  const YamlMap m = value.map();
  m.keys({"k_e", "f_y", "k_p", "d_touch", "k_d"});
  CurveSpec c;
  using F = SampledContactParameter::Field;
  c.k_e = sampled_number(m, "k_e", Range::positive(), std::nullopt, sink, F::K_e);
  c.f_y = sampled_number(m, "f_y", Range::positive(), std::nullopt, sink, F::F_y);
  c.k_p = sampled_number(m, "k_p", Range::non_negative(), 0.0, sink, F::K_p);
  c.d_touch = sampled_number(m, "d_touch", Range::non_negative(), 0.0, sink, F::D_touch);
  c.k_d = sampled_number(m, "k_d", Range::non_negative(), 0.0, sink, F::K_d);
  if (smallest_diameter > 0.0 && c.d_touch > smallest_diameter)
    m.required("d_touch").fail(
        fmt::format("a d_touch <= the smallest outer diameter of the stems using this "
                    "material ({} m)",
                    smallest_diameter));
  return c;
}

/// `loading`: exactly one of table / plate_test / curve; absent = derived from geometry.
LoadingSpec read_loading(const std::optional<YamlValue>& value, const SourceRef& block,
                         double smallest_diameter, const SampleSink& sink) {
  LoadingSpec l;
  if (!value) {
    l.form = LoadingSpec::Form::Derived;
    l.source = block;
    l.source.key += ".loading";
    return l;
  }
  const YamlMap m = value->map();
  m.keys({"table", "plate_test", "curve"});
  const int forms = m.has("table") + m.has("plate_test") + m.has("curve");
  if (forms != 1)
    value->fail("exactly one of table, plate_test, curve",
                forms == 0 ? std::string("none") : fmt::format("{} of them", forms));
  if (const auto t = m.optional("table")) {
    l.form = LoadingSpec::Form::Table;
    l.source = t->source();
    const YamlMap tm = t->map();
    tm.keys({"deformation", "force_per_length"});
    read_monotone_table(tm, "deformation", "force_per_length", l.deformation, l.force_per_length);
  } else if (const auto p = m.optional("plate_test")) {
    l.form = LoadingSpec::Form::PlateTest;
    l.source = p->source();
    const YamlMap pm = p->map();
    pm.keys({"gap_reduction", "force", "sample_length"});
    read_monotone_table(pm, "gap_reduction", "force", l.gap_reduction, l.force);
    l.sample_length = pm.number("sample_length", Range::positive());
  } else {
    const YamlValue c = m.required("curve");
    l.form = LoadingSpec::Form::Curve;
    l.source = c.source();
    l.curve = read_curve(c, smallest_diameter, sink);
  }
  return l;
}

PlasticitySpec read_plasticity(const std::optional<YamlValue>& value, const SourceRef& block,
                               const SampleSink& sink) {
  PlasticitySpec p;
  p.source = block;
  p.source.key += ".plasticity";
  if (!value) return p;
  p.source = value->source();
  const YamlMap m = value->map();
  m.keys({"elastic_limit", "lambda_p", "unload_exponent", "table"});
  using F = SampledContactParameter::Field;
  p.elastic_limit = sampled_number(m, "elastic_limit", Range::non_negative(), 0.0, sink, F::ElasticLimit);
  p.unload_exponent = sampled_number(m, "unload_exponent", Range::positive(), 1.0, sink, F::UnloadExponent);
  if (const auto t = m.optional("table")) {
    const YamlMap tm = t->map();
    tm.keys({"d_max", "d_p"});
    read_monotone_table(tm, "d_max", "d_p", p.table_d_max, p.table_d_p);
    for (std::size_t i = 0; i < p.table_d_p.size(); ++i)
      if (p.table_d_p[i] > p.table_d_max[i])
        tm.required("d_p").items()[i].fail(
            fmt::format("a residual deformation <= d_max ({})", p.table_d_max[i]));
    p.lambda_p = m.number_or("lambda_p", Range::half_open(0.0, 1.0), 0.0);
  } else {
    p.lambda_p = sampled_number(m, "lambda_p", Range::half_open(0.0, 1.0), std::nullopt, sink, F::LambdaP);
  }
  return p;
}

DampingSpec read_damping(const std::optional<YamlValue>& value) {
  DampingSpec d;
  if (!value) return d;
  const YamlMap m = value->map();
  m.keys({"restitution", "ratio"});
  if (m.has("restitution") == m.has("ratio")) value->fail("exactly one of restitution, ratio");
  if (const auto e = m.optional("restitution")) {
    d.kind = DampingSpec::Kind::Restitution;
    d.value = e->number(Range::open_closed(0.0, 1.0));
  } else {
    d.kind = DampingSpec::Kind::Ratio;
    d.value = m.number("ratio", Range::non_negative());
  }
  return d;
}

PlasticSetSpec read_plastic_set(const YamlMap& m, const SourceRef& block,
                                double smallest_diameter, const SampleSink& sink) {
  PlasticSetSpec s;
  s.loading = read_loading(m.optional("loading"), block, smallest_diameter, sink);
  s.plasticity = read_plasticity(m.optional("plasticity"), block, sink);
  return s;
}

void read_damage(const YamlValue& value, const PlasticSetSpec& intact, double smallest_diameter,
                 ContactSpec& c) {
  const YamlMap m = value.map();
  m.keys({"crack_deformation", "bending_factor", "damaged"});
  c.has_damage = true;
  c.crack_deformation = sampled_number(m, "crack_deformation", Range::positive(), std::nullopt,
                                       SampleSink{&c.sampled, false},
                                       SampledContactParameter::Field::CrackDeformation);
  c.bending_factor = m.number_or("bending_factor", Range::open_closed(0.0, 1.0), 1.0);
  if (const auto damaged = m.optional("damaged")) {
    // The damaged set: its own loading and/or plasticity; what it leaves out stays intact's.
    const YamlMap dm = damaged->map();
    dm.keys({"loading", "plasticity"});
    PlasticSetSpec set = intact;
    const SampleSink sink{&c.sampled, true};
    c.damaged_own_loading = dm.has("loading");
    c.damaged_own_plasticity = dm.has("plasticity");
    if (dm.has("loading"))
      set.loading = read_loading(dm.optional("loading"), damaged->source(), smallest_diameter, sink);
    if (dm.has("plasticity"))
      set.plasticity = read_plasticity(dm.optional("plasticity"), damaged->source(), sink);
    c.damaged = set;
  }
}

/// The block itself (inline, or the root of a params file). `entry_model` is the `model:` of
/// a `{params: ..., model: ...}` entry, which must agree with the file's.
ContactSpec read_block(const YamlValue& block, const std::optional<YamlValue>& entry_model,
                       double smallest_diameter) {
  const YamlMap m = block.map();
  ContactSpec c;
  c.source = block.source();
  const auto file_model = m.optional("model");
  if (!file_model && !entry_model) m.required("model");
  const YamlValue model_value = file_model ? *file_model : *entry_model;
  c.model = model_value.choice({"linear", "hertz", "plastic"});
  if (file_model && entry_model && entry_model->choice({"linear", "hertz", "plastic"}) != c.model)
    entry_model->fail(fmt::format("the model of the params file ({})", c.model));
  if (c.model == "plastic") {
    m.keys({"model", "loading", "plasticity", "damage", "damping"});
    c.intact = read_plastic_set(m, c.source, smallest_diameter, SampleSink{&c.sampled, false});
    if (const auto damage = m.optional("damage"))
      read_damage(*damage, c.intact, smallest_diameter, c);
  } else {
    m.keys({"model", "k", "damping"});
    c.k = m.number("k", Range::positive());
  }
  c.damping = read_damping(m.optional("damping"));
  return c;
}

}  // namespace

ContactSpec read_contact(const YamlValue& entry, ReadContext& ctx, double smallest_diameter) {
  const YamlMap m = entry.map();
  const auto params = m.optional("params");
  if (!params) return read_block(entry, std::nullopt, smallest_diameter);
  m.keys({"params", "model"});
  // The file's keys are named under the contact's own path; errors name the file and its lines.
  const YamlDocument& doc = ctx.params.get(entry.key(), *params, ctx.scenario.dir);
  const YamlValue block(doc.root, doc.file, entry.key(), &ctx.overrides);
  ContactSpec c = read_block(block, m.optional("model"), smallest_diameter);
  return c;
}

}  // namespace stemsim
