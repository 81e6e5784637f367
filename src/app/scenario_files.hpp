#pragma once
// Which YAML files under a folder are scenarios (a map with `stems`), for `stemsim regress`.
#include <filesystem>
#include <vector>

namespace stemsim {

/// Scenario files under `path` (a folder, searched recursively, sorted), or `path` itself.
void collect_scenarios(const std::filesystem::path& path, std::vector<std::filesystem::path>& out);

/// Output folder names for `files`, one per file, unique: the path below the folder it was
/// found in without its extension ("plate-press/single-stem-plate"), or the file stem.
std::vector<std::filesystem::path> run_folder_names(const std::vector<std::filesystem::path>& roots,
                                                    const std::vector<std::filesystem::path>& files);

}  // namespace stemsim
