#pragma once
// A numeric CSV with a header row (sensors.csv, golden-curve references): columns by name.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace stemsim {

struct CsvTable {
  std::string file;                          // where it was read from, for messages
  std::vector<std::string> header;           // column names in file order
  std::vector<std::vector<double>> columns;  // columns[c][row]

  /// Index of the column named `name`, nullopt if there is none.
  std::optional<std::size_t> find(const std::string& name) const;
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
};

/// Reads `path`: a header of names, then rows of numbers (',' separated, '#' lines skipped).
/// Throws InputError(file, line, column, ...) for a missing file, a short row or a non-number.
CsvTable read_csv_table(const std::filesystem::path& path);

/// The header and rows of two columns, numbers in shortest round-trip form.
std::string format_two_columns(const std::string& x_name, const std::vector<double>& x,
                               const std::string& y_name, const std::vector<double>& y);

}  // namespace stemsim
