// Virgin curve f_v(d): table, plate-test mapping, parametric C1 curve, ring-theory defaults.
#include "contact/virgin_curve.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "contact_test_support.hpp"

namespace stemsim {
namespace {

const SourceRef kWhere{"wheat-steel.yaml", 20, "materials.wheat.contact.steel.loading"};

TEST(VirginTable, InterpolatesThroughPointsAndExtrapolatesLinearly) {
  const std::vector<double> d{0, 1e-4, 2e-4, 4e-4}, f{0, 900, 1300, 2600};
  const VirginCurve v = VirginCurve::from_table(d, f, kWhere);
  for (std::size_t i = 0; i < d.size(); ++i) EXPECT_NEAR(v.force(d[i]), f[i], 1e-9);
  const double s = v.slope(4e-4);
  EXPECT_GT(s, 0.0);
  for (double extra : {1e-5, 1e-4, 1e-3}) {
    EXPECT_NEAR(v.force(4e-4 + extra), 2600 + s * extra, 1e-9 * (1 + s * extra));
    EXPECT_NEAR(v.slope(4e-4 + extra), s, 1e-9 * s);
  }
  EXPECT_EQ(v.force(-1e-5), 0.0);
}

TEST(VirginTable, StartsWithAStraightLineFromTheOriginWhenTheFirstPointIsPastZero) {
  const VirginCurve v = VirginCurve::from_table({2e-4, 4e-4, 6e-4}, {1000, 1500, 1800}, kWhere);
  EXPECT_EQ(v.force(0.0), 0.0);
  EXPECT_NEAR(v.force(0.5e-4), 250.0, 1e-9);
  EXPECT_NEAR(v.force(1.5e-4), 750.0, 1e-9);
  EXPECT_NEAR(v.force(2e-4), 1000.0, 1e-9);
}

TEST(VirginTable, KeepsANonZeroValueAtZero) {
  const VirginCurve v = VirginCurve::from_table({0, 1e-4}, {50, 150}, kWhere);
  EXPECT_NEAR(v.force(0.0), 50.0, 1e-12);
}

TEST(VirginTable, EnergyIsTheIntegralOfForce) {
  const VirginCurve v =
      VirginCurve::from_table({0, 1e-4, 2e-4, 3e-4, 6e-4}, {0, 800, 950, 1000, 3000}, kWhere);
  for (double d : {0.7e-4, 2.2e-4, 5e-4, 9e-4}) {
    const double brute = test::simpson([&](double s) { return v.force(s); }, 0.0, d);
    EXPECT_NEAR(v.energy(d), brute, 1e-9 * brute);
  }
}

TEST(VirginPlateTest, MapsToPerContactForceAtHalfTheGapReduction) {
  const std::vector<double> gap{0, 2e-4, 5e-4, 1e-3}, force{0, 3.0, 5.0, 9.0};  // m, N
  const double length = 0.01;                                                   // m
  const VirginCurve v = VirginCurve::from_plate_test(gap, force, length, kWhere);
  for (std::size_t i = 0; i < gap.size(); ++i)
    EXPECT_NEAR(v.force(gap[i] / 2.0), force[i] / length, 1e-9);  // f(d) = F(2d)/L_s
}

TEST(VirginPlateTest, LinearPlateStiffnessDoublesPerContact) {
  // F = K Delta on length L: two contacts in series each take Delta/2, so per contact
  // f = (2 K / L) d.
  const double K = 2.0e4, L = 0.02;
  const VirginCurve v =
      VirginCurve::from_plate_test({0, 1e-4, 3e-4}, {0, K * 1e-4, K * 3e-4}, L, kWhere);
  EXPECT_NEAR(v.slope(0.7e-4), 2.0 * K / L, 1e-6 * K / L);
}

CurveSpec example_curve() { return test::wheat_steel_curve(); }

TEST(VirginCurveForm, FollowsTheThreeLinesAwayFromTheBlends) {
  const CurveSpec c = example_curve();
  const VirginCurve v = VirginCurve::from_curve(c, kWhere);
  const double d_y = c.f_y / c.k_e;
  EXPECT_NEAR(v.force(0.5 * d_y), c.k_e * 0.5 * d_y, 1e-9);
  EXPECT_NEAR(v.slope(0.3 * d_y), c.k_e, 1e-6);
  const double mid = 0.5 * (d_y + c.d_touch);
  EXPECT_NEAR(v.force(mid), c.f_y + c.k_p * (mid - d_y), 1e-9);
  const double f_touch = c.f_y + c.k_p * (c.d_touch - d_y);
  const double beyond = 2.0 * c.d_touch;
  EXPECT_NEAR(v.force(beyond), f_touch + c.k_d * (beyond - c.d_touch), 1e-6);
  EXPECT_NEAR(v.max_slope(beyond), c.k_d, 1e-6 * c.k_d);
  EXPECT_NEAR(v.max_slope(0.5 * d_y), c.k_e, 1e-6 * c.k_e);
}

TEST(VirginCurveForm, IsC1AndMonotoneEverywhere) {
  const CurveSpec c = example_curve();
  const VirginCurve v = VirginCurve::from_curve(c, kWhere);
  const double d_y = c.f_y / c.k_e;
  const double w_y = 0.2 * std::min(d_y, c.d_touch - d_y), w_t = 0.2 * (c.d_touch - d_y);
  // Finite-difference slopes just left and right of every transition agree.
  for (double x : {d_y - w_y, d_y, d_y + w_y, c.d_touch - w_t, c.d_touch, c.d_touch + w_t}) {
    const double h = 1e-6 * x;
    const double left = (v.force(x) - v.force(x - h)) / h;
    const double right = (v.force(x + h) - v.force(x)) / h;
    const double scale = std::max(std::abs(left), c.k_e);
    EXPECT_NEAR(left, right, 1e-3 * scale) << "kink at d = " << x;
    EXPECT_NEAR(v.slope(x - 1e-3 * h), v.slope(x + 1e-3 * h), 1e-5 * scale);
  }
  double previous = 0.0;
  for (int k = 0; k <= 20000; ++k) {
    const double d = 2.0 * c.d_touch * k / 20000.0;
    EXPECT_GE(v.force(d), previous);
    EXPECT_GE(v.slope(d), 0.0);
    previous = v.force(d);
  }
}

TEST(VirginCurveForm, EnergyIsTheIntegralOfForce) {
  const VirginCurve v = VirginCurve::from_curve(example_curve(), kWhere);
  for (double d : {3e-5, 7e-5, 6e-4, 1.3e-3, 2e-3}) {
    const double brute = test::simpson([&](double s) { return v.force(s); }, 0.0, d, 200000);
    EXPECT_NEAR(v.energy(d), brute, 1e-8 * brute);
  }
}

TEST(VirginCurveForm, WithoutPlateauYieldsAtTheTouchPoint) {
  CurveSpec c = example_curve();
  c.f_y = c.k_e * 2.0 * c.d_touch;  // would yield after the walls touch
  const VirginCurve v = VirginCurve::from_curve(c, kWhere);
  EXPECT_NEAR(v.force(0.5 * c.d_touch), c.k_e * 0.5 * c.d_touch, 1e-9);
  EXPECT_NEAR(v.slope(2.0 * c.d_touch), c.k_d, 1e-6 * c.k_d);
}

TEST(VirginDerived, RingTheoryDefaults) {
  MaterialSpec m;
  m.youngs_modulus = 5.0e9;
  m.hoop_modulus = 3.0e9;  // the ring bends in the hoop direction
  m.yield_stress = 2.0e7;
  const StemSection s{3.5e-3, 0.5e-3};
  const double R = 1.75e-3, t = 0.5e-3;
  const CurveSpec c = VirginCurve::derived_curve({}, s, m, kWhere);
  EXPECT_NEAR(c.k_e, 1.12 * 3.0e9 * std::pow(t / R, 3), 1e-6 * c.k_e);
  EXPECT_NEAR(c.f_y, 2.0e7 * t * t / R, 1e-9 * c.f_y);
  EXPECT_NEAR(c.d_touch, (3.5e-3 - 1.0e-3) / 2.0, 1e-15);
  EXPECT_NEAR(c.k_p, 0.02 * c.k_e, 1e-9 * c.k_e);
  EXPECT_NEAR(c.k_d, 50.0 * c.k_e, 1e-9 * c.k_e);

  LoadingSpec loading;
  loading.form = LoadingSpec::Form::Derived;
  const VirginCurve v = VirginCurve::from_loading(loading, s, m, kWhere);
  EXPECT_NEAR(v.slope(1e-7), 1.12 * 3.0e9 * std::pow(t / R, 3), 1e-6 * c.k_e);
}

TEST(VirginDerived, FallsBackToYoungsModulusAndDefaultYieldRatio) {
  MaterialSpec m;
  m.youngs_modulus = 4.0e9;
  const StemSection s{4e-3, 0.4e-3};
  const CurveSpec c = VirginCurve::derived_curve({}, s, m, kWhere);
  EXPECT_NEAR(c.k_e, 1.12 * 4.0e9 * std::pow(0.4 / 2.0, 3), 1e-6 * c.k_e);
  EXPECT_NEAR(c.f_y, 0.01 * 4.0e9 * 0.4e-3 * 0.4e-3 / 2e-3, 1e-9 * c.f_y);
  CurveSpec overrides;
  overrides.f_y = 123.0;
  EXPECT_EQ(VirginCurve::derived_curve(overrides, s, m, kWhere).f_y, 123.0);
}

TEST(VirginErrors, RefusesBadTablesNamingTheKey) {
  const std::string at = "wheat-steel.yaml:20: key 'materials.wheat.contact.steel.loading.";
  test::expect_input_error(
      [] {
        VirginCurve::from_table({0, 2e-4, 1e-4}, {0, 1, 2}, kWhere);
      },
      at + "deformation': expected strictly increasing values, got 0.0001 "
           "after 0.0002");
  test::expect_input_error(
      [] {
        VirginCurve::from_table({0, 1e-4, 2e-4}, {0, 5, 4}, kWhere);
      },
      at + "force_per_length': expected non-decreasing values (a monotone loading curve), got 4 "
           "after 5");
  test::expect_input_error(
      [] {
        VirginCurve::from_table({0, 1e-4}, {0, 5, 6}, kWhere);
      },
      at + "force_per_length': expected as many values as deformation (2), "
           "got 3");
  test::expect_input_error(
      [] {
        VirginCurve::from_table({-1e-4, 1e-4}, {0, 5}, kWhere);
      },
      at + "deformation': expected values >= 0 (m), got -0.0001");
  test::expect_input_error(
      [] {
        VirginCurve::from_plate_test({0, 1e-4}, {0, 1}, 0.0, kWhere);
      },
      at + "sample_length': expected a length > 0 (m), got 0");
}

TEST(VirginErrors, RefusesBadCurveParameters) {
  const std::string at = "wheat-steel.yaml:20: key 'materials.wheat.contact.steel.loading.";
  CurveSpec c = example_curve();
  c.k_p = -1.0;
  test::expect_input_error([&] { VirginCurve::from_curve(c, kWhere); },
                           at + "k_p': expected a value >= 0, got -1");
  c = example_curve();
  c.k_e = 0.0;
  test::expect_input_error([&] { VirginCurve::from_curve(c, kWhere); },
                           at + "k_e': expected a value > 0, got 0");
  LoadingSpec loading;
  loading.form = LoadingSpec::Form::Curve;
  loading.curve = example_curve();
  loading.curve.d_touch = 4e-3;
  test::expect_input_error(
      [&] {
        VirginCurve::from_loading(loading, {3.5e-3, 0.5e-3}, MaterialSpec{}, kWhere);
      },
      at + "curve.d_touch': expected a deformation below the outer diameter D = 0.0035 m, got "
           "0.004");
}

}  // namespace
}  // namespace stemsim
