#pragma once
// Where the source tree and its shipped files (machines/, meshes/, test data) are.
#include <filesystem>
#include <string>

namespace stemsim::test {

/// The repository's root folder.
std::filesystem::path source_dir();

/// `relative` (a repository path such as "machines/plate-press/plate-press.urdf") in it.
std::filesystem::path source_path(const std::string& relative);

}  // namespace stemsim::test
