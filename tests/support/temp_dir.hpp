#pragma once
// A fresh, empty folder under the system temp dir, removed with everything in it when the
// object dies. The name holds the process id, a per-process counter and a random number, so
// tests running in parallel (ctest -j, one process per test) never share a folder.
#include <filesystem>
#include <string>

namespace stemsim::test {

class TempDir {
 public:
  /// `label` goes into the folder name: stemsim-<label>-<pid>-<n>-<random>.
  explicit TempDir(const std::string& label = "test");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& relative) const { return path_ / relative; }

  /// Writes `text` to `relative` (creating folders) and returns its path.
  std::filesystem::path write(const std::string& relative, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

}  // namespace stemsim::test
