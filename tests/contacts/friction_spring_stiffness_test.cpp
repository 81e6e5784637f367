// The friction spring of a plastic contact is as stiff as the contact is elastically (issue 10
// item 4, physics.md §3): k_t = (2/7) k_n with k_n the stiffness the contact would unload with,
// not the yielding tangent of the virgin curve (450 times softer for the shipped wheat-steel law,
// which let a spring give way over up to 28 mm instead of 60 um).
//
// A one-segment straw lying on a held plate is driven (mass scaling 1e6, so the contact force
// hardly changes the imposed motion) sideways along its axis while pressed in, pulled back out,
// and pressed inside the elastic limit. The spring force (the stem's x force: no damping, mu
// large enough that it never slides) grows by k_t dx every step; the reference sums
// (2/7) k_el(d) L dx over the steps the run took, with k_el worked out here from the law's
// parameters at the overlap d = R - z of each step:
//   below d_y, or unloading/reloading under d_max: the slope of the branch, df/dd;
//   loading past d_y (on the virgin curve): n_u f_v(d) / (d - d_p(d)), d_p = lambda_p (d - d_y)
// (physics.md §2: the branch f_v(d_max) ((d - d_p) / (d_max - d_p))^n_u starts there).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include <fmt/format.h>

#include "plate_rig.hpp"
#include "scenario/scenario_reader.hpp"
#include "sim/model_builder.hpp"
#include "sim/simulation.hpp"
#include "temp_dir.hpp"
#include "test_support.hpp"

