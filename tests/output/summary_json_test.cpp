// summary.json: every key of interface.md "Outputs" is there, derived numbers are right,
// summary_metric finds nested (and dotted) keys, expectations compare with tolerances.
#include "output/summary_json.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_util.hpp"

namespace stemsim {
namespace {

using nlohmann::json;

Summary example() {
  Summary s;
  s.scenario = "single-stem-plate";
  s.time_step = 2e-7;
  s.time_step_limit = 6e-7;
  s.steps = 1000;
  s.simulated_time = 2e-4;
  s.wall_time = 2.0;
  s.segments = 100;
  s.threads = 2;
  s.energy = {1.0, 2.0, 0.25, 0.5, 0.125, 3.875, 1e-3};
  s.peak_force = {{"top_plate", 12.5}, {"arm.left", 3.0}};
  s.stage_time = {{"contacts", 1.25}, {"integrate", 0.5}};
  s.damaged_length_fraction = 0.1;
  s.mass_scaling = 100.0;
  s.kinetic_to_elastic_ratio = 0.01;
  s.extra["tip_deflection"] = -0.0021;
  s.extra["beam"]["e_fit"] = 5e9;
  return s;
}

TEST(SummaryJson, HasEveryKeyOfTheInterface) {
  const json j = summary_to_json(example());
  for (const char* key :
       {"scenario", "version", "time_step", "time_step_limit", "steps", "simulated_time",
        "wall_time", "segments", "segment_steps_per_second", "threads", "energy", "peak_force",
        "stage_time", "damaged_length_fraction", "plastic_work", "mass_scaling",
        "kinetic_to_elastic_ratio", "expect", "extra"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_FALSE(j.contains("bulk_density"));  // only where there is a region
  for (const char* key : {"kinetic", "elastic", "dissipated", "external_work", "balance_error"}) {
    EXPECT_TRUE(j["energy"].contains(key)) << key;
  }
  for (const char* key : {"damping", "friction", "plastic"}) {
    EXPECT_TRUE(j["energy"]["dissipated"].contains(key)) << key;
  }
  EXPECT_EQ(j["version"], STEMSIM_VERSION);
  EXPECT_TRUE(j["expect"].is_array());
}

TEST(SummaryJson, DerivedNumbers) {
  Summary s = example();
  s.bulk_density = 85.0;
  const json j = summary_to_json(s);
  EXPECT_DOUBLE_EQ(j["segment_steps_per_second"].get<double>(), 100.0 * 1000.0 / 2.0);
  EXPECT_DOUBLE_EQ(j["plastic_work"].get<double>(), 0.125);
  EXPECT_DOUBLE_EQ(j["bulk_density"].get<double>(), 85.0);
  s.wall_time = 0.0;
  EXPECT_EQ(summary_to_json(s)["segment_steps_per_second"].get<double>(), 0.0);
  s.energy.balance_error = NAN;
  EXPECT_TRUE(summary_to_json(s)["energy"]["balance_error"].is_null());
}

TEST(SummaryJson, WrittenFileParsesBackPrettyPrinted) {
  test::TempDir dir("summary");
  Summary s = example();
  s.expect.push_back(
      evaluate_expectation(summary_to_json(s), "peak_force.top_plate", 12.0, 0.05, 0.0));
  write_summary(dir.path() / "summary.json", s);
  const std::string text = test::read_text(dir.path() / "summary.json");
  EXPECT_NE(text.find("\n  \"energy\": {\n"), std::string::npos) << "not pretty-printed";
  const json back = json::parse(text);
  EXPECT_EQ(back, summary_to_json(s));
  EXPECT_EQ(back["expect"][0]["metric"], "peak_force.top_plate");
  EXPECT_EQ(back["expect"][0]["value"].get<double>(), 12.5);
  EXPECT_EQ(back["expect"][0]["expected"].get<double>(), 12.0);
  EXPECT_TRUE(back["expect"][0]["passed"].get<bool>());  // |12.5 - 12| <= 0.05 * 12
}

TEST(SummaryMetric, FindsNestedKeysAndNothingElse) {
  const json j = summary_to_json(example());
  EXPECT_EQ(summary_metric(j, "peak_force.top_plate"), 12.5);
  EXPECT_EQ(summary_metric(j, "peak_force.arm.left"), 3.0);  // link name with a dot
  EXPECT_EQ(summary_metric(j, "energy.dissipated.plastic"), 0.125);
  EXPECT_EQ(summary_metric(j, "extra.tip_deflection"), -0.0021);
  EXPECT_EQ(summary_metric(j, "extra.beam.e_fit"), 5e9);
  EXPECT_EQ(summary_metric(j, "steps"), 1000.0);
  EXPECT_EQ(summary_metric(j, "stage_time.contacts"), 1.25);
  EXPECT_EQ(summary_metric(j, "peak_force.bottom_plate"), std::nullopt);
  EXPECT_EQ(summary_metric(j, "energy.dissipated"), std::nullopt);  // an object
  EXPECT_EQ(summary_metric(j, "scenario"), std::nullopt);           // a string
  EXPECT_EQ(summary_metric(j, "energy.kinetic.x"), std::nullopt);
  EXPECT_EQ(summary_metric(j, "peak_force."), std::nullopt);
  EXPECT_EQ(summary_metric(j, ""), std::nullopt);
  const json with_expect = json{{"expect", json::array({json{{"value", 4.0}, {"passed", true}}})}};
  EXPECT_EQ(summary_metric(with_expect, "expect.0.value"), 4.0);
  EXPECT_EQ(summary_metric(with_expect, "expect.0.passed"), 1.0);
  EXPECT_EQ(summary_metric(with_expect, "expect.1.value"), std::nullopt);
}

TEST(Expectation, RelativeAndAbsoluteTolerances) {
  const json j{{"peak_force", {{"top_plate", 10.4}}}, {"zero", 0.003}, {"bad", nullptr}};
  EXPECT_TRUE(evaluate_expectation(j, "peak_force.top_plate", 10.0, 0.05, 0.0).passed);
  EXPECT_FALSE(evaluate_expectation(j, "peak_force.top_plate", 10.0, 0.03, 0.0).passed);
  EXPECT_FALSE(evaluate_expectation(j, "peak_force.top_plate", 10.0, 0.0, 0.0).passed);
  EXPECT_TRUE(evaluate_expectation(j, "peak_force.top_plate", 10.0, 0.0, 0.5).passed);
  // Near zero a relative tolerance alone cannot pass; the absolute one does.
  EXPECT_FALSE(evaluate_expectation(j, "zero", 0.0, 0.5, 0.0).passed);
  EXPECT_TRUE(evaluate_expectation(j, "zero", 0.0, 0.5, 0.005).passed);
  const ExpectResult missing = evaluate_expectation(j, "peak_force.arm", 1.0, 1.0, 1.0);
  EXPECT_FALSE(missing.passed);
  EXPECT_EQ(missing.value, std::nullopt);
  EXPECT_FALSE(evaluate_expectation(j, "bad", 0.0, 1.0, 1.0).passed);
}

}  // namespace
}  // namespace stemsim
