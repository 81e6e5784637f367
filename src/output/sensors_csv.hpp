#pragma once
// sensors.csv (interface.md "Outputs"): position, force and torque of every moving link over
// time. Samples are kept in memory (a few numbers per link per record, for the summary's peaks
// and plots) and SensorCsvFile writes them record by record, so a killed run keeps them.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "output/records.hpp"

namespace stemsim {

class SensorLog {
 public:
  /// `extra_columns` follow the link columns (e.g. bulk.density, bulk.pressure,
  /// kinetic_to_elastic, phase), one value each per sample.
  explicit SensorLog(std::vector<std::string> link_names,
                     std::vector<std::string> extra_columns = {});

  /// Appends a sample. Throws std::invalid_argument unless position, force and torque each
  /// hold exactly one entry per link and `extra` one per extra column.
  void add(const SensorSample& sample);

  /// Header `time,<link>.position,<link>.fx,<link>.fy,<link>.fz,<link>.tx,<link>.ty,<link>.tz`
  /// (the seven columns repeated per link, in construction order), then the extra columns,
  /// then one row per sample with 17 significant digits.
  std::string format() const;
  /// The header line and one sample's row (each with its '\n'), as format() writes them.
  std::string header() const;
  std::string row(const SensorSample& sample) const;

  /// Writes format() to `path` atomically; throws naming the path on failure.
  void write(const std::filesystem::path& path) const;

  /// N: max over samples of |F . a|, a = axis_world / |axis_world| (the load along the joint
  /// axis, interface.md `peak_force.<link>`). 0 with no samples. Throws std::out_of_range for
  /// a bad link index and std::invalid_argument for a zero axis.
  double peak_axial_force(std::size_t link_index, const Vec3& axis_world) const;

  const std::vector<std::string>& link_names() const { return link_names_; }
  const std::vector<std::string>& extra_columns() const { return extra_columns_; }
  const std::vector<SensorSample>& samples() const { return samples_; }

 private:
  std::vector<std::string> link_names_;
  std::vector<std::string> extra_columns_;
  std::vector<SensorSample> samples_;
};

/// sensors.csv growing record by record: every row is written whole and flushed, so a run
/// killed at any point leaves a file of whole lines (the header and the records so far).
class SensorCsvFile {
 public:
  /// Writes the log's header and its samples so far atomically to `path` (replacing what a
  /// killed run left there), then keeps the file open for appending. Throws naming the path.
  SensorCsvFile(const std::filesystem::path& path, const SensorLog& log);
  ~SensorCsvFile();
  SensorCsvFile(const SensorCsvFile&) = delete;
  SensorCsvFile& operator=(const SensorCsvFile&) = delete;

  /// Appends the log's row of `sample` and flushes it. Throws naming the path on failure.
  void append(const SensorLog& log, const SensorSample& sample);

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
};

}  // namespace stemsim
