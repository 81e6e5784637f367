// `--set key.path=value` overrides change the tree before the schema read.
#include "full_scenario.hpp"

namespace stemsim::test {
namespace {

using ::testing::HasSubstr;

class Overrides : public ::testing::Test {
 protected:
  void SetUp() override { file = write_full_scenario(dir); }
  Scenario read(const std::vector<std::string>& overrides) {
    return read_scenario(file, overrides);
  }
  TempDir dir;
  std::filesystem::path file;
};

TEST_F(Overrides, MapKeyOfTheScenario) {
  const Scenario s = read({"simulation.duration=0.2", "materials.barley.contact.steel.k=3.5e4"});
  EXPECT_DOUBLE_EQ(s.simulation.duration, 0.2);
  EXPECT_DOUBLE_EQ(s.materials.at("barley").contact.at("steel").k, 3.5e4);
}

TEST_F(Overrides, SequenceIndex) {
  const Scenario s = read({"stems.1.count=7", "motion.0.profile.velocity=-0.01"});
  EXPECT_EQ(s.stems[1].count, 7);
  EXPECT_EQ(s.stems[0].count, 3);
  EXPECT_DOUBLE_EQ(s.motion[0].profile.velocity, -0.01);
}

TEST_F(Overrides, IntoTheParamsFile) {
  const Scenario s = read({"materials.wheat.contact.steel.loading.curve.k_e=2.0e4"});
  EXPECT_DOUBLE_EQ(s.materials.at("wheat").contact.at("steel").intact.loading.curve.k_e, 2.0e4);
  // The untouched damaged curve of the same file keeps its value.
  EXPECT_DOUBLE_EQ(s.materials.at("wheat").contact.at("steel").damaged->loading.curve.k_e, 3.0e6);
}

TEST_F(Overrides, LeftOutLevelsWhenUnambiguous) {
  // interface.md writes `materials.wheat.contact.curve.k_e`: only wheat-steel has an intact
  // curve, so the short path names one value.
  const Scenario s = read(
      {"materials.wheat.contact.curve.k_e=1.5e6", "materials.barley.contact.sample_length=0.02"});
  EXPECT_DOUBLE_EQ(s.materials.at("wheat").contact.at("steel").intact.loading.curve.k_e, 1.5e6);
  EXPECT_DOUBLE_EQ(s.materials.at("barley").contact.at("wheat").intact.loading.sample_length, 0.02);
}

TEST_F(Overrides, NearestMatchWinsOverTheDamagedSet) {
  // wheat-steel has an intact curve (loading.curve) and a damaged one deeper down.
  const Scenario s = read({"materials.wheat.contact.steel.k_e=1.0e5"});
  const ContactSpec& c = s.materials.at("wheat").contact.at("steel");
  EXPECT_DOUBLE_EQ(c.intact.loading.curve.k_e, 1.0e5);
  EXPECT_DOUBLE_EQ(c.damaged->loading.curve.k_e, 3.0e6);
}

TEST_F(Overrides, AmbiguousShortPathIsRefused) {
  // Two stem groups: `stems.count` names two values equally near.
  const auto e = read_error(file, {"stems.count=5"});
  expect_names(e, "--set", 0, "stems.count");
  EXPECT_THAT(e->what(), HasSubstr("stems.0.count, stems.1.count"));
}

TEST_F(Overrides, AddsAnOptionalKeyTheFileLeavesOut) {
  const std::string text = replace(kFullScenario, "  seed: 42\n", "");
  const auto path = write_full_scenario(dir, text);
  EXPECT_EQ(read_scenario(path, {"simulation.seed=7"}).simulation.seed, 7u);
}

TEST_F(Overrides, ValuesAreParsedAsYaml) {
  const Scenario s = read({"simulation.gravity=[0, 0, -1.62]", "output.vtk=true"});
  EXPECT_TRUE(s.simulation.gravity.isApprox(Vec3(0, 0, -1.62)));
  EXPECT_TRUE(s.output.vtk);
}

TEST_F(Overrides, KeyThatDoesNotExist) {
  expect_names(read_error(file, {"simulation.no_such_key=1"}), "--set", 0,
               "simulation.no_such_key");
  expect_names(read_error(file, {"nothing.here=1"}), "--set", 0, "nothing.here");
  expect_names(read_error(file, {"stems.5.count=1"}), "--set", 0, "stems.5.count");
  expect_names(read_error(file, {"simulation.duration"}), "--set", 0, "simulation.duration");
}

TEST_F(Overrides, OverriddenValuesAreValidatedAndBlamedOnSet) {
  const auto e = read_error(file, {"simulation.duration=-1"});
  expect_names(e, "--set", 0, "simulation.duration");
  EXPECT_THAT(e->what(), HasSubstr("expected a number > 0, got '-1'"));
  expect_names(read_error(file, {"materials.wheat.contact.steel.plasticity.lambda_p=1"}), "--set",
               0, "materials.wheat.contact.steel.plasticity.lambda_p");
}

}  // namespace
}  // namespace stemsim::test
