// The written parameter file is a valid contact block: a scenario that names it as `params:`
// reads back the fitted values (interface.md contact parameter block).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fit/contact_fit.hpp"
#include "fit/measurement_csv.hpp"
#include "fit/params_yaml.hpp"
#include "scenario/scenario_reader.hpp"
#include "synthetic_test_data.hpp"
#include "temp_dir.hpp"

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

}  // namespace
}  // namespace stemsim
