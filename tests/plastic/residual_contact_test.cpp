// The plastic history belongs to the stem location, not to the contact (issue 4; physics.md §2
// "Plasticity"): a straw crushed by the plates and released keeps d_max and d_p, and a second
// straw laid onto it later meets the residual deformation: no force until the overlap passes
// d_p, then the series split of the crushed stem's unloading branch and the new stem's virgin
// curve.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <numbers>

#include "contact/series_split.hpp"
#include "plastic_fixture.hpp"

namespace stemsim {
namespace {

/// Crushes stem 0 between the plates once (crush-two-stems.yaml), shared by all tests.
class ResidualContact : public ::testing::Test {
 protected:
  struct Crushed {
    Scenario scenario;
    BuiltScenario built;  // model + the initial (virgin) state
    State crushed;        // state after crushing and lifting the plate
    std::vector<double> residual;  // m, sim.residual_deformation per station at the end
    double peak_gap_reduction = 0.0;  // m
    double contact_end_gap_reduction = -1.0;  // m, first sample with plate force 0
    double residual_gap = -1.0;  // m, unloading branch extrapolated to 0 (UnloadingZero)
    double peak_force = 0.0;          // N, on the plate
    double reversal_force_drop = -1.0;  // N, peak less the force of the first opening step
  };

  static const Crushed& crushed() {
    static const Crushed c = [] {
      Crushed r;
      // k_d acts only past d_touch (1.25 mm per contact; this stroke reaches 0.6 mm): lowered
      // so that it does not set the time step.
      std::vector<std::string> overrides = {
          "materials.wheat.contact.steel.loading.curve.k_d=5.0e7",
          "materials.wheat.contact.wheat.loading.curve.k_d=5.0e7"};
      // Sanitized build: 10x the mass scaling, 3.2x the time step. How quasi-static the
      // stroke is depends on v sqrt(mass scaling) alone (the dashpot c = 2 zeta sqrt(k_t m),
      // the stem's period ~ sqrt(m)), so fewer steps cost the same factor in quasi-staticity:
      // at 1e5 (32x fewer steps) the dashpot took 14 of the 31 N at the reversal and the
      // unloading force stood 50 % below the elastic branch; 1e5 with the stroke 31.6x
      // slower gives the Release figures to the last digit.
      if (test::kSanitized) overrides.push_back("simulation.mass_scaling=1.0e3");
      r.scenario = test::load_scenario("tests/plastic/data/crush-two-stems.yaml", overrides);
      r.built = build_scenario(r.scenario);
      Simulation sim(r.built.model, r.built.state);
      double last_force = 0.0, peak = 0.0;
      test::UnloadingZero unloading(
          test::scenario_law(r.scenario, "wheat", "steel").curves(false).unload_exponent());
      while (sim.state().time < r.scenario.simulation.duration) {
        sim.step();
        const test::PlateSample s = test::plate_sample(sim);
        r.peak_gap_reduction = std::max(r.peak_gap_reduction, s.gap_reduction);
        if (s.closing_speed < 0.0 && r.reversal_force_drop < 0.0)
          r.reversal_force_drop = peak - s.force;  // the first opening step
        peak = std::max(peak, s.force);
        if (s.closing_speed < 0.0) unloading.add(s.gap_reduction, s.force, peak);
        if (s.closing_speed < 0.0 && last_force > 0.0 && s.force <= 0.0 &&
            r.contact_end_gap_reduction < 0.0) {
          r.contact_end_gap_reduction = s.gap_reduction;
        }
        last_force = s.force;
      }
      r.residual_gap = unloading.zero();
      r.peak_force = peak;
      r.crushed = sim.state();
      for (int st = 0; st < sim.model().station_count(); ++st) {
        r.residual.push_back(sim.residual_deformation(st));
      }
      return r;
    }();
    return c;
  }

