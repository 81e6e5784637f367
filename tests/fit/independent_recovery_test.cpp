// `stemsim fit` recovers a known law from plate-test records made independently of its code
// (independent_law.hpp: the curve written out by hand, Delta = 2 d, F = f L), with Gaussian
// force noise of 1 % of the peak force: every parameter within 5 %, R^2 > 0.99 on every
// branch; the same data in mm or m give the same parameters; a force drop gives the crack.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fit/contact_fit.hpp"
#include "fit/measurement_csv.hpp"
#include "independent_law.hpp"

namespace stemsim {
namespace {

using test::KnownLaw;
using test::PlateTestPlan;

double rel(double fitted, double known) { return std::abs(fitted - known) / std::abs(known); }

ContactFit fit_csv(const std::string& csv, double length, double D = 3.5e-3, double t = 0.5e-3) {
  FitOptions o;
  o.mapping = ContactMapping{TestKind::Plate, length};
  o.outer_diameter = D;
  o.wall_thickness = t;
  return fit_contact(parse_measurement_csv(csv, "independent.csv"), o);
}

TEST(FitIndependent, RecoversEveryParameterWithinFivePercentFromOnePercentNoise) {
  const KnownLaw k;
  const PlateTestPlan plan;
  const ContactFit fit = fit_csv(test::plate_csv(test::plate_record(k, plan)), plan.sample_length);
  ASSERT_TRUE(fit.touch_fitted);
  ASSERT_TRUE(fit.plasticity_fitted);
  EXPECT_EQ(fit.cycles, 5);
  EXPECT_LT(rel(fit.curve.k_e, k.k_e), 0.05) << fit.curve.k_e;
  EXPECT_LT(rel(fit.curve.f_y, k.f_y), 0.05) << fit.curve.f_y;
  EXPECT_LT(rel(fit.curve.k_p, k.k_p), 0.05) << fit.curve.k_p;
  EXPECT_LT(rel(fit.curve.d_touch, k.d_touch), 0.05) << fit.curve.d_touch;
  EXPECT_LT(rel(fit.curve.k_d, k.k_d), 0.05) << fit.curve.k_d;
  EXPECT_LT(rel(fit.plasticity.elastic_limit, k.elastic_limit), 0.05)
      << fit.plasticity.elastic_limit;
  EXPECT_LT(rel(fit.plasticity.lambda_p, k.lambda_p), 0.05) << fit.plasticity.lambda_p;
  EXPECT_LT(rel(fit.plasticity.unload_exponent, k.unload_exponent), 0.05)
      << fit.plasticity.unload_exponent;
  // The virgin curve as one branch, then 5 unloading and 4 reloading branches.
  ASSERT_EQ(fit.branch_quality.size(), 10u);
  for (const BranchQuality& b : fit.branch_quality)
    EXPECT_GT(b.quality.r2, 0.99) << branch_kind_name(b.kind) << " " << b.quality.points;
  // Standard errors: present and consistent with the errors actually made (within 4 se + 1 %).
  EXPECT_GT(fit.curve_se.k_e, 0.0);
  EXPECT_GT(fit.plasticity_se.lambda_p, 0.0);
  EXPECT_LT(std::abs(fit.curve.k_e - k.k_e), 4.0 * fit.curve_se.k_e + 0.01 * k.k_e);
  EXPECT_LT(std::abs(fit.plasticity.lambda_p - k.lambda_p),
            4.0 * fit.plasticity_se.lambda_p + 0.01 * k.lambda_p);
  EXPECT_FALSE(fit.damage.found);
}

TEST(FitIndependent, MillimetresAndMetresGiveTheSameParameters) {
  const KnownLaw k;
  const PlateTestPlan plan;
  const test::PlateRecord r = test::plate_record(k, plan);
  const ContactFit mm = fit_csv(test::plate_csv(r, "Extension (mm)", 1e-3), plan.sample_length);
  const ContactFit m =
      fit_csv(test::plate_csv(r, "Displacement (m)", 1.0, "Force [kN]", 1e3), plan.sample_length);
  EXPECT_NEAR(m.curve.k_e / mm.curve.k_e, 1.0, 1e-6);
  EXPECT_NEAR(m.curve.f_y / mm.curve.f_y, 1.0, 1e-6);
  EXPECT_NEAR(m.curve.k_p / mm.curve.k_p, 1.0, 1e-6);
  EXPECT_NEAR(m.curve.d_touch / mm.curve.d_touch, 1.0, 1e-6);
  EXPECT_NEAR(m.curve.k_d / mm.curve.k_d, 1.0, 1e-6);
  EXPECT_NEAR(m.plasticity.elastic_limit / mm.plasticity.elastic_limit, 1.0, 1e-6);
  EXPECT_NEAR(m.plasticity.lambda_p / mm.plasticity.lambda_p, 1.0, 1e-6);
  EXPECT_NEAR(m.plasticity.unload_exponent / mm.plasticity.unload_exponent, 1.0, 1e-6);
}

TEST(FitIndependent, ForceDropGivesTheCrackDeformation) {
  KnownLaw k;
  k.d_crack = 4.5e-4;  // m per contact: gap reduction 0.9 mm, on the third loading
  k.damaged_factor = 0.7;
  const PlateTestPlan plan;
  const ContactFit fit = fit_csv(test::plate_csv(test::plate_record(k, plan)), plan.sample_length);
  ASSERT_TRUE(fit.damage.found);
  EXPECT_LT(rel(fit.damage.crack_deformation, k.d_crack), 0.05) << fit.damage.crack_deformation;
  EXPECT_NEAR(fit.damage.relative_drop, 0.3, 0.1);
  EXPECT_TRUE(fit.damage.damaged_set);
  // The points before the crack still give the intact law.
  EXPECT_LT(rel(fit.curve.k_e, k.k_e), 0.05) << fit.curve.k_e;
  EXPECT_LT(rel(fit.plasticity.lambda_p, k.lambda_p), 0.05) << fit.plasticity.lambda_p;
  EXPECT_GT(fit.overall.r2, 0.98);
}

TEST(FitIndependent, AFirstCycleBelowTheElasticLimitKeepsItFree) {
  // The first unloading starts at d_max = 50 um < elastic_limit = 60 um: no residual
  // deformation there; elastic_limit is not bounded by that branch's d_max.
  const KnownLaw k;
  PlateTestPlan plan;
  plan.amplitudes_mm = {0.1, 0.5, 0.8, 1.0, 1.2, 1.4};
  const ContactFit fit = fit_csv(test::plate_csv(test::plate_record(k, plan)), plan.sample_length);
  ASSERT_TRUE(fit.plasticity_fitted);
  EXPECT_LT(rel(fit.plasticity.elastic_limit, k.elastic_limit), 0.05)
      << fit.plasticity.elastic_limit;
  EXPECT_LT(rel(fit.plasticity.lambda_p, k.lambda_p), 0.05) << fit.plasticity.lambda_p;
  EXPECT_LT(rel(fit.plasticity.unload_exponent, k.unload_exponent), 0.05)
      << fit.plasticity.unload_exponent;
}

TEST(FitIndependent, NoForceDropGivesANote) {
  const KnownLaw k;
  const PlateTestPlan plan;
  const ContactFit fit = fit_csv(test::plate_csv(test::plate_record(k, plan)), plan.sample_length);
  EXPECT_FALSE(fit.damage.found);
  EXPECT_THAT(fit.notes, ::testing::Contains(::testing::HasSubstr("no sudden force drop")));
}

}  // namespace
}  // namespace stemsim
