#include "scenario/yaml_value.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "core/input_error.hpp"

namespace stemsim {

// ------------------------------------------------------------------ OverrideSet
bool OverrideSet::covers(const std::string& path) const {
  for (const auto& p : paths_) {
    if (path == p) return true;
    if (path.size() > p.size() && path.compare(0, p.size(), p) == 0 && path[p.size()] == '.')
      return true;
  }
  return false;
}

// ------------------------------------------------------------------ Range
Range Range::above(double v) { return {v, 1e308, true, false, true, false}; }
Range Range::at_least(double v) { return {v, 1e308, false, false, true, false}; }
Range Range::closed(double a, double b) { return {a, b, false, false, true, true}; }
Range Range::half_open(double a, double b) { return {a, b, false, true, true, true}; }
Range Range::open_closed(double a, double b) { return {a, b, true, false, true, true}; }

bool Range::contains(double x) const {
  if (has_lo && (lo_open ? !(x > lo) : !(x >= lo))) return false;
  if (has_hi && (hi_open ? !(x < hi) : !(x <= hi))) return false;
  return true;
}

std::string Range::describe() const {
  if (has_lo && has_hi)
    return fmt::format("a number in {}{}, {}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
  if (has_lo) return fmt::format("a number {} {}", lo_open ? ">" : ">=", lo);
  if (has_hi) return fmt::format("a number {} {}", hi_open ? "<" : "<=", hi);
  return "a number";
}

// ------------------------------------------------------------------ YamlValue
namespace {

std::string file_for(const std::string& file, const std::string& key, const OverrideSet* o) {
  return (o != nullptr && o->covers(key)) ? std::string(kOverrideFile) : file;
}

bool parse_double(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(out);
}

bool parse_int(std::string_view s, long long& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

}  // namespace

YamlValue::YamlValue(YAML::Node node, std::string file, std::string key,
                     const OverrideSet* overrides)
    : node_(std::move(node)),
      file_(file_for(file, key, overrides)),
      key_(std::move(key)),
      overrides_(overrides) {}

YamlValue::YamlValue(const YamlValue& other)
    : node_(other.node_), file_(other.file_), key_(other.key_), overrides_(other.overrides_) {}

YamlValue& YamlValue::operator=(const YamlValue& other) {
  node_.reset(other.node_);  // rebind; `node_ = ...` would overwrite the tree
  file_ = other.file_;
  key_ = other.key_;
  overrides_ = other.overrides_;
  return *this;
}

int YamlValue::line() const {
  if (from_override() || !node_.IsDefined()) return 0;
  return std::max(0, node_.Mark().line + 1);
}

std::string YamlValue::describe() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing";
  if (node_.IsMap()) return "a map";
  if (node_.IsSequence()) return fmt::format("a list of {}", node_.size());
  const std::string& s = node_.Scalar();
  return node_.Tag() == "!" ? fmt::format("the quoted text \"{}\"", s) : fmt::format("'{}'", s);
}

void YamlValue::fail(const std::string& expected) const { fail(expected, describe()); }

void YamlValue::fail(const std::string& expected, const std::string& got) const {
  throw InputError(file_, line(), key_, expected, got);
}

double YamlValue::number(const Range& range) const {
  double x = 0.0;
  if (!node_.IsScalar() || node_.Tag() == "!" || !parse_double(node_.Scalar(), x))
    fail(range.describe());
  if (!range.contains(x)) fail(range.describe());
  return x;
}

int YamlValue::integer(int lo, int hi) const {
  long long x = 0;
  const std::string expected = fmt::format("an integer in [{}, {}]", lo, hi);
  if (!node_.IsScalar() || node_.Tag() == "!" || !parse_int(node_.Scalar(), x)) fail(expected);
  if (x < lo || x > hi) fail(expected);
  return static_cast<int>(x);
}

std::uint64_t YamlValue::unsigned_integer() const {
  long long x = 0;
  const char* expected = "an integer >= 0";
  if (!node_.IsScalar() || node_.Tag() == "!" || !parse_int(node_.Scalar(), x) || x < 0)
    fail(expected);
  return static_cast<std::uint64_t>(x);
}

bool YamlValue::boolean() const {
  if (node_.IsScalar() && node_.Tag() != "!") {
    const std::string& s = node_.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  fail("true or false");
}

std::string YamlValue::text() const {
  if (!node_.IsScalar()) fail("a text");
  return node_.Scalar();
}

std::string YamlValue::choice(std::initializer_list<std::string_view> options) const {
  std::vector<std::string> names(options.begin(), options.end());
  std::string expected = "one of: " + join(names);
  if (!node_.IsScalar()) fail(expected);
  const std::string& s = node_.Scalar();
  if (std::find(names.begin(), names.end(), s) == names.end()) fail(expected);
  return s;
}

bool YamlValue::is_word(std::string_view word) const {
  return node_.IsScalar() && node_.Scalar() == word;
}

Vec3 YamlValue::vec3() const {
  if (!node_.IsSequence() || node_.size() != 3) fail("a list of 3 numbers [x, y, z]");
  Vec3 v;
  for (int i = 0; i < 3; ++i) v[i] = child(node_[i], std::to_string(i)).number();
  return v;
}

Vec3 YamlValue::direction() const {
  const Vec3 v = vec3();
  if (!(v.norm() > 0.0)) fail("a non-zero direction [x, y, z]");
  return v.normalized();
}

std::vector<double> YamlValue::numbers(const Range& range, std::size_t min_count) const {
  if (!node_.IsSequence() || node_.size() < min_count)
    fail(min_count > 0 ? fmt::format("a list of at least {} numbers", min_count)
                       : std::string("a list of numbers"));
  std::vector<double> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i)
    out.push_back(child(node_[i], std::to_string(i)).number(range));
  return out;
}

std::vector<YamlValue> YamlValue::items() const {
  if (!node_.IsSequence()) fail("a list");
  std::vector<YamlValue> out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(child(node_[i], std::to_string(i)));
  return out;
}

YamlMap YamlValue::map() const { return YamlMap(*this); }

YamlValue YamlValue::child(const YAML::Node& node, const std::string& sub_key) const {
  // Children of an overridden value are covered by the same override, so keeping file_ is right.
  std::string key = key_.empty() ? sub_key : key_ + "." + sub_key;
  return YamlValue(node, file_, std::move(key), overrides_);
}

// ------------------------------------------------------------------ YamlMap
YamlMap::YamlMap(const YamlValue& value) : self_(value) {
  if (!value.is_map()) value.fail("a map of key: value");
  for (auto it = value.node().begin(); it != value.node().end(); ++it) {
    const YAML::Node key_node = it->first;
    const YamlValue key_value = value.child(key_node, "?");
    if (!key_node.IsScalar()) key_value.fail("a plain key");
    const std::string key = key_node.Scalar();
    YamlValue v = value.child(it->second, key);
    const int key_line = key_value.from_override() ? 0 : key_value.line();
    for (const auto& e : entries_)
      if (e.key == key)
        throw InputError(v.file(), key_line, v.key(), "each key once",
                         fmt::format("a second '{}' (first on line {})", key, e.key_line));
    entries_.push_back({key, v, key_line});
  }
}

void YamlMap::keys(std::initializer_list<std::string_view> allowed) const {
  keys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void YamlMap::keys(const std::vector<std::string>& allowed) const {
  for (const auto& e : entries_) {
    if (std::find(allowed.begin(), allowed.end(), e.key) != allowed.end()) continue;
    std::string expected = "one of the keys: " + join(allowed);
    std::string got = fmt::format("the unknown key '{}'", e.key);
    for (const auto& a : allowed)
      if (edit_distance(a, e.key) <= std::max<std::size_t>(1, a.size() / 4)) {
        got += fmt::format(" (did you mean '{}'?)", a);
        break;
      }
    throw InputError(e.value.file(), e.value.from_override() ? 0 : e.key_line, e.value.key(),
                     expected, got);
  }
}

bool YamlMap::has(std::string_view key) const {
  return std::any_of(entries_.begin(), entries_.end(),
                     [&](const Entry& e) { return e.key == key; });
}

std::optional<YamlValue> YamlMap::optional(std::string_view key) const {
  for (const auto& e : entries_)
    if (e.key == key) return e.value;
  return std::nullopt;
}

YamlValue YamlMap::required(std::string_view key) const {
  if (auto v = optional(key)) return *v;
  const std::string full =
      self_.key().empty() ? std::string(key) : self_.key() + "." + std::string(key);
  throw InputError(self_.file(), self_.line(), full, "this required key", "nothing (key missing)");
}

std::vector<std::pair<std::string, YamlValue>> YamlMap::entries() const {
  std::vector<std::pair<std::string, YamlValue>> out;
  for (const auto& e : entries_) out.emplace_back(e.key, e.value);
  return out;
}

double YamlMap::number(std::string_view key, const Range& range) const {
  return required(key).number(range);
}

double YamlMap::number_or(std::string_view key, const Range& range, double fallback) const {
  const auto v = optional(key);
  return v ? v->number(range) : fallback;
}

std::string YamlMap::text(std::string_view key) const { return required(key).text(); }

}  // namespace stemsim
