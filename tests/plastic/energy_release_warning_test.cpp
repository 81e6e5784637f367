// A crush past d_touch with a steep densification slope, where the parametric residual rule
// would let the unloading branch return more energy than the loading put in: the law raises
// d_p there and the run has nothing to warn about (issue 10); a crush below it neither.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

TEST(EnergyReleaseWarning, CrushPastTheOldOnsetStaysDissipativeWithoutAWarning) {
  // d_max = 1.4 mm per contact, past d_touch = 1.25 mm, where d_p = lambda_p (d_max - d_y) would
  // let the unloading branch store more than the loading put in. The law raises d_p there
  // (issue 10): the plastic work W(d_max) = E_v(d_max) - f_v(d_max) (d_max - d_p) / (n_u + 1),
  // evaluated here from the virgin curve and d_p, never falls as d_max grows, d_p is never below
  // the rule's and never jumps; so the run has nothing to warn about.
  const test::TempDir out("energy-release");
  const Scenario sc = crush_scenario(2.8e-3);
  const PlasticLaw law = test::scenario_law(sc, "wheat", "steel");
  const PlasticCurveSet& c = law.curves(false);
  const double n = c.unload_exponent();
  double previous_w = 0.0, previous_dp = 0.0, raised = 0.0;
  for (int i = 1; i <= 3500; ++i) {
    const double d = i * 1e-6;  // m, up to D = 3.5 mm
    const double dp = c.residual(d);
    const double rule = d > c.elastic_limit() ? c.lambda_p() * (d - c.elastic_limit()) : 0.0;
    const double w = c.virgin().energy(d) - c.virgin().force(d) * (d - dp) / (n + 1.0);
    EXPECT_GE(dp, rule - 1e-15) << d;
    EXPECT_GE(w, previous_w - 1e-12 * c.virgin().energy(d)) << "plastic work falls at d_max " << d;
    EXPECT_LT(std::abs(dp - previous_dp), 2e-6) << "d_p jumps at d_max " << d;
    raised = std::max(raised, dp - rule);
    previous_w = w;
    previous_dp = dp;
  }
  EXPECT_GT(raised, 1e-5) << "the crush range needs the raised d_p (the test would not see it)";
  const RunOutcome r = run(sc, out);
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_FALSE(r.summary["extra"].contains("warnings")) << r.summary["extra"].dump(2);
  EXPECT_GE(r.summary["energy"]["dissipated"]["plastic"].get<double>(), 0.0);
}

TEST(EnergyReleaseWarning, CrushBelowTheOnsetIsNot) {
  const test::TempDir out("energy-release");
  const RunOutcome r = run(crush_scenario(1.8e-3), out);  // d_max = 0.9 mm
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_FALSE(r.summary["extra"].contains("warnings")) << r.summary["extra"].dump(2);
}

}  // namespace
}  // namespace stemsim
