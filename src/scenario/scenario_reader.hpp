#pragma once
// Reading a scenario file (interface.md "Scenario file") into the structs of scenario.hpp.
#include <filesystem>
#include <string>
#include <vector>

#include "scenario/scenario.hpp"

namespace stemsim {

/// Reads `file` strictly: unknown keys, wrong types, missing required keys, out-of-range values
/// and inconsistent cross-references throw InputError(file, line, dotted.key, expected, got).
/// `overrides` are `key.path=value` strings (CLI `--set`), applied to the YAML tree before the
/// schema read, so they are validated the same way (errors name "--set" as the file).
/// Files the scenario names (machine, packages, contact `params:`, motion tables) are relative
/// to the file naming them and stored as absolute paths; params files and tables are read here.
Scenario read_scenario(const std::filesystem::path& file,
                       const std::vector<std::string>& overrides = {});

}  // namespace stemsim
