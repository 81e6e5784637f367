#pragma once
// Helpers shared by the contact and machine tests: scratch folders, files, CSV tables, the
// stemsim binary, and generated plate meshes.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace stemsim::test {

/// A fresh folder under the system temp dir, removed when the object dies.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& rel) const { return path_ / rel; }

 private:
  std::filesystem::path path_;
};

void write_text(const std::filesystem::path& file, const std::string& text);
std::string read_text(const std::filesystem::path& file);

/// A numeric CSV file with a header row (sensors.csv, stems.csv).
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  /// The values of one column; fails the test (and returns empty) if there is no such column.
  std::vector<double> column(const std::string& name) const;
};
CsvTable read_csv(const std::filesystem::path& file);

/// Result of running the stemsim binary.
struct CliResult {
  int exit_code = -1;
  std::string out, err;
};
/// Runs `stemsim <args>` (args are shell-quoted here) with stdout and stderr captured.
CliResult run_stemsim(const std::vector<std::string>& args, const std::filesystem::path& scratch);

/// Writes an OBJ plate in the plane z = 0, x and y in [-size/2, size/2] (m), normal +z, as an
/// nx x ny grid of rectangles split along their (lo, lo)-(hi, hi) diagonal: 2 nx ny triangles
/// with shared vertices.
void write_plate_obj(const std::filesystem::path& file, double size, int nx, int ny);

/// The shipped data (machines/, meshes/) and this folder's data/.
std::filesystem::path source_dir();
std::filesystem::path data_dir();

/// True in the sanitizer build, where runs are shortened.
constexpr bool kSanitized =
#ifdef CONTACT_TESTS_SANITIZED
    true;
#else
    false;
#endif

}  // namespace stemsim::test
