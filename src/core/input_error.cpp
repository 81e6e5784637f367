#include "core/input_error.hpp"

#include <fmt/format.h>

namespace stemsim {

namespace {
std::string format_message(const std::string& file, int line, const std::string& key,
                           const std::string& expected, const std::string& got) {
  std::string where = file;
  if (line > 0) where += fmt::format(":{}", line);
  std::string msg = where + ": ";
  if (!key.empty()) msg += fmt::format("key '{}': ", key);
  msg += "expected " + expected;
  if (!got.empty()) msg += ", got " + got;
  return msg;
}
}  // namespace

InputError::InputError(std::string file, int line, std::string key, std::string expected,
                       std::string got)
    : std::runtime_error(format_message(file, line, key, expected, got)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)) {}

}  // namespace stemsim
