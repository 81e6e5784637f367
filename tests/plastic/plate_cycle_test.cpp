// A straw between the plates of the plate press, load–unload–reload cycles (issue 4;
// physics.md §2 "A plate test compresses the stem from both sides"). Lying flat, both contacts
// carry the same force per length f, each deforms d = Delta / 2, so the plate force is
// F = f(d, d_max) L with the unloading/reloading branch below d_max. The expected curve comes
// from the law classes of src/contact/ built from the scenario's own contact block.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include "plastic_fixture.hpp"

namespace stemsim {
namespace {

using test::PlateSample;

enum class Branch { Loading, Unloading, Reloading };

struct CycleEnd {
  double d_max = 0.0;             // m per contact, reached in this cycle
  double dissipated_plastic = 0.0;  // J, state.energy.dissipated_plastic
  double dissipated_damping = 0.0;  // J
  double plate_work = 0.0;        // J, integral of F dDelta from the load cell
  double residual_gap = -1.0;     // m, unloading branch extrapolated to F = 0 (UnloadingZero)
  double first_zero = -1.0;       // m, gap reduction of the first sample with F = 0 on unloading
};

struct CycleRun {
  double peak = 0.0;  // N, largest expected force
  std::vector<double> error[3];  // N, simulated - expected, per branch (active samples)
  std::vector<CycleEnd> cycles;
};

/// Runs the scenario's cycles profile and compares each step with the law.
CycleRun run_cycles(const Scenario& sc, const PlasticLaw& law) {
  BuiltScenario built = build_scenario(sc);
  Simulation sim(built.model, std::move(built.state));
  const double L = sc.stems.at(0).length.nominal();  // m
  const MotionProfileSpec& profile = sc.motion.at(0).profile;
  std::vector<double> cycle_end_time;
  double t = profile.start_time;
  for (double a : profile.amplitudes) {
    t += 2.0 * a / std::abs(profile.velocity);  // s: out to A and back to 0
    cycle_end_time.push_back(t);
  }

  CycleRun run;
  double d_max = 0.0;  // m, expected history (symmetric: both contacts d = Delta / 2)
  PlateSample last = test::plate_sample(sim);
  double work = 0.0;   // J
  CycleEnd current;
  test::UnloadingZero unloading(law.curves(false).unload_exponent());
  double cycle_peak = 0.0;  // N, simulated
  std::size_t cycle = 0;
  while (cycle < cycle_end_time.size() && sim.state().time < sc.simulation.duration) {
    sim.step();
    const PlateSample s = test::plate_sample(sim);
    const double d = 0.5 * s.gap_reduction;
    const PlasticCurveSet& curves = law.curves(law.cracks(d_max));
    const double expected = curves.force(d, d_max) * L;  // N
    const Branch branch = s.closing_speed < 0.0 ? Branch::Unloading
                          : d >= d_max           ? Branch::Loading
                                                 : Branch::Reloading;
    if (expected > 0.0 || s.force > 0.0) {
      run.error[static_cast<int>(branch)].push_back(s.force - expected);
    }
    run.peak = std::max(run.peak, expected);
    cycle_peak = std::max(cycle_peak, s.force);
    if (branch == Branch::Unloading) unloading.add(s.gap_reduction, s.force, cycle_peak);
    if (branch == Branch::Unloading && last.force > 0.0 && s.force <= 0.0 &&
        current.first_zero < 0.0) {
      current.first_zero = s.gap_reduction;
    }
    d_max = std::max(d_max, d);
    work += 0.5 * (s.force + last.force) * (s.gap_reduction - last.gap_reduction);
    last = s;
    if (s.time >= cycle_end_time[cycle] - 0.5 * sim.model().time_step) {
      current.d_max = d_max;
      current.dissipated_plastic = sim.state().energy.dissipated_plastic;
      current.dissipated_damping = sim.state().energy.dissipated_damping;
      current.plate_work = work;
      current.residual_gap = unloading.zero();
      run.cycles.push_back(current);
      current = CycleEnd{};
      unloading = test::UnloadingZero(law.curves(false).unload_exponent());
      cycle_peak = 0.0;
      ++cycle;
    }
  }
  return run;
}

double rms(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x * x;
  return v.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(v.size()));
}

/// Each scenario runs once; the tests below read the result.
class PlateCycles : public ::testing::TestWithParam<const char*> {
 protected:
  struct Result {
    Scenario scenario;
    std::unique_ptr<PlasticLaw> law;
    CycleRun run;
  };
  static const Result& result(const std::string& name) {
    static std::map<std::string, Result> cache;
    auto it = cache.find(name);
    if (it == cache.end()) {
      Result r;
      r.scenario = scenario_named(name);
      // Sanitized build: the first load-unload cycle only (2 A_1 / |v| = 0.16 s), mass scaling
      // 10^4 (10x the time step; the mesh queries are ~250x slower under Debug + ASan).
      if (test::kSanitized) {
        r.scenario = scenario_named(name, {"simulation.mass_scaling=10000",
                                           "simulation.duration=0.16"});
      }
      r.law = std::make_unique<PlasticLaw>(test::scenario_law(r.scenario, "wheat", "steel"));
      r.run = run_cycles(r.scenario, *r.law);
      it = cache.emplace(name, std::move(r)).first;
    }
    return it->second;
  }
  static Scenario scenario_named(const std::string& name, std::vector<std::string> extra = {}) {
    if (name == "curve") {
      // The shipped scenario, made quasi-static and cheap: no gravity (mass scaling would scale
      // it by 100), 5 segments, no VTK. k_d only acts past d_touch = 1.25 mm per contact, far
      // beyond these strokes (0.6 mm); lowering it lifts the time step limit it sets.
      std::vector<std::string> overrides = {
          "simulation.gravity.2=0", "stems.0.segments=5", "output.vtk=false",
          "materials.wheat.contact.steel.loading.curve.k_d=5.0e7",
          "materials.wheat.contact.wheat.loading.curve.k_d=5.0e7"};
      overrides.insert(overrides.end(), extra.begin(), extra.end());
      return test::load_scenario("machines/plate-press/single-stem-plate.yaml", overrides);
    }
    return test::load_scenario("tests/plastic/data/plate-table.yaml", extra);
  }
};

void skip_table_form_when_sanitized(const std::string& form) {
  if (test::kSanitized && form == "table") GTEST_SKIP() << "long run; checked in the normal build";
}

void skip_when_sanitized() {
  if (test::kSanitized) GTEST_SKIP() << "long run; checked in the normal build";
}

TEST_P(PlateCycles, PlateForceFollowsTheLawOnLoadingUnloadingAndReloading) {
  skip_table_form_when_sanitized(GetParam());
  if (::testing::Test::IsSkipped()) return;
  const Result& r = result(GetParam());
  ASSERT_GT(r.run.peak, 10.0);  // N: the strokes reach the plateau (f_y L = 30 N)
  const char* names[3] = {"loading", "unloading", "reloading"};
  for (int b = 0; b < 3; ++b) {
    if (test::kSanitized && b == static_cast<int>(Branch::Reloading)) continue;  // one cycle
    ASSERT_GT(r.run.error[b].size(), 100u) << names[b];
    const double relative = rms(r.run.error[b]) / r.run.peak;
    std::printf("[measured] %s %s: RMS error %.3f%% of peak %.3f N (%zu samples)\n", GetParam(),
                names[b], 100.0 * relative, r.run.peak, r.run.error[b].size());
    // Sanitized build (mass scaling 10^4, 10x less quasi-static): a memory-checking run with a
    // loose bound; the 2% is checked in the normal build.
    EXPECT_LT(relative, test::kSanitized ? 0.10 : 0.02) << names[b];
  }
}

TEST_P(PlateCycles, ResidualGapAfterUnloadingIsTwiceTheResidualDeformation) {
  skip_when_sanitized();
  if (::testing::Test::IsSkipped()) return;
  const Result& r = result(GetParam());
  ASSERT_EQ(r.run.cycles.size(), r.scenario.motion[0].profile.amplitudes.size());
  for (std::size_t c = 0; c < r.run.cycles.size(); ++c) {
    const CycleEnd& e = r.run.cycles[c];
    const double d_p = r.law->curves(false).residual(e.d_max);
    ASSERT_GT(d_p, 0.0);
    ASSERT_GT(e.residual_gap, 0.0) << "cycle " << c << ": no unloading branch";
    ASSERT_GT(e.first_zero, 0.0) << "cycle " << c << ": the force never returned to 0";
    std::printf("[measured] %s cycle %zu: residual gap %.4g mm vs 2 d_p %.4g mm (%+.3f%%); "
                "first zero-force sample at %.4g mm (%+.2f%%, contact damping)\n",
                GetParam(), c, 1e3 * e.residual_gap, 2e3 * d_p,
                100.0 * (e.residual_gap / (2.0 * d_p) - 1.0), 1e3 * e.first_zero,
                100.0 * (e.first_zero / (2.0 * d_p) - 1.0));
    EXPECT_NEAR(e.residual_gap / (2.0 * d_p), 1.0, 0.02) << "cycle " << c;
    // The damped force reaches 0 a little before 2 d_p (UnloadingZero), never after it.
    EXPECT_GT(e.first_zero, 2.0 * d_p * (1.0 - 0.005)) << "cycle " << c;
    EXPECT_LT(e.first_zero, 2.0 * d_p + 40e-6) << "cycle " << c;
  }
}

TEST_P(PlateCycles, DissipatedEnergyEqualsTheHysteresisAreaOfTheLaw) {
  skip_when_sanitized();
  if (::testing::Test::IsSkipped()) return;
  const Result& r = result(GetParam());
  ASSERT_FALSE(r.run.cycles.empty());
  const double L = r.scenario.stems[0].length.nominal();
  for (std::size_t c = 0; c < r.run.cycles.size(); ++c) {
    const CycleEnd& e = r.run.cycles[c];
    // Two contacts, each dissipating plastic_work(d_max) per unit length (J/m). Reloading
    // below d_max follows the unloading branch back, so only the largest d_max counts.
    const double area = 2.0 * L * r.law->curves(false).plastic_work(e.d_max);
    ASSERT_GT(area, 0.0);
    std::printf("[measured] %s after cycle %zu: plastic %.5g J, plate work %.5g J "
                "(damping %.3g J), law area %.5g J\n",
                GetParam(), c, e.dissipated_plastic, e.plate_work, e.dissipated_damping, area);
    EXPECT_NEAR(e.dissipated_plastic / area, 1.0, 0.02) << "cycle " << c;
    EXPECT_NEAR(e.plate_work / area, 1.0, 0.02) << "cycle " << c;
  }
}

INSTANTIATE_TEST_SUITE_P(LawForms, PlateCycles, ::testing::Values("curve", "table"));

}  // namespace
}  // namespace stemsim
