#include "scenario/overrides.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <optional>

#include "core/input_error.hpp"

namespace stemsim {

namespace {

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    out.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return out;
}

std::string join_path(const std::vector<std::string>& segments) {
  std::string out;
  for (const auto& s : segments) out += (out.empty() ? "" : ".") + s;
  return out;
}

bool is_index(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

/// A node of the tree and its dotted path; a contact entry naming `params:` also exposes the
/// keys of that file as its own.
struct Location {
  YAML::Node node;
  std::vector<std::string> path;

  Location(const YAML::Node& n, std::vector<std::string> p) : node(n), path(std::move(p)) {}
  Location(const Location&) = default;
  Location& operator=(const Location& other) {
    node.reset(other.node);  // rebind only; Node::operator= would rewrite the tree
    path = other.path;
    return *this;
  }
};

class Tree {
 public:
  Tree(YamlDocument& scenario, ParamsDocuments& params, const OverrideSet& applied)
      : scenario_(scenario), params_(params), applied_(applied) {}

  /// The params file behind a contact entry, or nullptr.
  YamlDocument* params_doc(const Location& at) {
    const auto& p = at.path;
    if (p.size() != 4 || p[0] != "materials" || p[2] != "contact" || !at.node.IsMap())
      return nullptr;
    const YAML::Node file = at.node["params"];
    if (!file.IsDefined() || !file.IsScalar()) return nullptr;
    const std::string key = join_path(p) + ".params";
    YamlValue value(file, scenario_.file, key, &applied_);
    YamlDocument& doc = params_.get(join_path(p), value, scenario_.dir);
    return doc.root.IsMap() ? &doc : nullptr;
  }

  std::vector<std::pair<std::string, Location>> children(const Location& at) {
    std::vector<std::pair<std::string, Location>> out;
    auto add = [&](const std::string& seg, const YAML::Node& n) {
      Location child{n, at.path};
      child.path.push_back(seg);
      out.emplace_back(seg, child);
    };
    if (at.node.IsMap()) {
      for (auto it = at.node.begin(); it != at.node.end(); ++it)
        if (it->first.IsScalar()) add(it->first.Scalar(), it->second);
      if (YamlDocument* doc = params_doc(at))
        for (auto it = doc->root.begin(); it != doc->root.end(); ++it)
          if (it->first.IsScalar() && !at.node[it->first.Scalar()].IsDefined())
            add(it->first.Scalar(), it->second);
    } else if (at.node.IsSequence()) {
      for (std::size_t i = 0; i < at.node.size(); ++i) add(std::to_string(i), at.node[i]);
    }
    return out;
  }

  std::optional<Location> child(const Location& at, const std::string& segment) {
    for (auto& [seg, loc] : children(at))
      if (seg == segment) return loc;
    return std::nullopt;
  }

  /// Every descendant whose relative path ends in rest.back() and contains the other segments
  /// of `rest` in order.
  std::vector<Location> fuzzy(const Location& at, const std::vector<std::string>& rest) {
    std::vector<Location> found;
    std::function<void(const Location&, std::size_t, int)> walk =
        [&](const Location& loc, std::size_t matched, int depth) {
          if (depth > 12) return;
          for (auto& [seg, child] : children(loc)) {
            const bool last = matched + 1 == rest.size();
            if (seg == rest[matched] && last) found.push_back(child);
            const std::size_t next = (seg == rest[matched] && !last) ? matched + 1 : matched;
            walk(child, next, depth + 1);
          }
        };
    walk(at, 0, 0);
    return found;
  }

  Location root() { return {scenario_.root, {}}; }

 private:
  YamlDocument& scenario_;
  ParamsDocuments& params_;
  const OverrideSet& applied_;
};

[[noreturn]] void fail(const std::string& key, const std::string& expected,
                       const std::string& got = "") {
  throw InputError(kOverrideFile, 0, key, expected, got);
}

void apply_one(Tree& tree, const std::string& text, OverrideSet& applied) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) fail(text, "key.path=value", fmt::format("'{}'", text));
  const std::string key = text.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    fail(key, "a YAML value after '='", e.msg);
  }
  const std::vector<std::string> segments = split_path(key);
  if (std::any_of(segments.begin(), segments.end(), [](const auto& s) { return s.empty(); }))
    fail(key, "a key path like simulation.duration", fmt::format("'{}'", key));

  Location at = tree.root();
  std::size_t i = 0;
  for (; i < segments.size(); ++i) {
    auto next = tree.child(at, segments[i]);
    if (!next) break;
    at = *next;
  }
  if (i < segments.size()) {
    const std::vector<std::string> rest(segments.begin() + static_cast<long>(i), segments.end());
    std::vector<Location> found = tree.fuzzy(at, rest);
    // The nearest match wins (an intact curve over the damaged one below `damage`).
    if (!found.empty()) {
      std::size_t nearest = found.front().path.size();
      for (const auto& f : found) nearest = std::min(nearest, f.path.size());
      found.erase(std::remove_if(found.begin(), found.end(),
                                 [&](const Location& f) { return f.path.size() > nearest; }),
                  found.end());
    }
    if (found.size() > 1) {
      std::string names;
      for (std::size_t k = 0; k < found.size() && k < 4; ++k)
        names += (k ? ", " : "") + join_path(found[k].path);
      fail(key, "a key path that names one value", "several: " + names);
    }
    if (found.size() == 1) {
      at = found.front();
    } else if (rest.size() == 1 && at.node.IsMap() && !is_index(rest.front())) {
      // A key the map does not have yet: add it (into the params file behind a contact entry).
      YAML::Node parent = at.node;
      if (YamlDocument* doc = tree.params_doc(at)) parent.reset(doc->root);
      parent[rest.front()] = value;
      at.path.push_back(rest.front());
      applied.add(join_path(at.path));
      return;
    } else {
      const std::string known = join_path(at.path);
      fail(key, "a key path that exists in the scenario",
           known.empty() ? std::string("no key '") + segments.front() + "'"
                         : fmt::format("nothing under '{}' named '{}'", known, join_path(rest)));
    }
  }
  YAML::Node target = at.node;  // a handle on the tree node: assigning rewrites it in place
  target = value;
  applied.add(join_path(at.path));
}

}  // namespace

void apply_overrides(YamlDocument& scenario, ParamsDocuments& params,
                     const std::vector<std::string>& overrides, OverrideSet& applied) {
  Tree tree(scenario, params, applied);
  for (const auto& text : overrides) apply_one(tree, text, applied);
}

}  // namespace stemsim
