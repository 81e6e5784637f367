#include "app/yaml_inplace_edit.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/input_error.hpp"

namespace stemsim {
namespace {

std::string dotted(const std::vector<std::string>& path) {
  std::string out;
  for (const auto& p : path) out += (out.empty() ? "" : ".") + p;
  return out;
}

// The child of a map (by key) or a list (by decimal index); an undefined node if none. Returned
// by value and never assigned: assigning yaml-cpp nodes rewrites the tree.
YAML::Node child_of(const YAML::Node& parent, const std::string& key) {
  if (parent.IsSequence()) {
    const std::size_t i = std::stoul(key);
    if (i < parent.size()) return parent[i];
  } else if (parent.IsMap()) {
    return parent[key];
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

std::vector<YAML::Node> walk(const YAML::Node& root, const std::vector<std::string>& path,
                             const std::string& file) {
  std::vector<YAML::Node> chain{root};
  for (const std::string& key : path) {
    const YAML::Node child = child_of(chain.back(), key);
    if (!child.IsDefined()) {
      throw InputError(file, chain.back().Mark().line + 1, dotted(path), "a key to update",
                       "nothing there");
    }
    chain.push_back(child);
  }
  return chain;
}

// The end of the scalar that starts at `begin`: the closing quote of a quoted scalar, or the
// first character that ends a plain scalar in block or flow context.
std::size_t scalar_end(const std::string& text, std::size_t begin) {
  const char q = text[begin];
  if (q == '"' || q == '\'') {
    for (std::size_t i = begin + 1; i < text.size(); ++i) {
      if (q == '"' && text[i] == '\\') {
        ++i;
      } else if (text[i] == q) {
        if (q == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
          ++i;
        } else {
          return i + 1;
        }
      }
    }
    return text.size();
  }
  std::size_t i = begin;
  while (i < text.size() && text[i] != '\n' && text[i] != '\r' && text[i] != ',' &&
         text[i] != '}' && text[i] != ']' && !(text[i] == '#' && i > begin && text[i - 1] == ' ')) {
    ++i;
  }
  while (i > begin && (text[i - 1] == ' ' || text[i - 1] == '\t')) --i;
  return i;
}

}  // namespace

std::string edit_scalars(const std::string& text, const std::string& file,
                         const std::vector<ScalarEdit>& edits, std::vector<ScalarChange>& changes) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line + 1, "", "valid YAML", e.msg);
  }
  struct Span {
    std::size_t begin, end;
    std::string replacement;
  };
  std::vector<Span> spans;
  changes.clear();
  for (const ScalarEdit& edit : edits) {
    const std::vector<YAML::Node> chain = walk(root, edit.path, file);
    const YAML::Node& node = chain.back();
    const YAML::Mark mark = node.Mark();
    if (!node.IsScalar() || mark.pos < 0 || static_cast<std::size_t>(mark.pos) >= text.size()) {
      throw InputError(file, mark.line + 1, dotted(edit.path), "a scalar to update",
                       "a list or map");
    }
    const std::size_t begin = static_cast<std::size_t>(mark.pos);
    const std::size_t end = scalar_end(text, begin);
    const std::string old = text.substr(begin, end - begin);
    // The span must parse back to the node's value, or the mark did not point at it.
    const YAML::Node check = YAML::Load(old);
    if (!check.IsScalar() || check.Scalar() != node.Scalar()) {
      throw InputError(file, mark.line + 1, dotted(edit.path),
                       "a one-line scalar to edit in place", "'" + old + "'");
    }
    spans.push_back({begin, end, edit.new_text});
    changes.push_back({old, mark.line + 1, mark.column + 1});
  }
  std::vector<std::size_t> order(spans.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return spans[a].begin > spans[b].begin; });
  std::string out = text;
  for (std::size_t k : order) {
    out.replace(spans[k].begin, spans[k].end - spans[k].begin, spans[k].replacement);
  }
  return out;
}

std::vector<ScalarChange> edit_yaml_file(const std::filesystem::path& file,
                                         const std::vector<ScalarEdit>& edits) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "", "a readable YAML file", "not found");
  std::stringstream ss;
  ss << in.rdbuf();
  std::vector<ScalarChange> changes;
  const std::string edited = edit_scalars(ss.str(), file.string(), edits, changes);
  if (!edits.empty()) write_file_atomically(file, edited);
  return changes;
}

}  // namespace stemsim
