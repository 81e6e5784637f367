// The VTK series is read back by VTK itself (python3-vtk9's vtkXMLPolyDataReader via
// tests/output/read_vtk.py), and the .pvd lists exactly the frames written so far.
#include "output/vtk_series.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <stdexcept>

#include "output/vtk_xml.hpp"
#include "test_util.hpp"

namespace stemsim {
namespace {

// A straight stem of `n` segments along x, crushed most in the middle.
std::vector<SegmentRecord> stem(int index, int n, double peak_d_max) {
  std::vector<SegmentRecord> out;
  for (int i = 0; i < n; ++i) {
    SegmentRecord r;
    r.stem = index;
    r.segment = i;
    r.p0 = Vec3(0.005 * i, 0.01 * index, 0.00175);
    r.p1 = Vec3(0.005 * (i + 1), 0.01 * index, 0.00175);
    r.radius = 0.00175;
    r.d_max = i == n / 2 ? peak_d_max : 0.25 * peak_d_max;
    r.d_p = 0.5 * r.d_max;
    r.damaged = i == n / 2;
    out.push_back(r);
  }
  return out;
}

std::vector<SurfaceRecord> plates(double z) {
  SurfaceRecord square{"top_plate",
                       {Vec3(0, 0, z), Vec3(0.1, 0, z), Vec3(0.1, 0.1, z), Vec3(0, 0.1, z)},
                       {{0, 1, 2}, {0, 2, 3}}};
  SurfaceRecord triangle{"base", {Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0, 0.1, 0)}, {{0, 2, 1}}};
  return {square, triangle};
}

// "stems frame=0 time=0 points=6 cells=3 d_max=..." -> {"series": "stems", "frame": "0", ...}
std::vector<std::map<std::string, std::string>> parse_reader_output(const std::string& text) {
  std::vector<std::map<std::string, std::string>> rows;
  for (const std::string& line : test::split(text, '\n')) {
    std::map<std::string, std::string> row;
    const auto words = test::split(line, ' ');
    if (words.empty()) continue;
    row["series"] = words[0];
    for (std::size_t i = 1; i < words.size(); ++i) {
      const auto eq = words[i].find('=');
      if (eq != std::string::npos) row[words[i].substr(0, eq)] = words[i].substr(eq + 1);
    }
    rows.push_back(row);
  }
  return rows;
}

// Runs the reader; returns false (test skipped) when the system python has no vtk.
bool read_series(const std::filesystem::path& dir,
                 std::vector<std::map<std::string, std::string>>& rows) {
  const test::CliResult r = test::run_command(test::reader_command("series", dir));
  const std::string& out = r.output;
  if (r.exit_code == 3 && out.find("NO_VTK") != std::string::npos) return false;
  EXPECT_EQ(r.exit_code, 0) << out;
  rows = parse_reader_output(out);
  return true;
}

// "lo,hi" as printed by the reader (Python float repr, exact round trip) -> numbers.
std::pair<double, double> range_of(const std::string& text) {
  const auto parts = test::split(text, ',');
  EXPECT_EQ(parts.size(), 2u) << text;
  if (parts.size() != 2) return {NAN, NAN};
  return {std::stod(parts[0]), std::stod(parts[1])};
}

std::pair<double, double> range(double lo, double hi) { return {lo, hi}; }

TEST(VtkSeries, TwoFramesReadBackByVtk) {
  test::TempDir dir("vtk");
  VtkSeries series(dir.path(), /*index_interval=*/0.0);  // the .pvd files after every frame
  EXPECT_EQ(series.directory(), dir.path() / "vtk");

  auto frame0 = stem(0, 3, 2e-4);
  series.write_frame(0.0, frame0, plates(0.004));
  std::vector<std::map<std::string, std::string>> rows;
  if (!read_series(series.directory(), rows)) {
    GTEST_SKIP() << "/usr/bin/python3 has no vtk module (install python3-vtk9)";
  }
  // A run killed now leaves a valid one-frame series: the stems and one part per link.
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0]["series"], "stems");
  EXPECT_EQ(rows[0]["points"], "6");
  EXPECT_EQ(rows[0]["cells"], "3");
  EXPECT_EQ(range_of(rows[0]["d_max"]), range(0.5e-4, 2e-4));

  auto frame1 = stem(0, 5, 3e-4);
  const auto second = stem(1, 5, 1e-4);
  frame1.insert(frame1.end(), second.begin(), second.end());
  series.write_frame(0.0125, frame1, plates(0.003));
  EXPECT_EQ(series.frames_written(), 2u);
  ASSERT_TRUE(read_series(series.directory(), rows));
  ASSERT_EQ(rows.size(), 6u);  // stems 0, 1 then links of frame 0 (parts 0, 1) and frame 1
  const auto& s1 = rows[1];
  EXPECT_EQ(s1.at("series"), "stems");
  EXPECT_EQ(s1.at("frame"), "1");
  EXPECT_DOUBLE_EQ(std::stod(s1.at("time")), 0.0125);
  EXPECT_EQ(s1.at("points"), "20");
  EXPECT_EQ(s1.at("cells"), "10");
  EXPECT_EQ(range_of(s1.at("d_max")), range(0.25e-4, 3e-4));
  EXPECT_EQ(range_of(s1.at("radius")), range(0.00175, 0.00175));
  EXPECT_EQ(range_of(s1.at("stem")), range(0, 1));
  for (int frame = 0; frame < 2; ++frame) {
    for (int part = 0; part < 2; ++part) {
      SCOPED_TRACE(frame * 10 + part);
      const auto& links = rows[2 + 2 * frame + part];
      EXPECT_EQ(links.at("series"), "links");
      EXPECT_EQ(links.at("frame"), std::to_string(frame));
      EXPECT_EQ(links.at("part"), std::to_string(part));
      EXPECT_EQ(links.at("points"), part == 0 ? "4" : "3");  // the square, the triangle
      EXPECT_EQ(links.at("cells"), part == 0 ? "2" : "1");
      EXPECT_EQ(range_of(links.at("link_id")), range(part, part));
    }
  }
  // The square moved (z 4 mm -> 3 mm): a file per frame; the triangle did not: its first file
  // serves both frames.
  EXPECT_NE(rows[2].at("file"), rows[4].at("file"));
  EXPECT_EQ(rows[3].at("file"), rows[5].at("file"));
  for (const auto& entry : std::filesystem::directory_iterator(series.directory())) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
  EXPECT_TRUE(std::filesystem::exists(series.directory() / "stems_000001.vtp"));
  EXPECT_TRUE(std::filesystem::exists(series.directory() / "link0_000001.vtp"));
  EXPECT_FALSE(std::filesystem::exists(series.directory() / "link1_000001.vtp"));
}

