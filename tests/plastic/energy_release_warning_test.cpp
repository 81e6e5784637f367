// A crush past d_touch with a steep densification slope: the law's unloading branch would
// return more energy than the loading put in (negative plastic work). The run still
// completes, and says so: summary.json extra.warnings names the material pair and the onset.
// A crush that stays below the onset gets no warning.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/run_scenario.hpp"
#include "plastic_fixture.hpp"
#include "temp_dir.hpp"

namespace stemsim {
namespace {

/// The shipped single-stem plate crush to `gap_reduction` (m), faster plate, 5 segments.
Scenario crush_scenario(double gap_reduction) {
  std::vector<std::string> overrides = {
      "simulation.gravity.2=0", "stems.0.segments=5", "output.vtk=false",
      "motion.0.profile.velocity=-0.02",
      "motion.0.profile.amplitudes.0=" + std::to_string(gap_reduction),
      "simulation.duration=" + std::to_string(gap_reduction / 0.02 * 2.0 + 0.01),
      "output.every=0.01",
      "materials.wheat.contact.steel.loading.curve.k_d=5.0e7",
      "materials.wheat.contact.wheat.loading.curve.k_d=5.0e7"};
  if (test::kSanitized) overrides.push_back("simulation.mass_scaling=1.0e4");
  Scenario sc = test::load_scenario("machines/plate-press/single-stem-plate.yaml", overrides);
  sc.expect.clear();  // the shipped expectations are for the shipped stroke, not this crush
  return sc;
}

RunOutcome run(const Scenario& sc, const test::TempDir& out) {
  RunOptions options;
  options.out_dir = out.path();
  options.quiet = true;
  return run_scenario(sc, options);
}

TEST(EnergyReleaseWarning, CrushPastTheOnsetIsReported) {
  const test::TempDir out("energy-release");
  // d_max = 1.4 mm per contact, past d_touch = 1.25 mm.
  const Scenario sc = crush_scenario(2.8e-3);
  const PlasticLaw law = test::scenario_law(sc, "wheat", "steel");
  const double onset = law.curves(false).energy_release_onset(3.5e-3);  // m, up to D
  ASSERT_LT(onset, 1.4e-3) << "the test needs a law whose onset the crush passes";
  ASSERT_GT(onset, 1.0e-3);
  const RunOutcome r = run(sc, out);
  ASSERT_EQ(r.exit_code, 0);
  const auto& extra = r.summary["extra"];
  ASSERT_TRUE(extra.contains("warnings")) << extra.dump(2);
  ASSERT_EQ(extra["warnings"].size(), 1u) << extra.dump(2);
  const std::string w = extra["warnings"][0].get<std::string>();
  EXPECT_EQ(w.rfind("materials.wheat.contact.steel", 0), 0u) << w;
  EXPECT_NE(w.find(fmt::format("past {:.3g} mm", onset * 1e3)), std::string::npos) << w;
  EXPECT_NE(w.find("plasticity.lambda_p"), std::string::npos) << w;
}

TEST(EnergyReleaseWarning, CrushBelowTheOnsetIsNot) {
  const test::TempDir out("energy-release");
  const RunOutcome r = run(crush_scenario(1.8e-3), out);  // d_max = 0.9 mm
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_FALSE(r.summary["extra"].contains("warnings")) << r.summary["extra"].dump(2);
}

}  // namespace
}  // namespace stemsim
