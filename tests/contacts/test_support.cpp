#include "test_support.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace stemsim::test {

namespace fs = std::filesystem;

ScratchDir::ScratchDir(const std::string& name) {
  static std::atomic<int> counter{0};
  path_ = fs::temp_directory_path() / ("stemsim-ctests-" + name + "-" + std::to_string(::getpid()) +
                                       "-" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out) ADD_FAILURE() << "cannot write " << file;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) ADD_FAILURE() << "cannot read " << file;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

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

namespace {
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

CliResult run_stemsim(const std::vector<std::string>& args, const fs::path& scratch) {
  std::string command = quoted(STEMSIM_BINARY);
  for (const std::string& a : args) command += " " + quoted(a);
  const fs::path out = scratch / "cli-stdout.txt", err = scratch / "cli-stderr.txt";
  command += " >" + quoted(out.string()) + " 2>" + quoted(err.string());
  const int status = std::system(command.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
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

fs::path source_dir() { return STEMSIM_SOURCE_DIR; }
fs::path data_dir() { return CONTACT_TEST_DATA; }

}  // namespace stemsim::test
