#include "app/sweep_grid.hpp"

#include <fmt/format.h>

#include <set>

#include "core/input_error.hpp"

namespace stemsim {
namespace {

constexpr const char* kGridFile = "--grid";

std::string safe_for_path(const std::string& s) {
  std::string out;
  for (const char c : s) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ||
                    c == '+' || c == '_';
    out += ok ? c : '-';
  }
  return out;
}

std::string last_part(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

}  // namespace

std::vector<std::string> Combination::overrides() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : values) out.push_back(k + "=" + v);
  return out;
}

GridAxis parse_grid_axis(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(kGridFile, 0, text, "key=v1,v2,... (a scenario key path, as for --set)",
                     "'" + text + "'");
  }
  GridAxis axis;
  axis.key = text.substr(0, eq);
  std::string rest = text.substr(eq + 1);
  std::size_t start = 0;
  std::set<std::string> seen;
  while (true) {
    const auto comma = rest.find(',', start);
    const std::string v = rest.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (v.empty()) throw InputError(kGridFile, 0, axis.key, "a non-empty value between commas", "'" + rest + "'");
    if (!seen.insert(v).second) throw InputError(kGridFile, 0, axis.key, "distinct values", "'" + v + "' twice");
    axis.values.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return axis;
}

std::vector<Combination> grid_combinations(const std::vector<GridAxis>& axes) {
  std::set<std::string> keys, short_names;
  bool short_unique = true;
  for (const GridAxis& a : axes) {
    if (!keys.insert(a.key).second)
      throw InputError(kGridFile, 0, a.key, "each key in one --grid only", "it twice");
    short_unique = short_names.insert(last_part(a.key)).second && short_unique;
  }
  std::vector<Combination> out;
  if (axes.empty()) return out;
  std::vector<std::size_t> at(axes.size(), 0);
  while (true) {
    Combination c;
    c.index = out.size();
    for (std::size_t a = 0; a < axes.size(); ++a) {
      c.values.emplace_back(axes[a].key, axes[a].values[at[a]]);
      const std::string name = short_unique ? last_part(axes[a].key) : axes[a].key;
      c.folder += (a ? "_" : "") + safe_for_path(name) + "=" + safe_for_path(axes[a].values[at[a]]);
    }
    out.push_back(std::move(c));
    std::size_t a = axes.size();
    while (a > 0) {
      --a;
      if (++at[a] < axes[a].values.size()) break;
      at[a] = 0;
      if (a == 0) return out;
    }
  }
}

}  // namespace stemsim
