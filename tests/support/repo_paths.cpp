#include "repo_paths.hpp"

namespace stemsim::test {

std::filesystem::path source_dir() { return STEMSIM_SOURCE_DIR; }

std::filesystem::path source_path(const std::string& relative) { return source_dir() / relative; }

}  // namespace stemsim::test
