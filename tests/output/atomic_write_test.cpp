// Every writer goes through write_file_atomically: no temp file is left behind, and a missing
// folder gives an error naming the path.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <stdexcept>

#include "output/sensors_csv.hpp"
#include "output/stems_csv.hpp"
#include "output/summary_json.hpp"
#include "output/svg_plot.hpp"
#include "test_util.hpp"

namespace stemsim {
namespace {

std::vector<std::string> folder_listing(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(AtomicWrite, WritersLeaveOnlyTheirFiles) {
  test::TempDir dir("atomic");
  SegmentRecord r;
  r.p1 = Vec3(0.005, 0, 0);
  write_stems_csv(dir.path() / "stems.csv", {r});
  write_stems_csv(dir.path() / "stems.csv", {r, r});  // overwrite in place
  SensorLog log({"top_plate"});
  log.write(dir.path() / "sensors.csv");
  write_summary(dir.path() / "summary.json", Summary{});
  write_svg(dir.path() / "plot.svg", svg_line_plot(PlotSpec{}));
  EXPECT_EQ(folder_listing(dir.path()),
            (std::vector<std::string>{"plot.svg", "sensors.csv", "stems.csv", "summary.json"}));
  EXPECT_EQ(test::split(test::read_text(dir.path() / "stems.csv"), '\n').size(), 3u);
}

// The message must name the file the user asked for (the folder that does not exist).
void expect_error_naming(const std::function<void(const std::filesystem::path&)>& write,
                         const std::filesystem::path& path) {
  try {
    write(path);
    ADD_FAILURE() << "no exception writing " << path;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path.parent_path()));
}

TEST(AtomicWrite, MissingFolderThrowsNamingThePath) {
  test::TempDir dir("missing");
  const auto missing = dir.path() / "no_such_folder";
  expect_error_naming([](const auto& p) { write_stems_csv(p, {}); }, missing / "stems.csv");
  expect_error_naming([](const auto& p) { SensorLog({"a"}).write(p); }, missing / "sensors.csv");
  expect_error_naming([](const auto& p) { write_summary(p, Summary{}); }, missing / "summary.json");
  expect_error_naming([](const auto& p) { write_svg(p, "<svg/>"); }, missing / "plot.svg");
}

}  // namespace
}  // namespace stemsim
