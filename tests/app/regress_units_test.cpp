// Units of regress and sweep: in-place YAML edits, golden-curve errors, grid combinations.
#include <gtest/gtest.h>

#include <cmath>

#include "app/golden_curve.hpp"
#include "app/regress_update.hpp"
#include "app/sweep_grid.hpp"
#include "app/yaml_inplace_edit.hpp"
#include "core/input_error.hpp"

namespace {

using namespace stemsim;

TEST(YamlInplaceEdit, ReplacesOnlyTheScalarsKeepingCommentsAndStyle) {
  const std::string text =
      "# head\nname: x   # the name\nexpect:\n  - {metric: a, value: 1.5, rel_tol: 0.1}  # flow\n"
      "  - metric: b\n    value: \"2\"   # quoted\n    abs_tol: 0\n";
  std::vector<ScalarChange> changes;
  const std::string out = edit_scalars(
      text, "f.yaml", {{{"expect", "0", "value"}, "3.25"}, {{"expect", "1", "value"}, "7"}}, changes);
  EXPECT_EQ(out,
            "# head\nname: x   # the name\nexpect:\n  - {metric: a, value: 3.25, rel_tol: 0.1}  # flow\n"
            "  - metric: b\n    value: 7   # quoted\n    abs_tol: 0\n");
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[0].old_text, "1.5");
  EXPECT_EQ(changes[0].line, 4);
  EXPECT_EQ(changes[1].old_text, "\"2\"");
  EXPECT_EQ(changes[1].line, 6);
}

TEST(YamlInplaceEdit, AMissingKeyNamesFileAndKey) {
  std::vector<ScalarChange> changes;
  try {
    edit_scalars("expect:\n  - {metric: a}\n", "f.yaml", {{{"expect", "0", "value"}, "1"}}, changes);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expect.0.value"), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), "f.yaml");
  }
}

TEST(UpdateText, ShortestTextWithinOnePercentOfTheTolerance) {
  EXPECT_EQ(update_text(30.195244137171827, 0.6), "30.2");
  EXPECT_EQ(update_text(30.195244137171827, 0.0), "30.195244137171827");
  EXPECT_EQ(update_text(-1.5390797688488075e-05, 3e-7), "-1.539e-05");
}

TEST(GoldenCurve, ErrorsAreRelativeToTheReferencePeakOnItsX) {
  const std::vector<double> run_x{0, 1, 2, 3}, run_y{0, 10, 20, 30};
  // The run interpolated at 0.5, 1.5, 2.5: 5, 15, 25; the reference is 1 higher everywhere.
  const CurveComparison c = compare_curve(run_x, run_y, {0.5, 1.5, 2.5}, {6, 16, 26});
  EXPECT_EQ(c.compared, 3);
  EXPECT_EQ(c.outside, 0);
  EXPECT_DOUBLE_EQ(c.peak, 26);
  EXPECT_DOUBLE_EQ(c.rms, 1.0 / 26);
  EXPECT_DOUBLE_EQ(c.max, 1.0 / 26);
  // A decreasing x works the same; a reference beyond the run counts as outside.
  const CurveComparison d = compare_curve({3, 2, 1, 0}, {30, 20, 10, 0}, {1.5, 4.0}, {15, 40});
  EXPECT_EQ(d.compared, 1);
  EXPECT_EQ(d.outside, 1);
  EXPECT_DOUBLE_EQ(d.max, 0.0);
  EXPECT_FALSE(strictly_monotone({0, 1, 1, 2}));
  EXPECT_TRUE(strictly_monotone({0, -1, -2}));
}

