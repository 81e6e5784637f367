#include "temp_dir.hpp"

#include <unistd.h>

#include <atomic>
#include <random>
#include <stdexcept>

#include "text_file.hpp"

namespace stemsim::test {

namespace fs = std::filesystem;

TempDir::TempDir(const std::string& label) {
  static std::atomic<int> counter{0};
  std::random_device random;
  const std::string stem = "stemsim-" + label + "-" + std::to_string(::getpid()) + "-" +
                           std::to_string(counter++) + "-";
  // create_directory is false when the folder exists: draw again until it is ours.
  for (int attempt = 0; attempt < 100; ++attempt) {
    path_ = fs::temp_directory_path() / (stem + std::to_string(random()));
    if (fs::create_directory(path_)) return;
  }
  throw std::runtime_error("cannot create a temporary folder " + path_.string());
}

TempDir::~TempDir() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

fs::path TempDir::write(const std::string& relative, const std::string& text) const {
  const fs::path file = path_ / relative;
  write_text(file, text);
  return file;
}

}  // namespace stemsim::test
