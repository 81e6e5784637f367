#pragma once
// `--set key.path=value` (interface.md, command line): replaces a value in the scenario tree
// before the schema read, so overridden values get the same validation as the file's.
//
// The path walks maps by key and lists by index (`stems.0.count`), and continues into a
// contact's `params:` file (`materials.wheat.contact.steel.loading.curve.k_e`). Levels may be
// left out when the rest of the path names exactly one value (`materials.wheat.contact.curve.k_e`
// if only one contact has a curve; `stems.count` with one stem group); the nearest matches win
// (the intact curve over the damaged one below `damage:`), several equally near are refused
// naming them. A last key that the map
// does not have yet is added (the schema read then refuses it if it is not a key of that map).
#include <string>
#include <vector>

#include "scenario/yaml_document.hpp"
#include "scenario/yaml_value.hpp"

namespace stemsim {

/// Applies every override in order. Records the full dotted path of each replaced value in
/// `applied`. A malformed override or a path that does not exist: InputError("--set", 0, path,
/// ...).
void apply_overrides(YamlDocument& scenario, ParamsDocuments& params,
                     const std::vector<std::string>& overrides, OverrideSet& applied);

}  // namespace stemsim
