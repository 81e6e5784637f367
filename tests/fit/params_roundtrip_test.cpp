// The written parameter file is a valid contact block: a scenario that names it as `params:`
// reads back the fitted values (interface.md contact parameter block).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fit/contact_fit.hpp"
#include "fit/measurement_csv.hpp"
#include "fit/params_yaml.hpp"
#include "fit/sample_statistics.hpp"
#include "fit/samples_report.hpp"
#include "independent_law.hpp"
#include "scenario/scenario_reader.hpp"
#include "synthetic_test_data.hpp"
#include "temp_dir.hpp"

#include <yaml-cpp/yaml.h>

namespace stemsim {
namespace {

const char* kScenario = R"(name: fitted
materials:
  wheat:
    wall_density: 1500
    youngs_modulus: 5.0e9
    contact:
      steel: {params: fitted/params.yaml}
stems:
  - material: wheat
    length: 0.05
    outer_diameter: 0.0035
    wall_thickness: 0.0005
simulation:
  duration: 0.1
)";

ContactFit fit_of(const test::SyntheticTest& t, FitOptions& o) {
  o.mapping = ContactMapping{TestKind::Plate, t.sample_length};
  o.outer_diameter = 3.5e-3;
  o.wall_thickness = 0.5e-3;
  return fit_contact(parse_measurement_csv(test::synthetic_csv(test::synthetic_rows(t)), "m.csv"),
                     o);
}

void expect_close(double read, double fitted) { EXPECT_NEAR(read, fitted, 1e-7 * fitted); }

TEST(ParamsYaml, ReadBackThroughTheScenarioReader) {
  FitOptions o;
  const ContactFit fit = fit_of(test::wheat_steel_cycles(), o);
  test::TempDir dir;
  const std::string yaml = contact_params_yaml(fit, FitReportContext{"m.csv", o});
  dir.write("fitted/params.yaml", "");
  std::filesystem::create_directories(dir.path() / "fitted");
  dir.write("fitted/params.yaml", yaml);
  const Scenario s = read_scenario(dir.write("scenario.yaml", kScenario));
  const ContactSpec& c = s.materials.at("wheat").contact.at("steel");
  EXPECT_EQ(c.model, "plastic");
  ASSERT_EQ(c.intact.loading.form, LoadingSpec::Form::Curve);
  expect_close(c.intact.loading.curve.k_e, fit.curve.k_e);
  expect_close(c.intact.loading.curve.f_y, fit.curve.f_y);
  expect_close(c.intact.loading.curve.k_p, fit.curve.k_p);
  expect_close(c.intact.loading.curve.d_touch, fit.curve.d_touch);
  expect_close(c.intact.loading.curve.k_d, fit.curve.k_d);
  expect_close(c.intact.plasticity.elastic_limit, fit.plasticity.elastic_limit);
  expect_close(c.intact.plasticity.lambda_p, fit.plasticity.lambda_p);
  expect_close(c.intact.plasticity.unload_exponent, fit.plasticity.unload_exponent);
  // Fit quality is in comments only.
  EXPECT_THAT(yaml, ::testing::HasSubstr("# virgin curve:   R^2 = "));
  EXPECT_THAT(yaml, ::testing::HasSubstr("# whole history:  R^2 = "));
}

TEST(ParamsYaml, WithoutUnloadingTheDefaultsAreStillReadable) {
  test::SyntheticTest t = test::wheat_steel_cycles();
  t.amplitudes_mm = {1.0};
  t.unload = false;
  FitOptions o;
  const ContactFit fit = fit_of(t, o);
  ASSERT_FALSE(fit.plasticity_fitted);
  test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "fitted");
  const std::string yaml = contact_params_yaml(fit, FitReportContext{"m.csv", o});
  dir.write("fitted/params.yaml", yaml);
  const Scenario s = read_scenario(dir.write("scenario.yaml", kScenario));
  const ContactSpec& c = s.materials.at("wheat").contact.at("steel");
  EXPECT_EQ(c.intact.plasticity.lambda_p, 0.0);
  EXPECT_EQ(c.intact.plasticity.unload_exponent, 1.0);
  EXPECT_THAT(yaml, ::testing::HasSubstr("(defaults, not fitted)"));
  EXPECT_THAT(yaml, ::testing::HasSubstr("# note: no unloading branch"));
}

