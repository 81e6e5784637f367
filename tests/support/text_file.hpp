#pragma once
// Whole-file text reading and writing for tests.
#include <filesystem>
#include <string>

namespace stemsim::test {

/// Writes `text` to `file` (creating its folder); a test failure if it cannot be written.
void write_text(const std::filesystem::path& file, const std::string& text);

/// The content of `file`; empty, and a test failure, if it cannot be read.
std::string read_text(const std::filesystem::path& file);

}  // namespace stemsim::test