  /// State at the end of the crushing run (plate lifted) with stem 0 straight at its build
  /// pose carrying the plastic history of `history` (crushed, or the virgin build state) and stem 1
  /// turned by phi about z over stem 0's centre with overlap delta; everything at rest.
  static State lay_on(const State& history, double phi, double delta) {
    const Crushed& c = crushed();
    const Model& model = *c.built.model;
    State s = c.built.state;  // build pose, virgin history
    s.time = c.crushed.time;  // the top plate is lifted out of the way
    s.motion_time = c.crushed.motion_time;  // (the motions follow their own clock)
    s.machine_position = c.crushed.machine_position;
    s.d_max = history.d_max;
    s.damaged = history.damaged;
    s.d_max_partner = history.d_max_partner;
    const double R = 0.5 * c.scenario.stems[0].outer_diameter.nominal();
    // Stem 1 is built along x at y = 0.2, z = R: to stem 0's axis, turned, raised by 2R - delta.
    test::place_stem_rigidly(model, s, 1, Quat::Identity(), Vec3(0, -0.2, -R));
    test::place_stem_rigidly(model, s, 1, Quat(Eigen::AngleAxisd(phi, Vec3::UnitZ())),
                             Vec3(0, 0, R + 2.0 * R - delta));
    return s;
  }
};

TEST_F(ResidualContact, CrushedStemKeepsItsLargestAndResidualDeformation) {
  const Crushed& c = crushed();
  const PlasticLaw law = test::scenario_law(c.scenario, "wheat", "steel");
  const double d_max = 0.5 * c.peak_gap_reduction;  // m per contact, both plates alike
  const double tol = 0.02;
  ASSERT_NEAR(c.peak_gap_reduction, 1.2e-3, 1e-6);
  const double d_p = law.curves(false).residual(d_max);
  ASSERT_GT(d_p, 0.1e-3);
  const auto [first, last] = test::stem_stations(*c.built.model, 0);
  for (int st = first; st < last; ++st) {
    EXPECT_NEAR(c.crushed.d_max[st] / d_max, 1.0, tol) << "station " << st;
    EXPECT_NEAR(c.residual[st] / d_p, 1.0, tol) << "station " << st;
    EXPECT_EQ(c.crushed.damaged[st], 0) << "0.6 mm stays below the crack deformation 0.8 mm";
  }
  // The plate contact has ended (the unloading branch returns to 0 at a gap reduction of
  // 2 d_p; the damped force a few um earlier, see UnloadingZero), the plate is 10 mm away,
  // and the history stays.
  // Measured from the plate force, so only while the stroke is quasi-static: the dashpot
  // takes little of the force where the plate turns (1.2 % of it in Release, 3.7 % at the
  // sanitized mass scaling; 46 % at 1e5, where the check fails by 17.5 %).
  EXPECT_LT(c.reversal_force_drop / c.peak_force, 0.05);
  std::printf("[measured] residual gap %.5f of 2 d_p, contact end %.4g mm (2 d_p %.4g mm), "
              "force drop at the reversal %.4g of the peak, d_max %.4f, d_p %.4f of the expected\n",
              c.residual_gap / (2.0 * d_p), 1e3 * c.contact_end_gap_reduction, 2e3 * d_p,
              c.reversal_force_drop / c.peak_force, c.crushed.d_max[(first + last) / 2] / d_max,
              c.residual[(first + last) / 2] / d_p);
  EXPECT_NEAR(c.residual_gap / (2.0 * d_p), 1.0, tol);
  EXPECT_GT(c.contact_end_gap_reduction, 2.0 * d_p * (1.0 - 0.005));
  EXPECT_LT(c.contact_end_gap_reduction, 2.0 * d_p + 40e-6);
  EXPECT_GT(c.crushed.machine_position[0], 5e-3);
  const auto [b0, b1] = test::stem_stations(*c.built.model, 1);
  for (int st = b0; st < b1; ++st) EXPECT_LE(c.crushed.d_max[st], 0.0) << "stem 1 untouched";
}

TEST_F(ResidualContact, ParallelStemLaidOnTheCrushedOneMeetsTheResidualDeformation) {
  const Crushed& c = crushed();
  const PlasticLaw law = test::scenario_law(c.scenario, "wheat", "wheat");
  const PlasticCurveSet& curves = law.curves(false);
  const auto [a0, a1] = test::stem_stations(*c.built.model, 0);
  const auto [b0, b1] = test::stem_stations(*c.built.model, 1);
  const double L = c.scenario.stems[0].length.nominal();
  const double station_length = L / (a1 - a0);
  const double d_p = law.curves(false).residual(c.crushed.d_max[a0 + (a1 - a0) / 2]);
  std::printf("[measured] crushed stem: d_max %.4g mm, d_p %.4g mm\n",
              1e3 * c.crushed.d_max[a0 + (a1 - a0) / 2], 1e3 * d_p);
  for (const double ratio : {0.5, 0.9, 0.98, 1.05, 1.2, 1.5}) {
    const double delta = ratio * d_p;  // m
    Simulation sim(c.built.model, lay_on(c.crushed, 0.0, delta));
    const double force = test::stem_force(sim, 1).z();  // N, pushes stem 1 up
    // Expected: per station the series split of the crushed stem's branch and the virgin stem.
    double expected = 0.0;
    std::vector<SeriesSplit> split;
    for (int st = a0; st < a1; ++st) {
      split.push_back(split_overlap(curves, c.crushed.d_max[st], curves, 0.0, delta));
      expected += split.back().force * station_length;
    }
    if (ratio < 1.0) {
      EXPECT_EQ(force, 0.0) << "overlap " << ratio << " d_p: no force before d_p";
    } else {
      EXPECT_GT(force, 0.0) << ratio;
      EXPECT_NEAR(force / expected, 1.0, 1e-6) << "overlap " << ratio << " d_p";
    }
    // Each stem's own part goes to its own history (after one step; the stems barely move).
    sim.step();
    for (int i = 0; i < a1 - a0; ++i) {
      EXPECT_NEAR(sim.state().d_max[b0 + i], split[i].d2, 1e-3 * delta) << ratio;
      EXPECT_EQ(sim.state().d_max[a0 + i], c.crushed.d_max[a0 + i]) << "below d_max: kept";
      if (ratio > 1.0) {
        EXPECT_NEAR(split[i].d1 + split[i].d2, delta, 1e-12);
        EXPECT_GT(split[i].d1, d_p);  // the crushed stem takes d_p before any force
      }
    }
  }
}

TEST_F(ResidualContact, CrossedStemFeelsNoForceBeforeTheResidualDeformation) {
  const Crushed& c = crushed();
  const double d_p = c.residual[c.residual.size() / 4];  // a station of stem 0
  const double phi = 0.5 * std::numbers::pi;
  for (const double ratio : {0.3, 0.7, 0.95}) {
    Simulation crushed_sim(c.built.model, lay_on(c.crushed, phi, ratio * d_p));
    EXPECT_EQ(test::stem_force(crushed_sim, 1).z(), 0.0) << ratio;
    // The same crossing on a virgin stem pushes back at once.
    Simulation virgin_sim(c.built.model, lay_on(c.built.state, phi, ratio * d_p));
    EXPECT_GT(test::stem_force(virgin_sim, 1).z(), 0.1) << ratio;  // N
  }
  Simulation past(c.built.model, lay_on(c.crushed, phi, 1.3 * d_p));
  EXPECT_GT(test::stem_force(past, 1).z(), 0.0);
}

}  // namespace
}  // namespace stemsim
