#pragma once
// Edits scalars of a YAML file in place: each scalar is found through yaml-cpp's node mark
// (its byte position, line and column in the source) and only its characters are replaced,
// so comments, order, flow/block style and every other byte of the file stay as written.
#include <filesystem>
#include <string>
#include <vector>

namespace stemsim {

struct ScalarEdit {
  std::vector<std::string> path;  // keys and list indices from the root: {"expect", "2", "value"}
  std::string new_text;           // replacement text (a plain scalar, e.g. "30.52")
};

struct ScalarChange {
  std::string old_text;
  int line = 0;    // 1-based
  int column = 0;  // 1-based
};

/// Applies `edits` to `text` (the content of `file`, named in messages). Throws InputError
/// naming file, line and key when a path does not lead to a scalar. `changes` receives the
/// old text and place of each edit, in edit order.
std::string edit_scalars(const std::string& text, const std::string& file,
                         const std::vector<ScalarEdit>& edits, std::vector<ScalarChange>& changes);

/// Reads `file`, applies the edits and writes it back atomically.
std::vector<ScalarChange> edit_yaml_file(const std::filesystem::path& file,
                                         const std::vector<ScalarEdit>& edits);

}  // namespace stemsim
