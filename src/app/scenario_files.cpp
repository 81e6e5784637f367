#include "app/scenario_files.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <set>

namespace stemsim {
namespace {

namespace fs = std::filesystem;

/// A folder holds scenarios and their parameter files: a scenario is a YAML map with `stems`.
bool looks_like_scenario(const fs::path& file) {
  try {
    const YAML::Node root = YAML::LoadFile(file.string());
    return root.IsMap() && root["stems"];
  } catch (const YAML::Exception&) {
    return true;  // let the scenario reader report the syntax error properly
  }
}

}  // namespace

void collect_scenarios(const fs::path& p, std::vector<fs::path>& out) {
  if (!fs::is_directory(p)) {
    out.push_back(p);
    return;
  }
  std::vector<fs::path> found;
  for (const auto& e : fs::recursive_directory_iterator(p)) {
    if (e.is_regular_file() && (e.path().extension() == ".yaml" || e.path().extension() == ".yml") &&
        looks_like_scenario(e.path())) {
      found.push_back(e.path());
    }
  }
  std::sort(found.begin(), found.end());
  out.insert(out.end(), found.begin(), found.end());
}

std::vector<fs::path> run_folder_names(const std::vector<fs::path>& roots,
                                       const std::vector<fs::path>& files) {
  std::vector<fs::path> names;
  std::set<std::string> used;
  for (const fs::path& f : files) {
    fs::path name = f.stem();
    for (const fs::path& root : roots) {
      if (!fs::is_directory(root)) continue;
      const fs::path rel = fs::relative(f, root);
      if (!rel.empty() && *rel.begin() != "..") {
        name = rel.parent_path() / rel.stem();
        break;
      }
    }
    std::string unique = name.string();
    for (int k = 2; used.count(unique) > 0; ++k) unique = name.string() + "-" + std::to_string(k);
    used.insert(unique);
    names.emplace_back(unique);
  }
  return names;
}

}  // namespace stemsim
