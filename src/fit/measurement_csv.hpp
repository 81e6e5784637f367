#pragma once
// Reading a testing-machine export (interface.md "Measurement CSV for stemsim fit"): a header
// row, then numbers. Columns are found by name, units in parentheses are converted to SI.
#include <filesystem>
#include <string>

#include "fit/measurement.hpp"

namespace stemsim {

struct ColumnChoice {
  std::string displacement;  // header text or name (case-insensitive); empty = find by name
  std::string force;         // same for the force column
};

/// Minimum number of data rows for a fit.
inline constexpr std::size_t kMinMeasurementRows = 5;

/// Reads `path`. Separator: ',' (also ';' or tab when the header uses them; with ';' a decimal
/// comma is accepted). Blank lines and lines starting with '#' are skipped. Columns:
/// displacement "Extension"/"Displacement"/... and force "Load"/"Force"/... (see
/// column_header.hpp) unless `choice` names them; "Time" when present. Units: m, mm, cm, um;
/// N, kN, mN; s, ms, min; no unit = SI. Throws InputError(file, line, column header, expected,
/// got) for: a missing file, no header row (first row all numbers), a column not found, a unit
/// of the wrong kind, a row with too few fields, a field that is not a finite number, fewer
/// than kMinMeasurementRows rows.
Measurement read_measurement_csv(const std::filesystem::path& path,
                                 const ColumnChoice& choice = {});

/// The same from text already in memory; `file` names it in messages.
Measurement parse_measurement_csv(const std::string& text, const std::string& file,
                                  const ColumnChoice& choice = {});

}  // namespace stemsim
