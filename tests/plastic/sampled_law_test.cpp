// issue 15 item 2: contact-law parameters given as distributions (the `--distributions` file
// of `stemsim fit`) are drawn per stem. Every stem's compiled law is read back through its
// virgin curve (k_e = f(d)/d on the elastic line, f_y the plateau start) and its residual
// rule (lambda_p = d_p / (d_max - d_y)); the sample mean and sd over 300 stems must match the
// distributions, the same seed must give the same laws, another seed others.
#include <gtest/gtest.h>

#include <cmath>
#include <variant>
#include <vector>

#include "contact_stage/contact_matrix.hpp"
#include "core/input_error.hpp"
#include "plastic_fixture.hpp"
#include "sim/model_builder.hpp"

namespace stemsim {
namespace {

struct Drawn {
  std::vector<double> k_e, lambda_p;
};

Drawn drawn_laws(const std::vector<std::string>& overrides) {
  const Scenario sc = test::load_scenario("tests/plastic/data/sampled-law.yaml", overrides);
  const BuiltScenario built = build_scenario(sc);
  const ContactMatrix& matrix = *built.model->contacts;
  const int wheat = matrix.partner_index("wheat");
  Drawn out;
  for (std::size_t s = 0; s < built.model->stems.size(); ++s) {
    const auto& law = std::get<PlasticLaw>(*matrix.law(static_cast<int>(s), wheat).law);
    const PlasticCurveSet& c = law.curves(false);
    const double d = 1e-6;  // m, on the elastic line (f_y / k_e ~ 67 um)
    out.k_e.push_back(c.virgin().force(d) / d);
    const double d_max = 5e-4, d_y = 6e-5;
    out.lambda_p.push_back(c.residual(d_max) / (d_max - d_y));
  }
  return out;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}
double sd(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

TEST(SampledContactLaw, EveryStemDrawsItsOwnParametersFromTheDistributions) {
  const Drawn a = drawn_laws({});
  ASSERT_EQ(a.k_e.size(), 300u);
  // k_e ~ normal(9e6, 9e5): mean within 3 standard errors (3 * 9e5 / sqrt(300) = 1.6e5).
  EXPECT_NEAR(mean(a.k_e), 9.0e6, 1.6e5);
  EXPECT_NEAR(sd(a.k_e) / 9.0e5, 1.0, 0.15);
  // lambda_p ~ uniform(0.5, 0.7): all inside, sd (0.2 / sqrt(12) = 0.0577) within 15 %.
  for (const double l : a.lambda_p) {
    EXPECT_GE(l, 0.5 - 1e-12);
    EXPECT_LE(l, 0.7 + 1e-12);
  }
  EXPECT_NEAR(sd(a.lambda_p) / (0.2 / std::sqrt(12.0)), 1.0, 0.15);
  // The same seed: the same laws, stem by stem; another seed: other draws.
  const Drawn again = drawn_laws({});
  EXPECT_EQ(a.k_e, again.k_e);
  EXPECT_EQ(a.lambda_p, again.lambda_p);
  const Drawn other = drawn_laws({"simulation.seed=6"});
  EXPECT_NE(a.k_e, other.k_e);
}

TEST(SampledContactLaw, ABadDistributionIsExit2NamingTheKey) {
  try {
    test::load_scenario("tests/plastic/data/sampled-law.yaml",
                        {"materials.wheat.contact.wheat.plasticity.lambda_p.max=1.5"});
    FAIL() << "accepted lambda_p max 1.5";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lambda_p.max"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stemsim
