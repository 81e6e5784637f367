#pragma once
// Helpers shared by the output tests: CSV splitting and the command running the reader script
// (with the support library's TempDir, read_text and run_command).
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "temp_dir.hpp"
#include "text_file.hpp"

namespace stemsim::test {

inline std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, sep)) out.push_back(item);
  return out;
}

/// The system python (with python3-vtk9), not the pyenv one on PATH.
inline std::string reader_command(const std::string& mode, const std::filesystem::path& arg) {
  return std::string("/usr/bin/python3 ") + OUTPUT_TEST_DIR + "/read_vtk.py " + mode + " '" +
         arg.string() + "' 2>&1";
}

}  // namespace stemsim::test