namespace stemsim::test {
namespace {

constexpr double kR = 0.5 * kStemDiameter;  // m
constexpr double kKe = 9.0e6;               // N/m^2, the straight virgin curve f_v = k_e d
constexpr double kYield = 1.0e-4;           // m, d_y
constexpr double kLambda = 0.5;             // d_p / (d_max - d_y)
constexpr double kNu = 2.0;                 // unloading exponent

/// One leg of driven motion: the overlap goes from its value now by `dd` (m) at `v_n` (m/s,
/// into the plate > 0) while the straw moves sideways at `v_t` (m/s).
struct Leg {
  double dd, v_n, v_t;
};

class FrictionSpringStiffness : public ::testing::Test {
 protected:
  /// The straw placed with overlap d0 (m) and driven along the legs; returns the measured
  /// spring force change over the last leg and the reference (N).
  std::pair<double, double> drive(double d0, const std::vector<Leg>& legs) {
    TempDir dir("friction-spring");
    write_flat_plate_rig(dir.path(), kPlateSize, 4, 4);
    const std::string law = fmt::format(
        "{{model: plastic, loading: {{table: {{deformation: [0, 1.0e-3], force_per_length: [0, {}]}}}}, "
        "plasticity: {{elastic_limit: {}, lambda_p: {}, unload_exponent: {}}}, damping: {{ratio: 0}}}}",
        kKe * 1e-3, kYield, kLambda, kNu);
    write_text(dir / "scenario.yaml",
               one_segment_plate_scenario("friction-spring", law, Vec3(-0.5 * kStemLength, 0.0, kR - d0),
                                          Vec3::UnitX(), "    friction: {steel: 0.8}\n",
                                          "  duration: 1\n  time_step: 1.0e-5\n  mass_scaling: 1.0e6\n"
                                          "  gravity: [0, 0, 0]\n"));
    const Scenario sc = read_scenario(dir / "scenario.yaml");
    BuiltScenario built = build_scenario(sc);
    // Moving from the start, so the run's energy check counts the imposed motion as supplied.
    built.state.velocity[0] = Vec3(legs.front().v_t, 0.0, -legs.front().v_n);
    Simulation sim(built.model, std::move(built.state));
    double d_max = d0 > kYield ? d0 : 0.0;  // the history the constructor's evaluation wrote
    double d = d0, x = sim.state().position[0].x();
    double measured = 0.0, expected = 0.0;
    for (const Leg& leg : legs) {
      const double f_start = sim.state().force[0].x();
      double sum = 0.0;  // N, (2/7) sum k_el L dx over the leg
      const double target = d + leg.dd;
      while (leg.dd > 0 ? d < target : d > target) {
        State& st = const_cast<State&>(sim.state());
        st.velocity[0] = Vec3(leg.v_t, 0.0, -leg.v_n);
        st.angular_momentum[0].setZero();
        st.angular_velocity[0].setZero();
        sim.step();
        const double d_new = kR - sim.state().position[0].z(), x_new = sim.state().position[0].x();
        // The elastic slope at the state the step's forces were evaluated in.
        double k_el = kKe;
        if (d_new >= d_max && d_new > kYield) {
          k_el = kNu * kKe * d_new / (d_new - kLambda * (d_new - kYield));
        } else if (d_max > kYield) {
          const double d_p = kLambda * (d_max - kYield), gap = d_max - d_p;
          k_el = kNu * kKe * d_max * std::pow((d_new - d_p) / gap, kNu - 1.0) / gap;
        }
        sum += (2.0 / 7.0) * k_el * kStemLength * (x_new - x);
        if (d_new > d_max && d_new > kYield) d_max = d_new;
        d = d_new;
        x = x_new;
      }
      measured = f_start - sim.state().force[0].x();  // the spring pulls back: -x
      expected = sum;
    }
    return {measured, expected};
  }
};

TEST_F(FrictionSpringStiffness, LoadingPastTheElasticLimitTakesTheUnloadingSlopeNotTheYieldingTangent) {
  // 0.2 -> 0.3 mm, loading on the virgin curve: k_el = 2 k_e d / (0.5 d + 0.05 mm), 2.4-2.7x the
  // tangent k_e (a yielding curve's tangent would be softer still: the straight one keeps the
  // reference closed-form).
  const auto [measured, expected] = drive(0.2e-3, {{0.1e-3, 1e-2, 1e-2}});
  std::printf("[measured] loading 0.2 -> 0.3 mm: spring force change %.5g N, (2/7) k_el L dx %.5g N, "
              "with the tangent it would be %.5g N\n", measured, expected,
              expected * kKe / (kNu * kKe * 0.25e-3 / (0.25e-3 - kLambda * (0.25e-3 - kYield))));
  EXPECT_NEAR(measured / expected, 1.0, 0.01);
}

TEST_F(FrictionSpringStiffness, UnloadingAndReloadingUnderDMaxTakeTheBranchSlope) {
  // Loaded to 0.4 mm, then out to 0.3 mm and back in to 0.38 mm while sliding: the branch slope.
  for (const double back_in : {0.0, 0.08e-3}) {
    std::vector<Leg> legs = {{0.2e-3, 1e-2, 0.0}, {-0.1e-3, -1e-2, 1e-2}};
    if (back_in > 0.0) legs.push_back({back_in, 1e-2, 1e-2});
    const auto [measured, expected] = drive(0.2e-3, legs);
    std::printf("[measured] %s under d_max: spring force change %.5g N, (2/7) k_el L dx %.5g N\n",
                back_in > 0.0 ? "reloading" : "unloading", measured, expected);
    EXPECT_NEAR(measured / expected, 1.0, 0.01);
  }
}

TEST_F(FrictionSpringStiffness, InsideTheElasticLimitTheSpringIsTwoSeventhsOfKeL) {
  const auto [measured, expected] = drive(0.02e-3, {{0.06e-3, 1e-2, 1e-2}});
  std::printf("[measured] elastic 0.02 -> 0.08 mm: spring force change %.5g N, (2/7) k_e L dx %.5g N\n",
              measured, expected);
  EXPECT_NEAR(measured / expected, 1.0, 0.01);
}

}  // namespace
}  // namespace stemsim::test
