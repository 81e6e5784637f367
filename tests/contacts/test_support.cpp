#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "app/run_scenario.hpp"

namespace stemsim::test {

namespace fs = std::filesystem;

std::vector<double> CsvTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c] != name) continue;
    std::vector<double> out;
    for (const auto& row : rows) out.push_back(row.at(c));
    return out;
  }
  ADD_FAILURE() << "no column '" << name << "'";
  return {};
}

CsvTable run_for_sensors(const Scenario& sc, const fs::path& out_dir) {
  RunOptions options;
  options.out_dir = out_dir;
  options.quiet = true;
  EXPECT_EQ(run_scenario(sc, options).exit_code, 0) << sc.file;
  return read_csv(out_dir / "sensors.csv");
}

CsvTable read_csv(const fs::path& file) {
  CsvTable t;
  std::istringstream in(read_text(file));
  std::string line;
  if (!std::getline(in, line)) return t;
  std::istringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) t.header.push_back(cell);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::istringstream r(line);
    for (std::string cell; std::getline(r, cell, ',');)
      row.push_back(std::strtod(cell.c_str(), nullptr));
    EXPECT_EQ(row.size(), t.header.size()) << file << ": " << line;
    t.rows.push_back(std::move(row));
  }
  return t;
}

void write_plate_obj(const fs::path& file, double size, int nx, int ny) {
  std::ostringstream obj;
  obj.precision(17);
  obj << "# flat plate, " << 2 * nx * ny << " triangles, normal +z\n";
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      obj << "v " << -0.5 * size + size * i / nx << " " << -0.5 * size + size * j / ny << " 0\n";
    }
  }
  auto vertex = [&](int i, int j) { return 1 + j * (nx + 1) + i; };  // OBJ indices are 1-based
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      // Counter-clockwise seen from +z, split along the (i, j)-(i+1, j+1) diagonal.
      obj << "f " << vertex(i, j) << " " << vertex(i + 1, j) << " " << vertex(i + 1, j + 1) << "\n";
      obj << "f " << vertex(i, j) << " " << vertex(i + 1, j + 1) << " " << vertex(i, j + 1) << "\n";
    }
  }
  write_text(file, obj.str());
}

fs::path data_dir() { return CONTACT_TEST_DATA; }

}  // namespace stemsim::test
