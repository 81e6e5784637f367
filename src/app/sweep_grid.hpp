#pragma once
// The parameter grid of `stemsim sweep`: `--grid key=v1,v2,...` axes (keys are `--set`
// paths), their combinations in a fixed order (the last axis varies fastest) and one folder
// name per combination made of its values.
#include <string>
#include <utility>
#include <vector>

namespace stemsim {

struct GridAxis {
  std::string key;                  // scenario key path, as for --set
  std::vector<std::string> values;  // as written on the command line
};

struct Combination {
  std::size_t index = 0;                                   // 0-based, --list / --index
  std::vector<std::pair<std::string, std::string>> values; // key -> value, axis order
  std::string folder;                                      // e.g. "k_e=2e7_duration=0.2"

  /// The `--set key=value` overrides of this combination.
  std::vector<std::string> overrides() const;
};

/// Parses "key=v1,v2,v3". Throws InputError (file "--grid") for a missing '=', an empty key
/// or value, or a repeated value.
GridAxis parse_grid_axis(const std::string& text);

/// All combinations; throws InputError when two axes have the same key.
std::vector<Combination> grid_combinations(const std::vector<GridAxis>& axes);

}  // namespace stemsim
