// Plastic branch: residual deformation, unload/reload curve, stored energy, hysteresis.
#include "contact/plastic_curve_set.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "contact_test_support.hpp"

namespace stemsim {
namespace {

const SourceRef kWhere{"p.yaml", 3, "materials.wheat.contact.steel.loading"};

VirginCurve example_virgin() { return VirginCurve::from_curve(test::wheat_steel_curve(), kWhere); }

PlasticitySpec example_plasticity(double n_u) {
  PlasticitySpec p;
  p.elastic_limit = 6.0e-5;
  p.lambda_p = 0.6;
  p.unload_exponent = n_u;
  return p;
}

class PlasticBranch : public ::testing::TestWithParam<double> {};

TEST_P(PlasticBranch, ResidualFollowsTheParametricRule) {
  const PlasticCurveSet set(example_virgin(), example_plasticity(GetParam()));
  EXPECT_EQ(set.residual(3e-5), 0.0);
  EXPECT_EQ(set.residual(6e-5), 0.0);
  EXPECT_NEAR(set.residual(5e-4), 0.6 * (5e-4 - 6e-5), 1e-18);
}

TEST_P(PlasticBranch, UnloadingIsContinuousAtDmaxAndZeroAtDp) {
  const double n_u = GetParam();
  const PlasticCurveSet set(example_virgin(), example_plasticity(n_u));
  for (double d_max : {4e-5, 3e-4, 1e-3, 1.4e-3}) {
    const double d_p = set.residual(d_max);
    const double f_top = set.virgin().force(d_max);
    EXPECT_NEAR(set.force(d_max * (1 - 1e-12), d_max), f_top, 1e-6 * f_top);
    EXPECT_EQ(set.force(d_max, d_max), f_top);
    EXPECT_EQ(set.force(d_p, d_max), 0.0);
    EXPECT_EQ(set.force(0.5 * d_p, d_max), 0.0);
    if (d_p > 0) {
      EXPECT_GT(set.force(d_p + 1e-3 * (d_max - d_p), d_max), 0.0);
    }
    // The branch formula at its midpoint; below the elastic limit (6e-5 m) the virgin curve.
    const double mid = 0.5 * (d_p + d_max);
    const double expected = d_max <= 6e-5 ? set.virgin().force(mid) : f_top * std::pow(0.5, n_u);
    EXPECT_NEAR(set.force(mid, d_max), expected, 1e-9 * f_top);
    // Past d_max the virgin curve resumes.
    EXPECT_EQ(set.force(1.1 * d_max, d_max), set.virgin().force(1.1 * d_max));
  }
}

// physics.md §3: below the elastic limit the contact is elastic whatever n_u: unloading and
// reloading follow the virgin curve, the stored energy is the virgin curve's, nothing is
// dissipated. Just past the limit the branch f_max ((d - d_p)/(d_max - d_p))^n_u takes over.
TEST_P(PlasticBranch, BelowTheElasticLimitUnloadingFollowsTheVirginCurve) {
  const double n_u = GetParam();
  const PlasticCurveSet set(example_virgin(), example_plasticity(n_u));
  const double d_y = 6e-5;  // m, example_plasticity's elastic limit
  for (const double d_max : {1e-5, 4e-5, d_y}) {
    for (const double frac : {0.1, 0.5, 0.9}) {
      const double d = frac * d_max;
      EXPECT_EQ(set.force(d, d_max), set.virgin().force(d)) << d_max;
      EXPECT_EQ(set.evaluate(d, set.branch(d_max)).force, set.virgin().force(d));
      EXPECT_NEAR(set.stored_energy(d, d_max), set.virgin().energy(d), 1e-12 * set.virgin().energy(d_max));
    }
    EXPECT_NEAR(set.plastic_work(d_max), 0.0, 1e-12 * set.virgin().energy(d_max));
  }
  const double past = 1.5 * d_y, mid = 0.5 * past + 0.5 * set.residual(past);
  if (n_u != 1.0) {
    EXPECT_NE(set.force(mid, past), set.virgin().force(mid));
  }
}

TEST_P(PlasticBranch, SlopeIsTheDerivativeOfForce) {
  const PlasticCurveSet set(example_virgin(), example_plasticity(GetParam()));
  const double d_max = 8e-4, d_p = set.residual(d_max);
  for (double frac : {0.2, 0.5, 0.9}) {
    const double d = d_p + frac * (d_max - d_p), h = 1e-9;
    const double fd = (set.force(d + h, d_max) - set.force(d - h, d_max)) / (2 * h);
    EXPECT_NEAR(set.slope(d, d_max), fd, 1e-5 * std::abs(fd));
  }
  EXPECT_EQ(set.slope(0.5 * d_p, d_max), 0.0);
}

TEST_P(PlasticBranch, EvaluateEqualsForceSlopeAndStoredEnergy) {
  // evaluate(d, d_max) and evaluate(d, branch(d_max)) (f_v(d_max) and d_p looked up once)
  // give what force(), slope() and stored_energy() give one by one, on every branch, on the
  // virgin curve past d_max, below the elastic limit, at d = 0 and below.
  const PlasticCurveSet set(example_virgin(), example_plasticity(GetParam()));
  auto near = [](double x, double y) { return std::abs(x - y) <= 1e-14 * std::max(std::abs(y), 1e-300); };
  for (double d_max : {0.0, 4e-5, 3e-4, 1e-3}) {
    const PlasticCurveSet::Branch b = set.branch(d_max);
    for (double frac : {-0.1, 0.0, 0.3, 0.5, 0.7, 0.999, 1.0, 1.3}) {
      const double d = frac * std::max(d_max, 1e-4);
      const double f = set.force(d, d_max), k = set.slope(d, d_max);
      const double e = d > 0.0 ? set.stored_energy(d, d_max) : 0.0;
      for (const PlasticCurveSet::State& s : {set.evaluate(d, d_max), set.evaluate(d, b)}) {
        EXPECT_TRUE(near(s.force, f)) << "d_max " << d_max << " d " << d << ": " << s.force << " vs " << f;
        EXPECT_TRUE(near(s.slope, k)) << "d_max " << d_max << " d " << d << ": " << s.slope << " vs " << k;
        EXPECT_TRUE(near(s.energy, e)) << "d_max " << d_max << " d " << d << ": " << s.energy << " vs " << e;
      }
    }
  }
}

TEST_P(PlasticBranch, StoredEnergyIsTheIntegralOfTheUnloadingBranch) {
  const PlasticCurveSet set(example_virgin(), example_plasticity(GetParam()));
  const double d_max = 9e-4, d_p = set.residual(d_max);
  for (double d : {d_p + 0.3 * (d_max - d_p), d_max}) {
    const double brute =
        test::simpson([&](double x) { return set.force(x, d_max); }, d_p, d, 100000);
    EXPECT_NEAR(set.stored_energy(d, d_max), brute, 1e-7 * brute);
  }
  EXPECT_EQ(set.stored_energy(0.9 * d_p, d_max), 0.0);
  // On the virgin curve, d_max = d.
  EXPECT_EQ(set.stored_energy(1e-3, 5e-4), set.stored_energy(1e-3, 1e-3));
}

TEST_P(PlasticBranch, HysteresisAreaOfOneCycleIsThePlasticWork) {
  const PlasticCurveSet set(example_virgin(), example_plasticity(GetParam()));
  for (double d_max : {2e-4, 9e-4, 1.1e-3}) {
    // Load from 0 to d_max (history grows with d), then unload to d_p and below.
    const double load =
        test::simpson([&](double x) { return set.force(x, x); }, 0.0, d_max, 200000);
    const double unload =
        test::simpson([&](double x) { return set.force(x, d_max); }, 0.0, d_max, 200000);
    EXPECT_NEAR(load - unload, set.plastic_work(d_max), 1e-6 * std::abs(load - unload));
  }
  EXPECT_GT(set.plastic_work(2e-4), 0.0);
  EXPECT_GT(set.plastic_work(9e-4), set.plastic_work(2e-4));
}

TEST_P(PlasticBranch, EnergyReleaseOnsetFlagsSteepDensification) {
  // interface.md's example (k_d = 5e9 with lambda_p = 0.6): before the walls touch the
  // dissipation grows; inside the touch blend (from 1.013e-3 m) the unloading branch from
  // the steep curve returns more than loading put in.
  const PlasticCurveSet set(example_virgin(), example_plasticity(GetParam()));
  const double onset = set.energy_release_onset(2e-3);
  EXPECT_GT(onset, 9.5e-4);
  EXPECT_LT(onset, 1.25e-3);
  EXPECT_LT(set.plastic_work(1.1e-3), 0.0);
  // Without residual deformation the release starts no later.
  PlasticitySpec p = example_plasticity(GetParam());
  p.lambda_p = 0.0;
  const PlasticCurveSet elastic(example_virgin(), p);
  EXPECT_LT(elastic.energy_release_onset(2e-3), onset + 1e-12);
}

INSTANTIATE_TEST_SUITE_P(UnloadExponents, PlasticBranch, ::testing::Values(1.0, 2.0, 3.5));

TEST(PlasticBranch, ReloadingRetracesTheBranchThenTheVirginCurve) {
  const PlasticCurveSet set(example_virgin(), example_plasticity(2.0));
  double d_max = 0.0;
  // load to 6e-4, unload to 3e-4, reload to 9e-4: force must match the rule at every point.
  auto path = [&](double from, double to) {
    for (int k = 0; k <= 1000; ++k) {
      const double d = from + (to - from) * k / 1000.0;
      const double f = set.force(d, d_max);
      const double expected = d >= d_max ? set.virgin().force(d) : set.force(d, d_max);
      EXPECT_EQ(f, expected);
      d_max = std::max(d_max, d);
    }
  };
  path(0.0, 6e-4);
  const double f_unload_at_4 = set.force(4e-4, d_max);
  path(6e-4, 3e-4);
  path(3e-4, 6e-4);
  EXPECT_EQ(set.force(4e-4, d_max), f_unload_at_4);  // same branch on the way back
  path(6e-4, 9e-4);
  EXPECT_EQ(d_max, 9e-4);
}

TEST(PlasticBranch, ConvexUnloadingLiesBelowTheStraightLine) {
  const PlasticCurveSet linear(example_virgin(), example_plasticity(1.0));
  const PlasticCurveSet convex(example_virgin(), example_plasticity(2.0));
  const double d_max = 8e-4, d = 0.5 * (d_max + linear.residual(d_max));
  EXPECT_LT(convex.force(d, d_max), linear.force(d, d_max));
  EXPECT_GT(convex.plastic_work(d_max), linear.plastic_work(d_max));
}

TEST(PlasticBranch, MaxSlopeBoundsEverySampledTangent) {
  const PlasticCurveSet set(example_virgin(), example_plasticity(2.0));
  const double limit = 1e-3;
  const double bound = set.max_slope(limit);
  for (int i = 1; i <= 50; ++i) {
    const double d_max = limit * i / 50.0, d_p = set.residual(d_max);
    for (int k = 0; k <= 50; ++k) {
      const double d = d_p + (d_max - d_p) * k / 50.0;
      EXPECT_LE(set.slope(d, d_max), bound * (1 + 1e-9));
    }
  }
}

TEST(ResidualTable, InterpolatesMonotonicallyAndStaysBelowDmax) {
  PlasticitySpec p;
  p.table_d_max = {1e-4, 3e-4, 6e-4};
  p.table_d_p = {2e-5, 1.5e-4, 4e-4};
  p.unload_exponent = 1.5;
  const PlasticCurveSet set(example_virgin(), p);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(set.residual(p.table_d_max[i]), p.table_d_p[i], 1e-15);
  EXPECT_NEAR(set.residual(0.5e-4), 1e-5, 1e-15);  // straight line from (0, 0)
  double previous = 0.0;
  for (int k = 0; k <= 2000; ++k) {
    const double d_max = 2e-3 * k / 2000.0;
    const double d_p = set.residual(d_max);
    EXPECT_GE(d_p, previous);
    EXPECT_LE(d_p, d_max);
    if (d_max > 0) {
      EXPECT_LT(d_p, d_max);
    }
    previous = d_p;
  }
}

TEST(PlasticErrors, RefusesBadPlasticityNamingTheKey) {
  const SourceRef where{"p.yaml", 7, "materials.wheat.contact.steel.plasticity"};
  const std::string at = "p.yaml:7: key 'materials.wheat.contact.steel.plasticity.";
  PlasticitySpec p = example_plasticity(1.0);
  p.source = where;
  p.lambda_p = 1.0;
  test::expect_input_error([&] { PlasticCurveSet(example_virgin(), p); },
                           at + "lambda_p': expected a value in [0, 1), got 1");
  p.lambda_p = -0.1;
  test::expect_input_error([&] { PlasticCurveSet(example_virgin(), p); },
                           at + "lambda_p': expected a value in [0, 1), got -0.1");
  p = example_plasticity(0.0);
  p.source = where;
  test::expect_input_error([&] { PlasticCurveSet(example_virgin(), p); },
                           at + "unload_exponent': expected a value > 0, got 0");
  p = example_plasticity(1.0);
  p.source = where;
  p.table_d_max = {1e-4, 2e-4};
  p.table_d_p = {5e-5, 3e-5};
  test::expect_input_error(
      [&] { PlasticCurveSet(example_virgin(), p); },
      at + "table_d_p': expected non-decreasing residual deformations >= 0 (m), got 3e-05 after "
           "5e-05");
}

}  // namespace
}  // namespace stemsim
