// The adaptive time step against the fixed one (issue 13 item 2, README "Time step"): the
// shipped default plate cycle and a crossed bed pressed, released and pressed again give the
// same peak force and plastic work within 0.5 %, a closed energy balance, and fewer steps.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "crossed_bed.hpp"
#include "repo_paths.hpp"
#include "step_fixture.hpp"
#include "temp_dir.hpp"

namespace stemsim::test {
namespace {

void expect_same_figures(const RunFigures& fixed, const RunFigures& adaptive) {
  EXPECT_NEAR(adaptive.peak_force, fixed.peak_force, 0.005 * fixed.peak_force);
  EXPECT_NEAR(adaptive.plastic_work, fixed.plastic_work, 0.005 * fixed.plastic_work);
  EXPECT_LT(adaptive.balance_error, 0.01);
  EXPECT_LT(fixed.balance_error, 0.01);
  // The run took fewer steps; the fixed one had one length.
  EXPECT_LT(adaptive.steps, fixed.steps);
  EXPECT_EQ(fixed.shortest, fixed.longest);
}

TEST(AdaptiveStep, DefaultPlateCycleGivesTheFixedStepsPeakForceAndPlasticWork) {
  if (kSanitized) GTEST_SKIP() << "two plate cycles of ~1e5 steps: Release build only";
  // The shipped default run (its laws, its mass scaling) at four times the plate speed: the
  // three load-unload cycles, the last one on the virgin curve past the earlier d_max.
  const std::vector<std::string> faster{"motion.0.profile.velocity=-0.02", "simulation.duration=0.24",
                                        "output.vtk=false"};
  // The file ships with `time_step: adaptive`; the fixed-step reference asks for `auto`.
  const Scenario fixed = load_scenario("machines/plate-press/single-stem-plate.yaml",
                                       with(faster, "simulation.time_step=auto"));
  const Scenario adaptive = load_scenario("machines/plate-press/single-stem-plate.yaml", faster);
  ASSERT_TRUE(adaptive.simulation.adaptive_time_step);
  ASSERT_FALSE(fixed.simulation.adaptive_time_step);
  const RunFigures f = run_figures(fixed), a = run_figures(adaptive);
  EXPECT_GT(f.peak_force, 25.0);  // N: the stem was pressed onto its plateau (30 N at 5 mm/s)
  expect_same_figures(f, a);
  // A lone straw's joints set the step here (their springs are far stiffer than the flat
  // contacts' tangents): the adaptive step is the joints' limit throughout.
  std::printf("plate cycle: fixed %lld steps, adaptive %lld (%.3g-%.3g s); peak %.5g / %.5g N, "
              "plastic work %.5g / %.5g J\n",
              f.steps, a.steps, a.shortest, a.longest, f.peak_force, a.peak_force,
              f.plastic_work, a.plastic_work);
}

TEST(AdaptiveStep, CrossedBedGivesTheFixedStepsPeakForceAndPlasticWork) {
  if (kSanitized) GTEST_SKIP() << "a 96-segment bed over ~2000 steps twice: Release build only";
  // Twelve straws in two crossed layers on the plate press, pressed, partly released and
  // pressed again deeper (tests/checkpoint/crossed_bed.hpp): crossings, friction between the
  // straws and against the plates, history built up before the second loading.
  TempDir dir("adaptive-bed");
  dir.write("press.csv", kCrossedBedPressTable);
  dir.write("bed.yaml", crossed_bed_yaml(0.05, 1.0));
  const Scenario fixed = read_scenario(dir / "bed.yaml", {"output.vtk=false"});
  const Scenario adaptive =
      read_scenario(dir / "bed.yaml", {"output.vtk=false", "simulation.time_step=adaptive"});
  const RunFigures f = run_figures(fixed), a = run_figures(adaptive);
  EXPECT_GT(f.peak_force, 10.0);  // N
  expect_same_figures(f, a);
  EXPECT_LT(a.shortest, 0.95 * a.longest);  // the crossings' stiffening shortened the step
  std::printf("crossed bed: fixed %lld steps, adaptive %lld (%.3g-%.3g s); peak %.5g / %.5g N, "
              "plastic work %.5g / %.5g J\n",
              f.steps, a.steps, a.shortest, a.longest, f.peak_force, a.peak_force,
              f.plastic_work, a.plastic_work);
}

TEST(AdaptiveStep, TheShippedBulkBoxClosesItsEnergyBalance) {
  if (kSanitized) GTEST_SKIP() << "2,400 steps of a 60-straw box: Release build only";
  // The shipped bulk box (pour, settle, compress, hold; contacts, friction, damping at mass
  // scaling 1e4) with adaptive steps of up to ~2e-4 s (safety factor 0.3; the file ships 0.15).
  // Measured 0.0016 (auto: 1.4e-4); 0.020 while the damping, friction and gravity were booked
  // from their powers at the half-step velocity, an error that grew with the step (README
  // "Time step").
  TempDir dir("adaptive-bulk-box");
  const CliResult r = run_stemsim_args({"run", source_path("machines/bulk-box/bulk-box.yaml").string(),
                                        "--out", (dir / "out").string(), "--quiet", "--set",
                                        "simulation.time_step=adaptive", "--set",
                                        "simulation.safety_factor=0.3", "--set", "output.vtk=false"});
  ASSERT_EQ(r.exit_code, 0) << r.output << r.err;
  std::ifstream in(dir / "out" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  const double balance = s.at("energy").at("balance_error").get<double>();
  std::printf("[measured] bulk box, adaptive: %lld steps, balance error %.3g\n",
              s.at("steps").get<long long>(), balance);
  EXPECT_LT(balance, 0.005);
}

}  // namespace
}  // namespace stemsim::test
