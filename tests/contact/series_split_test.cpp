// Stem–stem overlap shared in series: f_1(d_1) = f_2(d_2), d_1 + d_2 = delta.
#include "contact/series_split.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stemsim {
namespace {

const SourceRef kWhere{"s.yaml", 1, "loading"};

PlasticCurveSet make_set(double k_e, double f_y, double lambda_p, double n_u) {
  CurveSpec c{k_e, f_y, 0.02 * k_e, 1.25e-3, 50 * k_e};
  PlasticitySpec p;
  p.elastic_limit = 0.5 * f_y / k_e;
  p.lambda_p = lambda_p;
  p.unload_exponent = n_u;
  return PlasticCurveSet(VirginCurve::from_curve(c, kWhere), p);
}

TEST(SeriesSplit, IdenticalStemsShareEqually) {
  const PlasticCurveSet a = make_set(9e6, 600, 0.6, 2.0);
  const PlasticCurveSet b = make_set(9e6, 600, 0.6, 2.0);  // equal, but another object
  for (double delta : {1e-5, 2e-4, 1.5e-3}) {
    const SeriesSplit same = split_overlap(a, 3e-4, a, 3e-4, delta);
    EXPECT_EQ(same.d1, delta / 2);
    EXPECT_EQ(same.d2, delta / 2);
    const SeriesSplit equal = split_overlap(a, 0.0, b, 0.0, delta);
    EXPECT_NEAR(equal.d1, delta / 2, 1e-11 * delta);
    EXPECT_NEAR(equal.d1 + equal.d2, delta, 1e-15 * delta);
  }
}

TEST(SeriesSplit, DifferentStemsCarryEqualForces) {
  const PlasticCurveSet soft = make_set(4e6, 300, 0.5, 1.0);
  const PlasticCurveSet stiff = make_set(2e7, 1500, 0.7, 3.0);
  for (double dm1 : {0.0, 2e-4, 8e-4})
    for (double dm2 : {0.0, 1e-4, 5e-4})
      for (double delta : {3e-5, 4e-4, 1.2e-3, 2.5e-3}) {
        const SeriesSplit s = split_overlap(soft, dm1, stiff, dm2, delta);
        EXPECT_NEAR(s.d1 + s.d2, delta, 1e-10 * delta);
        EXPECT_GE(s.d1, 0.0);
        EXPECT_GE(s.d2, 0.0);
        const double f1 = soft.force(s.d1, dm1), f2 = stiff.force(s.d2, dm2);
        EXPECT_NEAR(f1, f2, 1e-10 * std::max(f1, 1.0))
            << "dm1 " << dm1 << " dm2 " << dm2 << " delta " << delta;
        EXPECT_NEAR(s.force, f1, 1e-10 * std::max(f1, 1.0));
      }
}

TEST(SeriesSplit, TwoUnloadingBranchesWithOneExponentMeetAtEqualForce) {
  // Both parts on their unloading branches (the closed-form root): equal forces, the parts
  // inside [d_p, d_max] on each side, states equal to the curve evaluated at each part.
  for (double n_u : {1.0, 2.0, 1.5}) {
    const PlasticCurveSet a = make_set(9e6, 600, 0.6, n_u);
    const PlasticCurveSet b = make_set(2e7, 1500, 0.4, n_u);
    const double dm1 = 8e-4, dm2 = 5e-4;
    const double dp1 = a.residual(dm1), dp2 = b.residual(dm2);
    int on_branches = 0;
    for (double t : {0.05, 0.3, 0.6, 0.9, 0.99}) {
      const double delta = dp1 + dp2 + t * ((dm1 - dp1) + (dm2 - dp2));
      const SeriesSplit s = split_overlap(a, dm1, b, dm2, delta);
      const double f1 = a.force(s.d1, dm1), f2 = b.force(s.d2, dm2);
      EXPECT_NEAR(s.d1 + s.d2, delta, 1e-15 * delta);
      EXPECT_NEAR(f1, f2, 1e-10 * f1) << "n_u " << n_u << " t " << t;
      EXPECT_NEAR(s.force, f1, 1e-10 * f1);
      EXPECT_GT(f1, 0.0);
      const PlasticCurveSet::State e1 = a.evaluate(s.d1, dm1), e2 = b.evaluate(s.d2, dm2);
      EXPECT_DOUBLE_EQ(s.state1.slope, e1.slope);
      EXPECT_DOUBLE_EQ(s.state2.energy, e2.energy);
      if (s.d1 > dp1 && s.d1 < dm1 && s.d2 > dp2 && s.d2 < dm2) ++on_branches;
    }
    EXPECT_GE(on_branches, 3) << "the cases must exercise both branches, n_u " << n_u;
  }
}

TEST(SeriesSplit, SofterStemTakesMoreOfTheOverlap) {
  const PlasticCurveSet soft = make_set(4e6, 300, 0.5, 1.0);
  const PlasticCurveSet stiff = make_set(2e7, 1500, 0.7, 3.0);
  // Both elastic: f = k d -> d1 / d2 = k2 / k1.
  const double delta = 2e-5;
  const SeriesSplit s = split_overlap(soft, 0.0, stiff, 0.0, delta);
  EXPECT_NEAR(s.d1 / s.d2, 2e7 / 4e6, 1e-6);
}

TEST(SeriesSplit, BothUnloadedBelowResidualTakesTheMidpointOfTheZeroInterval) {
  const PlasticCurveSet a = make_set(9e6, 600, 0.6, 2.0);
  const PlasticCurveSet b = make_set(2e7, 1500, 0.7, 2.0);
  const double dm1 = 8e-4, dm2 = 6e-4;
  const double dp1 = a.residual(dm1), dp2 = b.residual(dm2);
  const double delta = 0.5 * (dp1 + dp2);  // both forces are zero for d1 in [delta - dp2, dp1]
  const SeriesSplit s = split_overlap(a, dm1, b, dm2, delta);
  const double lo = std::max(0.0, delta - dp2), hi = std::min(delta, dp1);
  EXPECT_NEAR(s.d1, 0.5 * (lo + hi), 1e-10 * delta);
  EXPECT_EQ(s.force, 0.0);
}

TEST(SeriesSplit, NoOverlapNoForce) {
  const PlasticCurveSet a = make_set(9e6, 600, 0.6, 2.0);
  const SeriesSplit s = split_overlap(a, 0.0, a, 1e-4, 0.0);
  EXPECT_EQ(s.force, 0.0);
  EXPECT_EQ(s.d1 + s.d2, 0.0);
}

}  // namespace
}  // namespace stemsim
