#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numeric>

#include "scenario/distribution_math.hpp"
#include "scenario/section_readers.hpp"

namespace stemsim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMinKeptMass = 1e-3;  // truncation must keep >= 0.1 % (rejection sampling)

/// The bound a range imposes (just inside an open bound), or +-inf.
double range_low(const Range& r) {
  if (!r.has_lo) return -kInf;
  return r.lo_open ? std::nextafter(r.lo, kInf) : r.lo;
}
double range_high(const Range& r) {
  if (!r.has_hi) return kInf;
  return r.hi_open ? std::nextafter(r.hi, -kInf) : r.hi;
}

/// Normal/lognormal: mean, sd and the optional truncation bounds min/max.
void read_bell(const YamlMap& m, const Range& range, Distribution& d) {
  const bool log = d.kind == Distribution::Kind::Lognormal;
  m.keys({"dist", "mean", "sd", "min", "max"});
  const Range mean_range = log ? Range::positive() : range;
  d.mean = m.number("mean", mean_range);
  if (log && !range.contains(d.mean)) m.required("mean").fail(range.describe());
  d.sd = m.number("sd", Range::non_negative());
  const auto min = m.optional("min");
  const auto max = m.optional("max");
  d.min = min ? min->number(range) : range_low(range);
  if (log && !min && !(range.has_lo && range.lo > 0.0)) d.min = 0.0;  // its natural support
  d.max = max ? max->number(range) : range_high(range);
  if (max && !(d.max > d.min)) max->fail(fmt::format("a number > min ({})", d.min));
  // A lognormal is positive anyway: it needs truncation only for bounds inside (0, inf).
  const double natural_low = log ? 0.0 : -kInf;
  d.truncated = d.min > natural_low || d.max < kInf;
  const double kept =
      log ? lognormal_mass(d.mean, d.sd, d.min, d.max) : normal_mass(d.mean, d.sd, d.min, d.max);
  if (kept < kMinKeptMass)
    m.self().fail(
        fmt::format("bounds [{}, {}] that keep at least 0.1% of the distribution", d.min, d.max),
        fmt::format("{:.3g}% kept", 100.0 * kept));
}

void read_uniform(const YamlMap& m, const Range& range, Distribution& d) {
  m.keys({"dist", "min", "max"});
  d.min = m.number("min", range);
  d.max = m.number("max", range);
  if (d.max < d.min) m.required("max").fail(fmt::format("a number >= min ({})", d.min));
}

void read_empirical(const YamlMap& m, const Range& range, Distribution& d) {
  m.keys({"dist", "values", "weights"});
  d.values = m.required("values").numbers(range, 1);
  if (const auto w = m.optional("weights")) {
    d.weights = w->numbers(Range::non_negative(), 1);
    if (d.weights.size() != d.values.size())
      w->fail(fmt::format("a list of {} weights (one per value)", d.values.size()));
    if (!(std::accumulate(d.weights.begin(), d.weights.end(), 0.0) > 0.0))
      w->fail("weights with a positive sum");
  }
}

}  // namespace

Distribution read_distribution(const YamlValue& value, const Range& range) {
  Distribution d;
  d.source = value.source();
  if (!value.is_map()) {
    if (!value.is_scalar())
      value.fail(range.describe() + " or {dist: normal|lognormal|uniform|empirical, ...}");
    d.value = value.number(range);
    return d;
  }
  const YamlMap m = value.map();
  const std::string kind =
      m.required("dist").choice({"normal", "lognormal", "uniform", "empirical"});
  if (kind == "normal") {
    d.kind = Distribution::Kind::Normal;
    read_bell(m, range, d);
  } else if (kind == "lognormal") {
    d.kind = Distribution::Kind::Lognormal;
    read_bell(m, range, d);
  } else if (kind == "uniform") {
    d.kind = Distribution::Kind::Uniform;
    read_uniform(m, range, d);
  } else {
    d.kind = Distribution::Kind::Empirical;
    read_empirical(m, range, d);
  }
  return d;
}

}  // namespace stemsim
