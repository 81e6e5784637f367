#pragma once
// Helpers of the contact tests: CSV tables, generated plate meshes, this folder's data (with the
// support library's TempDir, text files, run_stemsim_args and source_dir).
#include <filesystem>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "repo_paths.hpp"
#include "scenario/scenario.hpp"
#include "temp_dir.hpp"
#include "text_file.hpp"

namespace stemsim::test {

/// A numeric CSV file with a header row (sensors.csv, stems.csv).
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  /// The values of one column; fails the test (and returns empty) if there is no such column.
  std::vector<double> column(const std::string& name) const;
};
CsvTable read_csv(const std::filesystem::path& file);

/// Writes an OBJ plate in the plane z = 0, x and y in [-size/2, size/2] (m), normal +z, as an
/// nx x ny grid of rectangles split along their (lo, lo)-(hi, hi) diagonal: 2 nx ny triangles
/// with shared vertices.
void write_plate_obj(const std::filesystem::path& file, double size, int nx, int ny);

/// This folder's data/.
std::filesystem::path data_dir();

/// Runs the scenario quietly into `out_dir` (the run must succeed) and returns its sensors.csv.
CsvTable run_for_sensors(const Scenario& sc, const std::filesystem::path& out_dir);

/// True in the sanitizer build, where runs are shortened.
constexpr bool kSanitized =
#ifdef CONTACT_TESTS_SANITIZED
    true;
#else
    false;
#endif

}  // namespace stemsim::test