ContactFit fit_of_known(const test::KnownLaw& k, std::uint64_t seed, FitOptions& o) {
  test::PlateTestPlan plan;
  plan.seed = seed;
  o.mapping = ContactMapping{TestKind::Plate, plan.sample_length};
  o.outer_diameter = 3.5e-3;
  o.wall_thickness = 0.5e-3;
  return fit_contact(
      parse_measurement_csv(test::plate_csv(test::plate_record(k, plan)), "m.csv"), o);
}

const ContactSpec& read_back(const test::TempDir& dir, const std::string& yaml, Scenario& s) {
  std::filesystem::create_directories(dir.path() / "fitted");
  dir.write("fitted/params.yaml", yaml);
  s = read_scenario(dir.write("scenario.yaml", kScenario));
  return s.materials.at("wheat").contact.at("steel");
}

TEST(ParamsYaml, CrackAndDamagedSetReadBack) {
  test::KnownLaw k;
  k.d_crack = 4.5e-4;
  k.damaged_factor = 0.7;
  FitOptions o;
  const ContactFit fit = fit_of_known(k, 5, o);
  ASSERT_TRUE(fit.damage.damaged_set);
  test::TempDir dir;
  Scenario s;
  const ContactSpec& c = read_back(dir, contact_params_yaml(fit, FitReportContext{"m.csv", o}), s);
  ASSERT_TRUE(c.has_damage);
  expect_close(c.crack_deformation, fit.damage.crack_deformation);
  EXPECT_EQ(c.bending_factor, 1.0);  // not measured: the reader's default
  ASSERT_TRUE(c.damaged.has_value());
  expect_close(c.damaged->loading.curve.k_e, fit.damage.curve.k_e);
  expect_close(c.damaged->plasticity.lambda_p, fit.damage.plasticity.lambda_p);
}

TEST(ParamsYaml, MeanOfSamplesReadBackAndDistributionsParse) {
  std::vector<ContactFit> fits;
  FitOptions o;
  for (int i = 0; i < 3; ++i) {
    test::KnownLaw k;
    k.f_y *= 1.0 + 0.1 * (i - 1);
    fits.push_back(fit_of_known(k, 30 + std::uint64_t(i), o));
  }
  const std::vector<ParameterColumn> cols = parameter_columns(fits);
  test::TempDir dir;
  Scenario s;
  const ContactSpec& c =
      read_back(dir, mean_params_yaml(fits, {"a.csv", "b.csv", "c.csv"}, cols, "table"), s);
  expect_close(c.intact.loading.curve.f_y, cols[1].mean);
  expect_close(c.intact.plasticity.lambda_p, cols[6].mean);
  // The distributions file: every parameter a number or {dist, mean, sd} with sd >= 0.
  const YAML::Node d = YAML::Load(distributions_yaml({"a.csv"}, cols));
  const YAML::Node f_y = d["loading"]["curve"]["f_y"];
  ASSERT_TRUE(f_y.IsMap());
  EXPECT_EQ(f_y["dist"].as<std::string>(), "normal");
  EXPECT_NEAR(f_y["mean"].as<double>(), cols[1].mean, 1e-6 * cols[1].mean);
  EXPECT_NEAR(f_y["sd"].as<double>(), cols[1].sd, 1e-6 * cols[1].sd);
  EXPECT_TRUE(d["plasticity"]["lambda_p"].IsDefined());
}

}  // namespace
}  // namespace stemsim
