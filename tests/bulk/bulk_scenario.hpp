#pragma once
// Small bulk-box scenarios for the run tests: a few stems in the shipped box
// (machines/bulk-box), laws and machine named by absolute paths, settings given here.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "repo_paths.hpp"
#include "wheat_material.hpp"

namespace stemsim::test {

struct BulkBed {
  int count = 12;
  double length = 0.07;          // m
  double diameter = 0.0035;      // m, outer
  double wall = 0.0005;          // m
  int segments = 4;
  double mass_scaling = 1.0e4;
  double fill_top = 0.03;        // m, top of the fill region
  std::string orientation = "planar";
  double velocity = -0.05;       // m/s, plate ramp
  std::string profile;           // the plate's motion profile (YAML flow map); "" = the ramp
  std::string time_step = "auto";
  std::string phases;            // YAML list or "" (no phases)
  std::string bulk = "bulk: {link: plate, area: 0.0484, height_at_zero: 0.035}\n";
  std::string simulation_extra;  // more `simulation:` lines
  double every = 0.001;          // s
  std::string output_extra;      // more `output:` lines
  double gravity = 9.81;         // m/s^2, downwards (it acts on the scaled mass)
};

/// The comma-separated cells of one CSV line.
inline std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

/// A run's CSV output (sensors.csv, stems.csv) as text: its header and the cells of every record.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// The index of column `name`; throws if the header has none (the test then fails naming it).
  std::size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error("the CSV file has no column " + name);
    return static_cast<std::size_t>(it - header.begin());
  }
};

inline CsvTable read_csv_table(const std::filesystem::path& file) {
  std::ifstream csv(file);
  if (!csv) throw std::runtime_error("cannot read " + file.string());
  CsvTable t;
  std::string line;
  if (std::getline(csv, line)) t.header = csv_cells(line);
  while (std::getline(csv, line)) t.rows.push_back(csv_cells(line));
  return t;
}

inline std::string bulk_scenario(const BulkBed& b) {
  return fmt::format(R"(name: bulk-test
machine: {}
motion:
  - joint: plate_slide
    profile: {}
{}stems:
  - material: wheat
    count: {}
    length: {}
    outer_diameter: {}
    wall_thickness: {}
    segments: {}
    placement:
      type: fill
      region: {{box: [[-0.09, -0.09, 0.003], [0.09, 0.09, {}]]}}
      orientation: {}
{}{}simulation:
  time_step: {}
  mass_scaling: {}
  gravity: [0, 0, {}]
  seed: 3
{}output:
  every: {}
  vtk: false
{})",
                     source_path("machines/bulk-box/bulk-box.urdf").string(),
                     b.profile.empty() ? fmt::format("{{type: ramp, velocity: {}}}", b.velocity) : b.profile,
                     wheat_materials_yaml(), b.count, b.length, b.diameter, b.wall, b.segments, b.fill_top, b.orientation,
                     b.phases.empty() ? "" : "phases:\n" + b.phases, b.bulk, b.time_step, b.mass_scaling, -b.gravity,
                     (b.phases.empty() ? "  duration: 0.01\n" : "") + b.simulation_extra,
                     b.every, b.output_extra);
}

}  // namespace stemsim::test
