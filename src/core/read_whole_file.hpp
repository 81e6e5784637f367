#pragma once
// The bytes of a file as a string ("" when it cannot be opened).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace stemsim {

inline std::string read_whole_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace stemsim
