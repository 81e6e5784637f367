#pragma once
// Column headers of a testing-machine export (interface.md "Measurement CSV for stemsim fit"):
// "Extension (mm)", "Load [kN]", "force", ... A header is a name plus an optional unit in
// parentheses or brackets; the unit gives the factor to SI.
#include <optional>
#include <string>
#include <string_view>

namespace stemsim {

enum class Quantity { Length, Force, Time };

struct ColumnHeader {
  std::string text;  // as written (trimmed, without surrounding quotes)
  std::string name;  // lower case, single spaces, without the unit: "extension"
  std::string unit;  // as written inside () or []: "mm"; empty = none
};

/// Splits "Extension (mm)" into name "extension" and unit "mm". Quotes and spaces around the
/// text are dropped.
ColumnHeader parse_column_header(std::string_view text);

/// Factor from `unit` to SI for `quantity` (mm -> 1e-3 m, kN -> 1e3 N, ms -> 1e-3 s); an
/// empty unit means SI (m, N, s). std::nullopt for a unit that is not one of that quantity.
std::optional<double> unit_factor(Quantity quantity, const std::string& unit);

/// The units unit_factor knows for `quantity`, for error messages: "m, mm, cm, um".
std::string known_units(Quantity quantity);

/// Column names that mean each quantity: displacement (plate gap reduction or overlap),
/// force, time. Compared with ColumnHeader::name.
bool is_displacement_name(const std::string& name);
bool is_force_name(const std::string& name);
bool is_time_name(const std::string& name);

}  // namespace stemsim
