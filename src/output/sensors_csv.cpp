#include "output/sensors_csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "output/number_format.hpp"

namespace stemsim {

SensorLog::SensorLog(std::vector<std::string> link_names, std::vector<std::string> extra_columns)
    : link_names_(std::move(link_names)), extra_columns_(std::move(extra_columns)) {}

void SensorLog::add(const SensorSample& sample) {
  const std::size_t n = link_names_.size();
  if (sample.position.size() != n || sample.force.size() != n || sample.torque.size() != n) {
    throw std::invalid_argument(
        fmt::format("SensorLog::add: expected {} links, got {} positions, {} forces, {} torques", n,
                    sample.position.size(), sample.force.size(), sample.torque.size()));
  }
  if (sample.extra.size() != extra_columns_.size()) {
    throw std::invalid_argument(fmt::format("SensorLog::add: expected {} extra values, got {}",
                                            extra_columns_.size(), sample.extra.size()));
  }
  samples_.push_back(sample);
}

std::string SensorLog::header() const {
  std::string out = "time";
  for (const std::string& link : link_names_) {
    for (const char* column : {"position", "fx", "fy", "fz", "tx", "ty", "tz"}) {
      out += fmt::format(",{}.{}", link, column);
    }
  }
  for (const std::string& column : extra_columns_) out += ',' + column;
  out += '\n';
  return out;
}

std::string SensorLog::row(const SensorSample& s) const {
  std::string out = exact_number(s.time);
  for (std::size_t i = 0; i < link_names_.size(); ++i) {
    out += ',' + exact_number(s.position[i]);
    for (int k = 0; k < 3; ++k) out += ',' + exact_number(s.force[i][k]);
    for (int k = 0; k < 3; ++k) out += ',' + exact_number(s.torque[i][k]);
  }
  for (const double v : s.extra) out += ',' + exact_number(v);
  out += '\n';
  return out;
}

std::string SensorLog::format() const {
  std::string out = header();
  for (const SensorSample& s : samples_) out += row(s);
  return out;
}

void SensorLog::write(const std::filesystem::path& path) const {
  write_file_atomically(path, format());
}

SensorCsvFile::SensorCsvFile(const std::filesystem::path& path, const SensorLog& log)
    : path_(path) {
  write_file_atomically(path, log.format());
  file_ = std::fopen(path.c_str(), "ab");
  if (file_ == nullptr) {
    throw std::runtime_error(fmt::format("cannot append to {}: {}", path.string(), std::strerror(errno)));
  }
}

SensorCsvFile::~SensorCsvFile() {
  if (file_ != nullptr) std::fclose(file_);
}

void SensorCsvFile::append(const SensorLog& log, const SensorSample& sample) {
  // One write per row, then a flush: the file only ever ends in a whole line.
  const std::string line = log.row(sample);
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0) {
    throw std::runtime_error(fmt::format("cannot write {}: {}", path_.string(), std::strerror(errno)));
  }
}

double SensorLog::peak_axial_force(std::size_t link_index, const Vec3& axis_world) const {
  if (link_index >= link_names_.size()) {
    throw std::out_of_range(fmt::format("SensorLog::peak_axial_force: link index {} of {} links",
                                        link_index, link_names_.size()));
  }
  const double norm = axis_world.norm();
  if (!(norm > 0.0)) {
    throw std::invalid_argument("SensorLog::peak_axial_force: zero joint axis");
  }
  const Vec3 axis = axis_world / norm;
  double peak = 0.0;
  for (const SensorSample& s : samples_) {
    peak = std::max(peak, std::abs(s.force[link_index].dot(axis)));
  }
  return peak;
}

}  // namespace stemsim
