// `stemsim fit` recovers a known law from synthetic measurements generated with it
// (VirginCurve + PlasticCurveSet, units mm and N, several cycles, deterministic noise).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fit/contact_fit.hpp"
#include "fit/measurement_csv.hpp"
#include "fit/virgin_fit.hpp"
#include "synthetic_test_data.hpp"

namespace stemsim {
namespace {

using test::SyntheticTest;

double rel(double fitted, double known) { return std::abs(fitted - known) / std::abs(known); }

ContactFit fit_synthetic(const SyntheticTest& t, double D, double wall,
                         TestKind kind = TestKind::Plate) {
  const Measurement m =
      parse_measurement_csv(test::synthetic_csv(test::synthetic_rows(t)), "synthetic.csv");
  FitOptions o;
  o.mapping = ContactMapping{kind, t.sample_length};
  o.outer_diameter = D;
  o.wall_thickness = wall;
  return fit_contact(m, o);
}

TEST(FitRecovery, ThreeCyclesWheatOnSteel) {
  const SyntheticTest t = test::wheat_steel_cycles();
  const ContactFit fit = fit_synthetic(t, 3.5e-3, 0.5e-3);
  EXPECT_LT(rel(fit.curve.k_e, t.curve.k_e), 0.03) << fit.curve.k_e;
  EXPECT_LT(rel(fit.curve.f_y, t.curve.f_y), 0.03) << fit.curve.f_y;
  // The plateau rises by only ~2% of f_y over the data: a loose check.
  EXPECT_LT(rel(fit.curve.k_p, t.curve.k_p), 0.5) << fit.curve.k_p;
  // Wall contact (gap 2.5 mm) is never reached by 1.2 mm: d_touch = (D - 2t)/2, not fitted.
  EXPECT_FALSE(fit.touch_fitted);
  EXPECT_DOUBLE_EQ(fit.curve.d_touch, 0.5 * (3.5e-3 - 2 * 0.5e-3));
  ASSERT_TRUE(fit.plasticity_fitted);
  EXPECT_EQ(fit.cycles, 3);
  EXPECT_LT(rel(fit.plasticity.lambda_p, t.plasticity.lambda_p), 0.03) << fit.plasticity.lambda_p;
  EXPECT_LT(rel(fit.plasticity.elastic_limit, t.plasticity.elastic_limit), 0.15)
      << fit.plasticity.elastic_limit;
  EXPECT_LT(rel(fit.plasticity.unload_exponent, t.plasticity.unload_exponent), 0.05)
      << fit.plasticity.unload_exponent;
  EXPECT_GT(fit.virgin.r2, 0.99);
  EXPECT_GT(fit.overall.r2, 0.99);
  // Noise is uniform in +-0.02 N: its RMS is 0.02/sqrt(3) = 0.0115 N; the fit cannot beat it
  // by much and should not be much worse.
  EXPECT_GT(fit.overall.rmse, 0.8 * 0.02 / std::sqrt(3.0));
  EXPECT_LT(fit.overall.rmse, 1.5 * 0.02 / std::sqrt(3.0));
}

TEST(FitRecovery, StemStemKindUsesTheSameHalving) {
  // Overlap delta shared by two stems in series: d = delta / 2, f = F / L, as for plates.
  const SyntheticTest t = test::wheat_steel_cycles();
  const ContactFit fit = fit_synthetic(t, 0.0, 0.0, TestKind::StemStem);
  EXPECT_LT(rel(fit.curve.k_e, t.curve.k_e), 0.03);
  EXPECT_LT(rel(fit.curve.f_y, t.curve.f_y), 0.03);
  // Without a section, wall contact is a placeholder beyond the data.
  EXPECT_FALSE(fit.touch_fitted);
  EXPECT_DOUBLE_EQ(fit.curve.d_touch, 2.0 * 0.5 * 1.2e-3);
  EXPECT_THAT(fit.notes, ::testing::Contains(::testing::HasSubstr("placeholders")));
}

TEST(FitRecovery, DensificationFromOneRamp) {
  SyntheticTest t;
  t.curve = CurveSpec{9.0e6, 600.0, 2.0e4, 1.25e-3, 5.0e6};
  t.plasticity.elastic_limit = 6.0e-5;
  t.plasticity.lambda_p = 0.6;
  t.plasticity.unload_exponent = 2.0;
  t.amplitudes_mm = {2.9};  // per contact 1.45 mm, past d_touch
  t.unload = false;
  t.step_mm = 0.005;
  t.noise_N = 0.01;
  const ContactFit fit = fit_synthetic(t, 3.5e-3, 0.5e-3);
  ASSERT_TRUE(fit.touch_fitted);
  EXPECT_LT(rel(fit.curve.k_e, t.curve.k_e), 0.03) << fit.curve.k_e;
  EXPECT_LT(rel(fit.curve.f_y, t.curve.f_y), 0.03) << fit.curve.f_y;
  EXPECT_LT(rel(fit.curve.d_touch, t.curve.d_touch), 0.03) << fit.curve.d_touch;
  EXPECT_LT(rel(fit.curve.k_d, t.curve.k_d), 0.1) << fit.curve.k_d;
  EXPECT_GT(fit.virgin.r2, 0.999);
  // No unloading: plasticity stays at the reader's defaults, and a note says so.
  EXPECT_FALSE(fit.plasticity_fitted);
  EXPECT_EQ(fit.plasticity.lambda_p, 0.0);
  EXPECT_THAT(fit.notes, ::testing::Contains(::testing::HasSubstr("no unloading branch")));
}

TEST(FitRecovery, DensificationFoundWithoutSection) {
  SyntheticTest t;
  t.curve = CurveSpec{9.0e6, 600.0, 2.0e4, 1.25e-3, 5.0e6};
  t.amplitudes_mm = {2.9};
  t.unload = false;
  t.step_mm = 0.005;
  t.noise_N = 0.01;
  const ContactFit fit = fit_synthetic(t, 0.0, 0.0);
  ASSERT_TRUE(fit.touch_fitted);
  EXPECT_LT(rel(fit.curve.d_touch, t.curve.d_touch), 0.03) << fit.curve.d_touch;
  EXPECT_LT(rel(fit.curve.k_d, t.curve.k_d), 0.1) << fit.curve.k_d;
}

TEST(FitRecovery, MicrometresAndKilonewtonsGiveTheSameFit) {
  const SyntheticTest t = test::wheat_steel_cycles();
  const auto rows = test::synthetic_rows(t);
  FitOptions o;
  o.mapping = ContactMapping{TestKind::Plate, t.sample_length};
  const ContactFit mm = fit_contact(parse_measurement_csv(test::synthetic_csv(rows), "a.csv"), o);
  const ContactFit um = fit_contact(
      parse_measurement_csv(
          test::synthetic_csv(rows, "Time (s),Displacement (um),Force (kN)", 1e-6, 1e3), "b.csv"),
      o);
  EXPECT_NEAR(um.curve.k_e, mm.curve.k_e, 1e-4 * mm.curve.k_e);
  EXPECT_NEAR(um.curve.f_y, mm.curve.f_y, 1e-4 * mm.curve.f_y);
  EXPECT_NEAR(um.plasticity.lambda_p, mm.plasticity.lambda_p, 1e-3);
}

TEST(FitRecovery, NegativeCompressionIsFlipped) {
  const SyntheticTest t = test::wheat_steel_cycles();
  auto rows = test::synthetic_rows(t);
  for (auto& v : rows.gap_mm) v = -v;
  for (auto& v : rows.force_N) v = -v;
  FitOptions o;
  o.mapping = ContactMapping{TestKind::Plate, t.sample_length};
  const ContactFit fit = fit_contact(parse_measurement_csv(test::synthetic_csv(rows), "n.csv"), o);
  EXPECT_LT(rel(fit.curve.k_e, t.curve.k_e), 0.03);
  EXPECT_THAT(fit.notes, ::testing::Contains(::testing::HasSubstr("'Load (N)' is negative")));
  EXPECT_THAT(fit.notes, ::testing::Contains(::testing::HasSubstr("'Extension (mm)' is negative")));
}

TEST(HingeGuess, ExactCornerLines) {
  // Two straight lines, corner at d = 1e-4: the hinge regression finds them exactly.
  std::vector<double> d, f;
  for (int i = 0; i <= 100; ++i) {
    d.push_back(i * 4e-6);
    f.push_back(d.back() <= 1e-4 ? 9e6 * d.back() : 900.0 + 1e5 * (d.back() - 1e-4));
  }
  const HingeGuess g = hinge_guess(d, f, false);
  EXPECT_NEAR(g.curve.k_e, 9e6, 0.01 * 9e6);
  EXPECT_NEAR(g.curve.f_y, 900.0, 0.01 * 900.0);
  EXPECT_NEAR(g.curve.k_p, 1e5, 0.05 * 1e5);
}

}  // namespace
}  // namespace stemsim
