#include "fit/measurement_csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include "core/input_error.hpp"
#include "fit/column_header.hpp"

namespace stemsim {

namespace {

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::vector<std::string_view> split(std::string_view line, char separator) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (;;) {
    const auto pos = line.find(separator, start);
    fields.push_back(line.substr(start, pos == std::string_view::npos ? pos : pos - start));
    if (pos == std::string_view::npos) break;
    start = pos + 1;
  }
  return fields;
}

/// A finite number, or nullopt. `decimal_comma`: "1,5" means 1.5.
std::optional<double> parse_number(std::string_view field, bool decimal_comma) {
  field = trim(field);
  if (field.size() >= 2 && field.front() == '"' && field.back() == '"')
    field = trim(field.substr(1, field.size() - 2));
  std::string text(field);
  if (decimal_comma) std::replace(text.begin(), text.end(), ',', '.');
  if (!text.empty() && text.front() == '+') text.erase(0, 1);
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

char separator_of(std::string_view header) {
  if (header.find('\t') != std::string_view::npos) return '\t';
  if (header.find(';') != std::string_view::npos && header.find(',') == std::string_view::npos)
    return ';';
  return ',';
}

struct Line {
  int number;  // 1-based
  std::string_view text;
};

/// Non-blank, non-comment lines with their numbers (\r\n tolerated).
std::vector<Line> content_lines(const std::string& text) {
  std::vector<Line> lines;
  std::size_t start = 0;
  int number = 0;
  while (start <= text.size()) {
    auto end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    ++number;
    std::string_view line(text.data() + start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::string_view t = trim(line);
    if (!t.empty() && t.front() != '#') lines.push_back({number, line});
    if (end == text.size()) break;
    start = end + 1;
  }
  return lines;
}

std::string header_list(const std::vector<ColumnHeader>& headers) {
  std::string out;
  for (const auto& h : headers) out += (out.empty() ? "" : ", ") + fmt::format("'{}'", h.text);
  return out;
}

/// Index of the column the user named (header text or name, case-insensitive), or of the first
/// column whose name `matches`; -1 if none.
int find_column(const std::vector<ColumnHeader>& headers, const std::string& wanted,
                bool (*matches)(const std::string&)) {
  for (std::size_t i = 0; i < headers.size(); ++i) {
    if (wanted.empty() ? matches(headers[i].name)
                       : lower(headers[i].text) == lower(trim(wanted)) ||
                             headers[i].name == parse_column_header(wanted).name)
      return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

Measurement read_measurement_csv(const std::filesystem::path& path, const ColumnChoice& choice) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path.string(), 0, "", "a readable measurement CSV file", "no such file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_measurement_csv(ss.str(), path.string(), choice);
}

Measurement parse_measurement_csv(const std::string& text, const std::string& file,
                                  const ColumnChoice& choice) {
  const std::vector<Line> lines = content_lines(text);
  if (lines.empty())
    throw InputError(file, 0, "", "a header row then rows of numbers", "an empty file");
  const Line& header_line = lines.front();
  const char separator = separator_of(header_line.text);
  const bool decimal_comma = separator == ';';

  std::vector<ColumnHeader> headers;
  bool all_numbers = true;
  for (const auto field : split(header_line.text, separator)) {
    headers.push_back(parse_column_header(field));
    all_numbers = all_numbers && parse_number(field, decimal_comma).has_value();
  }
  if (all_numbers)
    throw InputError(file, header_line.number, "header",
                     "a header row naming the columns, e.g. 'Time (s),Extension (mm),Load (N)'",
                     fmt::format("'{}'", trim(header_line.text)));

  struct Column {
    int index = -1;
    double factor = 1.0;  // to SI
  };
  auto column = [&](Quantity quantity, const std::string& wanted,
                    bool (*matches)(const std::string&), const char* what, const char* option,
                    bool required) {
    Column c;
    c.index = find_column(headers, wanted, matches);
    if (c.index < 0) {
      if (!required) return c;
      const std::string expected =
          wanted.empty()
              ? fmt::format("a {} column ({}), or name it with {}", what,
                            quantity == Quantity::Force ? "'Load (N)' or 'Force (N)'"
                                                        : "'Extension (mm)' or 'Displacement (mm)'",
                            option)
              : fmt::format("a column named '{}' ({})", trim(wanted), option);
      throw InputError(file, header_line.number, wanted.empty() ? what : std::string(trim(wanted)),
                       expected, "columns " + header_list(headers));
    }
    const ColumnHeader& h = headers[static_cast<std::size_t>(c.index)];
    const auto factor = unit_factor(quantity, h.unit);
    if (!factor)
      throw InputError(file, header_line.number, h.text,
                       fmt::format("a {} unit ({})", what, known_units(quantity)),
                       fmt::format("'{}'", h.unit));
    c.factor = *factor;
    return c;
  };
  const Column disp = column(Quantity::Length, choice.displacement, is_displacement_name,
                             "displacement", "--displacement-column", true);
  const Column force =
      column(Quantity::Force, choice.force, is_force_name, "force", "--force-column", true);
  const Column time = column(Quantity::Time, "", is_time_name, "time", "", false);

  Measurement m;
  m.file = file;
  m.displacement_column = headers[static_cast<std::size_t>(disp.index)].text;
  m.force_column = headers[static_cast<std::size_t>(force.index)].text;
  for (std::size_t r = 1; r < lines.size(); ++r) {
    const Line& line = lines[r];
    const auto fields = split(line.text, separator);
    auto value = [&](const Column& c) {
      const ColumnHeader& h = headers[static_cast<std::size_t>(c.index)];
      if (static_cast<int>(fields.size()) <= c.index)
        throw InputError(file, line.number, h.text,
                         fmt::format("{} fields per row (as in the header)", headers.size()),
                         fmt::format("{} field{}", fields.size(), fields.size() == 1 ? "" : "s"));
      const std::string_view field = fields[static_cast<std::size_t>(c.index)];
      const auto v = parse_number(field, decimal_comma);
      if (!v)
        throw InputError(
            file, line.number, h.text, fmt::format("a finite number in column {}", c.index + 1),
            trim(field).empty() ? std::string("an empty field") : fmt::format("'{}'", trim(field)));
      return *v * c.factor;
    };
    m.displacement.push_back(value(disp));
    m.force.push_back(value(force));
    if (time.index >= 0) m.time.push_back(value(time));
    m.line.push_back(line.number);
  }
  if (m.size() < kMinMeasurementRows)
    throw InputError(file, lines.back().number, "rows",
                     fmt::format("at least {} data rows after the header", kMinMeasurementRows),
                     fmt::format("{}", m.size()));
  return m;
}

}  // namespace stemsim
