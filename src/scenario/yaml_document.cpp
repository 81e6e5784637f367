#include "scenario/yaml_document.hpp"

#include <fstream>
#include <sstream>

#include "core/input_error.hpp"

namespace stemsim {

YamlDocument load_yaml_document(const std::filesystem::path& path, const std::string& display) {
  std::ifstream in(path);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(path, ec))
    throw InputError(display, 0, "", "an existing readable file");
  std::stringstream text;
  text << in.rdbuf();
  YamlDocument doc;
  doc.file = display;
  doc.dir = std::filesystem::absolute(path).lexically_normal().parent_path();
  try {
    doc.root = YAML::Load(text.str());
  } catch (const YAML::ParserException& e) {
    throw InputError(display, e.mark.line + 1, "", "valid YAML", e.msg);
  }
  return doc;
}

std::filesystem::path resolve_path(const YamlValue& value, const std::filesystem::path& base_dir,
                                   bool must_exist) {
  const std::string text = value.text();
  if (text.empty()) value.fail("a file path");
  std::filesystem::path p(text);
  if (p.is_relative()) p = (value.from_override() ? std::filesystem::current_path() : base_dir) / p;
  p = p.lexically_normal();
  if (must_exist) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec))
      value.fail("an existing readable file", "'" + p.string() + "' (not found)");
  }
  return p;
}

YamlDocument& ParamsDocuments::get(const std::string& contact_key, const YamlValue& params,
                                   const std::filesystem::path& base_dir) {
  const auto found = docs_.find(contact_key);
  if (found != docs_.end()) return found->second;
  const std::filesystem::path file = resolve_path(params, base_dir, true);
  return docs_.emplace(contact_key, load_yaml_document(file, file.string())).first->second;
}

}  // namespace stemsim
