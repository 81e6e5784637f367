// Outputs of a crushing run (issue 4 "Output"; interface.md "Outputs"): stems.csv columns
// d_max, d_p, damaged; the VTK stems carry them as point data; summary.json reports the
// damaged length fraction and the plastic work.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app/run_scenario.hpp"
#include "plastic_fixture.hpp"
#include "temp_dir.hpp"

namespace stemsim {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, sep)) out.push_back(field);
  return out;
}

/// The numbers of the <DataArray Name="name"> inside <PointData> of a .vtp file.
std::vector<double> point_data(const std::string& vtp, const std::string& name) {
  const auto pd = vtp.find("<PointData");
  const auto pd_end = vtp.find("</PointData>");
  const auto at = vtp.find("Name=\"" + name + "\"", pd);
  std::vector<double> values;
  if (pd == std::string::npos || at == std::string::npos || at > pd_end) return values;
  const auto begin = vtp.find('>', at) + 1;
  const auto end = vtp.find("</DataArray>", begin);
  std::stringstream ss(vtp.substr(begin, end - begin));
  double v = 0.0;
  while (ss >> v) values.push_back(v);
  return values;
}

class PlasticOutputs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // A folder of this process: ctest -j runs each test of this suite in its own process,
    // each repeating this run; a shared folder let one process delete another's outputs.
    temp_ = std::make_unique<test::TempDir>("plastic-outputs");
    out_ = temp_->path();
    // One crush of the shipped scenario to a gap reduction of 1.8 mm: d_max = 0.9 mm per
    // contact, past the crack deformation (0.8 mm). Faster plate, no gravity, 5 segments.
    std::vector<std::string> overrides = {
        "simulation.gravity.2=0", "stems.0.segments=5", "output.vtk=true",
        "motion.0.profile.velocity=-0.02", "motion.0.profile.amplitudes.0=0.0018",
        "simulation.duration=0.18", "output.every=0.01",
        "materials.wheat.contact.steel.loading.curve.k_d=5.0e7",
        "materials.wheat.contact.wheat.loading.curve.k_d=5.0e7"};
    // Sanitized build: 100x the mass scaling, 10x the time step.
    if (test::kSanitized) overrides.push_back("simulation.mass_scaling=1.0e4");
    scenario_ = test::load_scenario("machines/plate-press/single-stem-plate.yaml", overrides);
    scenario_.expect.clear();  // the shipped expectations are for the shipped stroke, not this crush
    RunOptions options;
    options.out_dir = out_;
    options.quiet = true;
    outcome_ = run_scenario(scenario_, options);
  }

  static void TearDownTestSuite() { temp_.reset(); }

  static std::unique_ptr<test::TempDir> temp_;
  static fs::path out_;
  static Scenario scenario_;
  static RunOutcome outcome_;
};

std::unique_ptr<test::TempDir> PlasticOutputs::temp_;
fs::path PlasticOutputs::out_;
Scenario PlasticOutputs::scenario_;
RunOutcome PlasticOutputs::outcome_;

TEST_F(PlasticOutputs, StemsCsvHasTheCrushState) {
  ASSERT_EQ(outcome_.exit_code, 0);
  std::ifstream in(out_ / "stems.csv");
  std::string header;
  ASSERT_TRUE(std::getline(in, header));
  const std::vector<std::string> columns = split(header, ',');
  auto column = [&](const std::string& name) {
    return static_cast<int>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  };
  const int c_dmax = column("d_max"), c_dp = column("d_p"), c_damaged = column("damaged");
  ASSERT_LT(c_damaged, static_cast<int>(columns.size())) << header;
  ASSERT_LT(c_dmax, static_cast<int>(columns.size())) << header;
  ASSERT_LT(c_dp, static_cast<int>(columns.size())) << header;
  const PlasticLaw law = test::scenario_law(scenario_, "wheat", "steel");
  const double d_max = 0.9e-3;  // m, half the gap reduction
  const double d_p = law.curves(true).residual(d_max);
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split(line, ',');
    ASSERT_EQ(f.size(), columns.size()) << line;
    EXPECT_NEAR(std::stod(f[c_dmax]) / d_max, 1.0, 0.03) << line;
    EXPECT_NEAR(std::stod(f[c_dp]) / d_p, 1.0, 0.03) << line;
    EXPECT_EQ(f[c_damaged], "1") << line;
    ++rows;
  }
  EXPECT_EQ(rows, 5);
}

TEST_F(PlasticOutputs, VtkStemsCarryTheCrushStateAsPointData) {
  ASSERT_EQ(outcome_.exit_code, 0);
  std::vector<fs::path> frames;
  for (const auto& e : fs::directory_iterator(out_ / "vtk")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("stems_", 0) == 0 && e.path().extension() == ".vtp") frames.push_back(e.path());
  }
  ASSERT_GE(frames.size(), 2u);
  std::sort(frames.begin(), frames.end());
  auto read = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  // First frame: virgin; last frame: crushed and damaged everywhere.
  const std::string first = read(frames.front()), last = read(frames.back());
  for (const char* name : {"d_max", "d_p", "damaged"}) {
    const std::vector<double> v0 = point_data(first, name), v1 = point_data(last, name);
    ASSERT_FALSE(v1.empty()) << name << " missing in " << frames.back();
    ASSERT_EQ(v0.size(), v1.size()) << name;
    for (double v : v0) EXPECT_EQ(v, 0.0) << name << " at t = 0";
    for (double v : v1) EXPECT_GT(v, 0.0) << name << " at the end";
  }
  for (double v : point_data(last, "d_max")) EXPECT_NEAR(v / 0.9e-3, 1.0, 0.03);
  for (double v : point_data(last, "damaged")) EXPECT_EQ(v, 1.0);
}

TEST_F(PlasticOutputs, SummaryReportsDamagedFractionAndPlasticWork) {
  ASSERT_EQ(outcome_.exit_code, 0);
  std::ifstream in(out_ / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  ASSERT_TRUE(summary.contains("damaged_length_fraction")) << summary.dump(2);
  ASSERT_TRUE(summary.contains("plastic_work")) << summary.dump(2);
  EXPECT_DOUBLE_EQ(summary["damaged_length_fraction"].get<double>(), 1.0);
  // Hysteresis area of the law for two contacts (the plate was faster here: 5%).
  const PlasticLaw law = test::scenario_law(scenario_, "wheat", "steel");
  const double area = 2.0 * 0.05 * law.curves(false).plastic_work(0.9e-3);
  EXPECT_GT(summary["plastic_work"].get<double>(), 0.0);
  EXPECT_NEAR(summary["plastic_work"].get<double>() / area, 1.0, test::kSanitized ? 0.1 : 0.05);
}

}  // namespace
}  // namespace stemsim
