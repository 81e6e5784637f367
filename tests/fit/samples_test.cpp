// Several samples: three plate tests made from known laws whose parameters are m - a, m, m + a
// (independent_law.hpp, 1 % noise), so the true sample mean is m and the true sample sd
// (n - 1) is a: the fitted mean and sd are within 10 %. Correlations follow the sign pattern.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fit/contact_fit.hpp"
#include "fit/measurement_csv.hpp"
#include "fit/sample_statistics.hpp"
#include "fit/samples_report.hpp"
#include "independent_law.hpp"

namespace stemsim {
namespace {

using test::KnownLaw;

struct Spread {
  const char* name;
  double mean, a;  // parameter values mean + s a, s = sign[i] for sample i
  int sign[3];
};

// 20 % spread; k_e, f_y and k_d rise together, lambda_p falls against them.
const Spread kSpreads[] = {
    {"k_e", 9.0e6, 1.8e6, {-1, 0, 1}},  {"f_y", 600.0, 120.0, {-1, 0, 1}},
    {"k_p", 4.0e5, 0.8e5, {1, -1, 0}},  {"d_touch", 5.0e-4, 0.5e-4, {0, 1, -1}},
    {"k_d", 5.0e6, 1.0e6, {-1, 0, 1}},  {"elastic_limit", 6.0e-5, 1.2e-5, {1, 0, -1}},
    {"lambda_p", 0.6, 0.1, {1, 0, -1}}, {"unload_exponent", 2.0, 0.4, {0, -1, 1}},
};

KnownLaw sample_law(int i) {
  auto v = [&](int k) { return kSpreads[k].mean + kSpreads[k].sign[i] * kSpreads[k].a; };
  KnownLaw law;
  law.k_e = v(0);
  law.f_y = v(1);
  law.k_p = v(2);
  law.d_touch = v(3);
  law.k_d = v(4);
  law.elastic_limit = v(5);
  law.lambda_p = v(6);
  law.unload_exponent = v(7);
  return law;
}

std::vector<ContactFit> fit_three() {
  std::vector<ContactFit> fits;
  for (int i = 0; i < 3; ++i) {
    test::PlateTestPlan plan;
    plan.seed = 1000 + std::uint64_t(i);
    FitOptions o;
    o.mapping = ContactMapping{TestKind::Plate, plan.sample_length};
    o.outer_diameter = 3.5e-3;
    o.wall_thickness = 0.5e-3;
    fits.push_back(fit_contact(
        parse_measurement_csv(test::plate_csv(test::plate_record(sample_law(i), plan)), "s.csv"),
        o));
  }
  return fits;
}

TEST(FitSamples, ThreeSamplesGiveMeanAndSdWithinTenPercent) {
  const std::vector<ContactFit> fits = fit_three();
  const std::vector<ParameterColumn> cols = parameter_columns(fits);
  ASSERT_EQ(cols.size(), 8u);  // no crack in these samples
  for (std::size_t k = 0; k < cols.size(); ++k) {
    SCOPED_TRACE(cols[k].name);
    EXPECT_EQ(cols[k].name, kSpreads[k].name);
    EXPECT_TRUE(cols[k].fitted);
    EXPECT_NEAR(cols[k].mean, kSpreads[k].mean, 0.10 * kSpreads[k].mean);
    EXPECT_NEAR(cols[k].sd, kSpreads[k].a, 0.10 * kSpreads[k].a);
  }
}

TEST(FitSamples, CorrelatedParametersAreReported) {
  const std::vector<ParameterColumn> cols = parameter_columns(fit_three());
  const auto r = correlation_matrix(cols);
  EXPECT_GT(r[0][1], 0.9);   // k_e, f_y: same pattern
  EXPECT_LT(r[0][6], -0.9);  // k_e, lambda_p: opposite
  EXPECT_NEAR(r[0][0], 1.0, 1e-12);
  const auto pairs = correlated_pairs(cols, r);
  const auto has = [&](std::size_t a, std::size_t b) {
    return std::any_of(pairs.begin(), pairs.end(),
                       [&](const CorrelatedPair& p) { return p.a == a && p.b == b; });
  };
  EXPECT_TRUE(has(0, 1));
  EXPECT_TRUE(has(0, 6));
  EXPECT_FALSE(has(0, 3));  // k_e (-1, 0, 1) against d_touch (0, 1, -1): r = -0.5
  EXPECT_THAT(correlation_text(cols, r), ::testing::HasSubstr("correlated: k_e and f_y"));
}

TEST(FitSamples, LognormalOnlyForPositiveRightSkewedSamples) {
  ParameterColumn skewed{"x", "x", "m", {1.0, 1.1, 3.0}};
  ParameterColumn symmetric{"y", "y", "m", {1.0, 2.0, 3.0}};
  ParameterColumn negative{"z", "z", "m", {-1.0, -0.9, 1.0}};
  describe_column(skewed);
  describe_column(symmetric);
  describe_column(negative);
  EXPECT_TRUE(skewed.lognormal);
  EXPECT_FALSE(symmetric.lognormal);
  EXPECT_FALSE(negative.lognormal);
  EXPECT_NEAR(symmetric.sd, 1.0, 1e-12);  // n - 1
  const std::string yaml = distributions_yaml({"x.csv", "y.csv", "z.csv"}, {skewed, symmetric});
  EXPECT_THAT(yaml, ::testing::HasSubstr("x: {dist: lognormal, mean: 1.7, sd: "));
  EXPECT_THAT(yaml, ::testing::HasSubstr("y: {dist: normal, mean: 2, sd: 1}"));
}

}  // namespace
}  // namespace stemsim
