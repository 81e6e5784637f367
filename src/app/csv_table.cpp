#include "app/csv_table.hpp"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <sstream>

#include "core/input_error.hpp"

namespace stemsim {
namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) {
    const auto b = field.find_first_not_of(" \t\r");
    const auto e = field.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : field.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

bool parse_number(const std::string& text, double& x) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, x);
  return ec == std::errc() && ptr == end;
}

}  // namespace

std::optional<std::size_t> CsvTable::find(const std::string& name) const {
  for (std::size_t c = 0; c < header.size(); ++c)
    if (header[c] == name) return c;
  return std::nullopt;
}

CsvTable read_csv_table(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), 0, "", "a readable CSV file", "not found");
  CsvTable t;
  t.file = path.string();
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r" || line.front() == '#') continue;
    const std::vector<std::string> fields = split_fields(line);
    if (t.header.empty()) {
      t.header = fields;
      t.columns.assign(fields.size(), {});
      continue;
    }
    if (fields.size() != t.header.size()) {
      throw InputError(t.file, line_no, "",
                       fmt::format("{} comma-separated numbers (one per column)", t.header.size()),
                       fmt::format("{} fields", fields.size()));
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      double x = 0.0;
      if (!parse_number(fields[c], x))
        throw InputError(t.file, line_no, t.header[c], "a number", "'" + fields[c] + "'");
      t.columns[c].push_back(x);
    }
  }
  if (t.header.empty()) throw InputError(t.file, 0, "", "a header row", "an empty file");
  return t;
}

std::string format_two_columns(const std::string& x_name, const std::vector<double>& x,
                               const std::string& y_name, const std::vector<double>& y) {
  std::string out = x_name + "," + y_name + "\n";
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) out += fmt::format("{},{}\n", x[i], y[i]);
  return out;
}

}  // namespace stemsim
