// Motion `table` CSV: rows of time (s), position (m or rad); an optional header row names the
// columns (`time`, `position`, units in parentheses allowed). Errors name the CSV and its line.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>

#include "core/input_error.hpp"
#include "scenario/section_readers.hpp"

namespace stemsim {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

bool parse_number(const std::string& s, double& out) {
  std::string_view v(s);
  if (!v.empty() && v.front() == '+') v.remove_prefix(1);
  if (v.empty()) return false;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  return ec == std::errc() && end == v.data() + v.size() && std::isfinite(out);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

void read_motion_table(const std::filesystem::path& csv, MotionProfileSpec& profile) {
  const std::string file = csv.string();
  std::ifstream in(csv);
  if (!in) throw InputError(file, 0, "", "an existing readable file");
  std::size_t time_col = 0, position_col = 1;
  bool first_row = true;
  std::string line;
  int line_no = 0;
  profile.table_time.clear();
  profile.table_position.clear();
  while (std::getline(in, line)) {
    ++line_no;
    const std::string text = trim(line);
    if (text.empty() || text.front() == '#') continue;
    const std::vector<std::string> fields = split_fields(text);
    double probe = 0.0;
    if (first_row && !parse_number(fields[0], probe)) {
      // Header: find the columns by name ("time (s)" counts as time).
      time_col = position_col = fields.size();
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const std::string name = lower(fields[i]);
        if (name.rfind("time", 0) == 0) time_col = i;
        if (name.rfind("position", 0) == 0) position_col = i;
      }
      if (time_col == fields.size() || position_col == fields.size())
        throw InputError(file, line_no, "", "a header naming the columns time, position",
                         fmt::format("'{}'", text));
      first_row = false;
      continue;
    }
    first_row = false;
    double t = 0.0, x = 0.0;
    const std::size_t needed = std::max(time_col, position_col) + 1;
    if (fields.size() < needed)
      throw InputError(file, line_no, "", fmt::format("{} columns (time, position)", needed),
                       fmt::format("'{}'", text));
    if (!parse_number(fields[time_col], t))
      throw InputError(file, line_no, "time", "a number (s)",
                       fmt::format("'{}'", fields[time_col]));
    if (!parse_number(fields[position_col], x))
      throw InputError(file, line_no, "position", "a number",
                       fmt::format("'{}'", fields[position_col]));
    if (!profile.table_time.empty() && !(t > profile.table_time.back()))
      throw InputError(file, line_no, "time", "times strictly increasing",
                       fmt::format("{} after {}", t, profile.table_time.back()));
    profile.table_time.push_back(t);
    profile.table_position.push_back(x);
  }
  if (profile.table_time.size() < 2)
    throw InputError(file, line_no, "", "at least 2 rows of time, position",
                     fmt::format("{}", profile.table_time.size()));
}

}  // namespace stemsim
