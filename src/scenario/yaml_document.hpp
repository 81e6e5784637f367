#pragma once
// Loading YAML files (scenario, contact parameter files) with errors that name the file and
// line, and resolving the file paths a document names (relative to that document).
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <string>

#include "scenario/yaml_value.hpp"

namespace stemsim {

struct YamlDocument {
  YAML::Node root;
  std::string file;           // as named in messages
  std::filesystem::path dir;  // absolute folder: base of the relative paths it names
};

/// Reads and parses `path`. Missing/unreadable: InputError(display, 0, "", "an existing readable
/// file"); syntax error: InputError(display, parser line, "", "valid YAML", parser message).
YamlDocument load_yaml_document(const std::filesystem::path& path, const std::string& display);

/// The absolute path a scalar names, relative to `base_dir` (or to the working folder for a
/// `--set` value). With `must_exist`, a missing file fails naming the key and its line.
std::filesystem::path resolve_path(const YamlValue& value, const std::filesystem::path& base_dir,
                                   bool must_exist);

/// Contact parameter files (`params:` under materials.<m>.contact.<partner>), loaded once and
/// shared by the `--set` pass and the schema read, keyed by the contact's dotted path.
class ParamsDocuments {
 public:
  /// `params` is the `params:` value found at `contact_key`; `base_dir` the folder it is relative
  /// to.
  YamlDocument& get(const std::string& contact_key, const YamlValue& params,
                    const std::filesystem::path& base_dir);
  /// Every file loaded so far, by contact key.
  const std::map<std::string, YamlDocument>& documents() const { return docs_; }

 private:
  std::map<std::string, YamlDocument> docs_;
};

}  // namespace stemsim
