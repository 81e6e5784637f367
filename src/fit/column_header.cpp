#include "fit/column_header.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

namespace stemsim {

namespace {

struct UnitRow {
  Quantity quantity;
  std::string_view unit;
  double factor;  // to SI
};

constexpr std::array<UnitRow, 18> kUnits = {{
    {Quantity::Length, "m", 1.0},
    {Quantity::Length, "mm", 1e-3},
    {Quantity::Length, "cm", 1e-2},
    {Quantity::Length, "um", 1e-6},
    {Quantity::Length, "\xC2\xB5m", 1e-6},  // U+00B5 micro sign
    {Quantity::Length, "\xCE\xBCm", 1e-6},  // U+03BC Greek mu
    {Quantity::Length, "micron", 1e-6},
    {Quantity::Force, "N", 1.0},
    {Quantity::Force, "n", 1.0},
    {Quantity::Force, "kN", 1e3},
    {Quantity::Force, "kn", 1e3},
    {Quantity::Force, "KN", 1e3},
    {Quantity::Force, "mN", 1e-3},
    {Quantity::Time, "s", 1.0},
    {Quantity::Time, "sec", 1.0},
    {Quantity::Time, "ms", 1e-3},
    {Quantity::Time, "min", 60.0},
    {Quantity::Time, "h", 3600.0},
}};

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::string_view unquote(std::string_view s) {
  s = trim(s);
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front())
    s = trim(s.substr(1, s.size() - 2));
  return s;
}

std::string normalized_name(std::string_view s) {
  std::string out;
  bool space = false;
  for (const char c : trim(s)) {
    if (std::isspace(static_cast<unsigned char>(c)) || c == '_') {
      space = true;
      continue;
    }
    if (space && !out.empty()) out += ' ';
    space = false;
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

bool name_in(const std::string& name, std::initializer_list<std::string_view> names) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

ColumnHeader parse_column_header(std::string_view text) {
  ColumnHeader h;
  text = unquote(text);
  h.text = std::string(text);
  std::string_view name = text;
  if (!text.empty() && (text.back() == ')' || text.back() == ']')) {
    const char open = text.back() == ')' ? '(' : '[';
    const auto pos = text.rfind(open);
    if (pos != std::string_view::npos) {
      h.unit = std::string(trim(text.substr(pos + 1, text.size() - pos - 2)));
      name = text.substr(0, pos);
    }
  }
  h.name = normalized_name(name);
  return h;
}

std::optional<double> unit_factor(Quantity quantity, const std::string& unit) {
  if (unit.empty()) return 1.0;
  for (const UnitRow& row : kUnits)
    if (row.quantity == quantity && row.unit == unit) return row.factor;
  return std::nullopt;
}

std::string known_units(Quantity quantity) {
  std::string out;
  for (const UnitRow& row : kUnits) {
    if (row.quantity != quantity) continue;
    if (row.unit == "n" || row.unit == "kn" || row.unit == "KN") continue;  // aliases
    if (!out.empty()) out += ", ";
    out += row.unit;
  }
  return out;
}

bool is_displacement_name(const std::string& name) {
  return name_in(name, {"extension", "displacement", "compressive extension", "gap reduction",
                        "deformation", "overlap", "crosshead displacement", "compression"});
}

bool is_force_name(const std::string& name) {
  return name_in(name,
                 {"load", "force", "compressive load", "compressive force", "standard force"});
}

bool is_time_name(const std::string& name) {
  return name_in(name, {"time", "test time", "elapsed time"});
}

}  // namespace stemsim
