#pragma once
// Strict, schema-style reading of a YAML tree (interface.md: "unknown keys are errors").
// A `YamlValue` is one node plus where it came from (file, line, dotted key); a `YamlMap` reads
// a mapping key by key and refuses keys the schema does not name. Every typed read checks the
// type and the range and throws `InputError(file, line, key, expected, got)` otherwise.
//
// yaml-cpp pitfall handled here: assigning one YAML::Node to another rewrites the tree, so the
// wrappers rebind with `reset()` and are safe to copy and assign.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/vec.hpp"
#include "scenario/scenario.hpp"

namespace stemsim {

/// File name used in messages about values that came from the command line (`--set`).
inline constexpr const char* kOverrideFile = "--set";

/// Dotted key paths replaced by `--set`; values under them are blamed on "--set".
class OverrideSet {
 public:
  void add(const std::string& path) { paths_.insert(path); }
  /// True if `path` was overridden itself or lies inside an overridden value.
  bool covers(const std::string& path) const;

 private:
  std::set<std::string> paths_;
};

/// Allowed interval of a number, with the phrase used in error messages.
struct Range {
  double lo = -1e308, hi = 1e308;
  bool lo_open = false, hi_open = false;
  bool has_lo = false, has_hi = false;

  static Range any() { return {}; }
  static Range positive() { return above(0.0); }
  static Range non_negative() { return at_least(0.0); }
  static Range above(double v);                  // (v, inf)
  static Range at_least(double v);               // [v, inf)
  static Range closed(double a, double b);       // [a, b]
  static Range half_open(double a, double b);    // [a, b)
  static Range open_closed(double a, double b);  // (a, b]

  bool contains(double x) const;
  std::string describe() const;  // "a number > 0", "a number in [0, 1)"
};

class YamlMap;

class YamlValue {
 public:
  YamlValue(YAML::Node node, std::string file, std::string key, const OverrideSet* overrides);
  YamlValue(const YamlValue& other);
  YamlValue& operator=(const YamlValue& other);

  const YAML::Node& node() const { return node_; }
  const std::string& key() const { return key_; }
  /// The file to blame: the document's file, or "--set" for overridden values.
  const std::string& file() const { return file_; }
  int line() const;  // 1-based, 0 if unknown
  SourceRef source() const { return {file_, line(), key_}; }
  bool from_override() const { return file_ == kOverrideFile; }

  bool is_map() const { return node_.IsMap(); }
  bool is_list() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  /// A short description of what is there, for "got ..." ("'abc'", "a list", "nothing").
  std::string describe() const;

  [[noreturn]] void fail(const std::string& expected) const;
  [[noreturn]] void fail(const std::string& expected, const std::string& got) const;

  double number(const Range& range = Range::any()) const;
  int integer(int lo, int hi) const;
  std::uint64_t unsigned_integer() const;
  bool boolean() const;
  std::string text() const;  // any plain or quoted scalar
  /// A scalar that must be one of `options`.
  std::string choice(std::initializer_list<std::string_view> options) const;
  Vec3 vec3() const;
  /// A non-zero 3-vector, returned normalised.
  Vec3 direction() const;
  std::vector<double> numbers(const Range& range, std::size_t min_count = 0) const;
  /// True if the scalar is exactly `word` (e.g. "auto").
  bool is_word(std::string_view word) const;

  std::vector<YamlValue> items() const;  // a list; each item keyed "<key>.<index>"
  YamlMap map() const;                   // a mapping

  YamlValue child(const YAML::Node& node, const std::string& sub_key) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string key_;
  const OverrideSet* overrides_;
};

/// A mapping read against a schema: `keys({...})` names the allowed keys, `required` and
/// `optional` fetch values. Duplicate and non-scalar keys are refused on construction.
class YamlMap {
 public:
  explicit YamlMap(const YamlValue& value);

  /// Refuses any key not in `allowed` (with a "did you mean" hint).
  void keys(std::initializer_list<std::string_view> allowed) const;
  void keys(const std::vector<std::string>& allowed) const;

  bool has(std::string_view key) const;
  YamlValue required(std::string_view key) const;
  std::optional<YamlValue> optional(std::string_view key) const;
  /// All entries in file order (for open maps such as `materials`).
  std::vector<std::pair<std::string, YamlValue>> entries() const;
  const YamlValue& self() const { return self_; }

  // Typed shortcuts: optional keys keep `fallback` when absent.
  double number(std::string_view key, const Range& range) const;
  double number_or(std::string_view key, const Range& range, double fallback) const;
  std::string text(std::string_view key) const;

 private:
  struct Entry {
    std::string key;
    YamlValue value;
    int key_line;
  };
  YamlValue self_;
  std::vector<Entry> entries_;
};

}  // namespace stemsim
