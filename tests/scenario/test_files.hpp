#pragma once
// Test helpers: checks that an InputError names the expected file, line and key (scenario
// files are written into a TempDir).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "scenario/scenario_reader.hpp"
#include "temp_dir.hpp"

namespace stemsim::test {

/// 1-based line of the first occurrence of `needle` in `text` (the expectation is computed
/// from the input, not from the reader).
inline int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << "test bug: '" << needle << "' not in the text";
  if (pos == std::string::npos) return -1;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
}

/// `text` with the first `from` replaced by `to`.
inline std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "test bug: '" << from << "' not in the text";
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

/// The InputError that reading `file` throws, or nullopt (and a test failure).
inline std::optional<InputError> read_error(const std::filesystem::path& file,
                                            const std::vector<std::string>& overrides = {}) {
  try {
    read_scenario(file, overrides);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError reading " << file;
  return std::nullopt;
}

/// Asserts the error names `file`, `line` and `key`, in the fields and in the message text
/// "file:line: key 'key': expected ...".
inline void expect_names(const std::optional<InputError>& e, const std::string& file, int line,
                         const std::string& key) {
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->file(), file);
  EXPECT_EQ(e->line(), line);
  EXPECT_EQ(e->key(), key);
  const std::string where = line > 0 ? file + ":" + std::to_string(line) : file;
  EXPECT_THAT(e->what(), ::testing::HasSubstr(where + ": key '" + key + "': expected "));
}

}  // namespace stemsim::test