TEST(SweepGrid, CombinationsInOrderNamedByTheirValues) {
  const auto c = grid_combinations({parse_grid_axis("materials.wheat.youngs_modulus=4e9,5e9"),
                                    parse_grid_axis("simulation.duration=0.1,0.2,0.3")});
  ASSERT_EQ(c.size(), 6u);
  EXPECT_EQ(c[0].folder, "youngs_modulus=4e9_duration=0.1");
  EXPECT_EQ(c[5].folder, "youngs_modulus=5e9_duration=0.3");
  EXPECT_EQ(c[4].overrides(),
            (std::vector<std::string>{"materials.wheat.youngs_modulus=5e9", "simulation.duration=0.2"}));
  // Two keys with the same last part: the folder names use the whole keys.
  const auto d = grid_combinations({parse_grid_axis("a.k=1,2"), parse_grid_axis("b.k=3")});
  EXPECT_EQ(d[1].folder, "a.k=2_b.k=3");
  EXPECT_THROW(parse_grid_axis("simulation.duration"), InputError);
  EXPECT_THROW(parse_grid_axis("k=1,,2"), InputError);
  EXPECT_THROW(parse_grid_axis("k=1,1"), InputError);
}

}  // namespace

// The `expect:` entries as the scenario reader takes them: strict, with file, line and key.
#include "regress_fixture.hpp"
#include "scenario/scenario_reader.hpp"

namespace {

std::string refusal(const std::string& expect) {
  stemsim::test::TempDir dir("expect");
  const auto file = dir.write("s.yaml", stemsim::test::tiny_cantilever("c", "expect:\n" + expect));
  try {
    stemsim::read_scenario(file);
  } catch (const stemsim::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ExpectReading, KindsAreReadWithTheirKeys) {
  stemsim::test::TempDir dir("expect");
  const auto file = dir.write(
      "s.yaml", stemsim::test::tiny_cantilever(
                    "c", "expect:\n  - {metric: steps, value: 3, abs_tol: 1}\n"
                         "  - {metric: steps, max: 9}\n"
                         "  - {curve: a.fz, x: time, reference: golden/r.csv, max_tol: 0.03}\n"));
  const stemsim::Scenario s = stemsim::read_scenario(file);
  ASSERT_EQ(s.expect.size(), 3u);
  EXPECT_EQ(s.expect[0].kind, stemsim::ExpectSpec::Kind::Value);
  EXPECT_EQ(s.expect[1].kind, stemsim::ExpectSpec::Kind::Range);
  EXPECT_FALSE(s.expect[1].min.has_value());
  EXPECT_EQ(*s.expect[1].max, 9.0);
  EXPECT_EQ(s.expect[2].kind, stemsim::ExpectSpec::Kind::Curve);
  EXPECT_EQ(s.expect[2].reference, (dir / "golden/r.csv").lexically_normal().string());
  EXPECT_EQ(s.expect[2].max_tol, 0.03);
  EXPECT_FALSE(std::isfinite(s.expect[2].rms_tol));
}

TEST(ExpectReading, BadEntriesNameTheKeyAndWhatWasExpected) {
  EXPECT_NE(refusal("  - {metric: steps, value: 1, min: 0}\n").find("expect.0"), std::string::npos);
  EXPECT_NE(refusal("  - {metric: steps, value: 1, min: 0}\n").find("value"), std::string::npos);
  EXPECT_NE(refusal("  - {metric: steps, min: 2, max: 1}\n").find("a number >= min (2)"),
            std::string::npos);
  EXPECT_NE(refusal("  - {curve: a.fz, x: time, reference: r.csv}\n").find("rms_tol and/or max_tol"),
            std::string::npos);
  EXPECT_NE(refusal("  - {curve: a.fz, reference: r.csv, rms_tol: 0.1}\n").find("expect.0.x"),
            std::string::npos);
  EXPECT_NE(refusal("  - {curve: a.fz, x: time, reference: r.csv, rms_tol: -1}\n").find("> 0"),
            std::string::npos);
}

TEST(RunExpectations, AMissingMetricIsExit2AfterTheOutputsAreWritten) {
  stemsim::test::TempDir dir("expect");
  const auto file = dir.write("s.yaml", stemsim::test::tiny_cantilever(
                                            "c", "expect:\n  - {metric: probes.nope.dz, value: 1}\n"));
  const auto r = stemsim::test::run_stemsim("run " + file.string() + " --quiet --out " +
                                            (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("s.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("expect.0.metric"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'probes.nope.dz' (no such metric)"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "summary.json"));
}

}  // namespace