// Between rewrites of the .pvd files (a wall-time interval) the series on disk is the one of
// the last rewrite, every file it names written; write_index() brings it up to date.
TEST(VtkSeries, PvdIsRewrittenAfterTheFirstFrameAndOnRequest) {
  test::TempDir dir("vtk_index");
  VtkSeries series(dir.path(), /*index_interval=*/1e9);
  series.write_frame(0.0, stem(0, 3, 2e-4), plates(0.004));
  series.write_frame(0.01, stem(0, 3, 2e-4), plates(0.003));
  std::vector<std::map<std::string, std::string>> rows;
  if (!read_series(series.directory(), rows)) GTEST_SKIP() << "no vtk in /usr/bin/python3";
  ASSERT_EQ(rows.size(), 3u);  // frame 0: the stems and two links
  EXPECT_TRUE(std::filesystem::exists(series.directory() / "stems_000001.vtp"));
  series.write_index();
  ASSERT_TRUE(read_series(series.directory(), rows));
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[1].at("frame"), "1");
  EXPECT_DOUBLE_EQ(std::stod(rows[1].at("time")), 0.01);
}

TEST(VtkSeries, EmptyFrameIsStillReadable) {
  test::TempDir dir("vtk_empty");
  VtkSeries series(dir.path());
  series.write_frame(0.5, {}, {});
  std::vector<std::map<std::string, std::string>> rows;
  if (!read_series(series.directory(), rows)) GTEST_SKIP() << "no vtk in /usr/bin/python3";
  ASSERT_EQ(rows.size(), 1u);  // the stems; no link, no link part
  EXPECT_EQ(rows[0]["points"], "0");
  EXPECT_EQ(rows[0]["cells"], "0");
}

TEST(VtkSeries, TriangleIndexOutsideItsSurfaceIsRejectedNamingTheLink) {
  SurfaceRecord bad{"top_plate", {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()}, {{0, 1, 3}}};
  try {
    format_links_vtp(0.0, {bad});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("top_plate"), std::string::npos) << e.what();
  }
}

TEST(VtkSeries, PvdNumbersThePartsOfEachTimestep) {
  const std::string pvd = format_pvd({{0.0, "a.vtp"}, {0.0, "b.vtp"}, {0.1, "c.vtp"}, {0.1, "b.vtp"}}, 2);
  for (const char* entry : {"timestep=\"0\" group=\"\" part=\"0\" file=\"a.vtp\"",
                            "timestep=\"0\" group=\"\" part=\"1\" file=\"b.vtp\"",
                            "timestep=\"0.10000000000000001\" group=\"\" part=\"0\" file=\"c.vtp\"",
                            "timestep=\"0.10000000000000001\" group=\"\" part=\"1\" file=\"b.vtp\""})
    EXPECT_NE(pvd.find(entry), std::string::npos) << entry << "\n" << pvd;
}

TEST(VtkSeries, PvdListsEveryTimestepInOrder) {
  const std::string pvd = format_pvd({{0.0, "a_000000.vtp"}, {0.1, "a_000001.vtp"}});
  const auto first = pvd.find("timestep=\"0\" group=\"\" part=\"0\" file=\"a_000000.vtp\"");
  const auto second =
      pvd.find("timestep=\"0.10000000000000001\" group=\"\" part=\"0\" file=\"a_000001.vtp\"");
  EXPECT_NE(first, std::string::npos) << pvd;
  EXPECT_NE(second, std::string::npos) << pvd;
  EXPECT_LT(first, second);
}

}  // namespace
}  // namespace stemsim
