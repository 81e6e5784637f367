// PlasticLaw: intact/damaged sets, cracking, and refusal of every bad parameter with
// file:line and the key.
#include "contact/plastic_law.hpp"

#include <gtest/gtest.h>

#include "contact_test_support.hpp"

namespace stemsim {
namespace {

const StemSection kSection{3.5e-3, 0.5e-3};

MaterialSpec wheat() {
  MaterialSpec m;
  m.name = "wheat";
  m.youngs_modulus = 5.0e9;
  m.source = {"scenario.yaml", 4, "materials.wheat"};
  return m;
}

ContactSpec example_spec() {
  ContactSpec s;
  s.model = "plastic";
  s.source = test::contact_source();
  s.intact.loading.form = LoadingSpec::Form::Curve;
  s.intact.loading.curve = {9.0e6, 600, 2.0e4, 1.25e-3, 5.0e9};
  s.intact.plasticity.elastic_limit = 6e-5;
  s.intact.plasticity.lambda_p = 0.6;
  s.intact.plasticity.unload_exponent = 2.0;
  s.has_damage = true;
  s.crack_deformation = 8e-4;
  s.bending_factor = 0.1;
  s.damping.kind = DampingSpec::Kind::Restitution;
  s.damping.value = 0.5;
  return s;
}

const std::string kAt = "wheat-steel.yaml:12: key 'materials.wheat.contact.steel.";

TEST(PlasticLaw, DamagedFallsBackToTheIntactSet) {
  const PlasticLaw law(example_spec(), kSection, wheat());
  EXPECT_EQ(&law.curves(true), &law.curves(false));
  EXPECT_FALSE(law.cracks(7.9e-4));
  EXPECT_TRUE(law.cracks(8.1e-4));
  EXPECT_EQ(law.bending_factor(), 0.1);
  EXPECT_NEAR(law.curves(false).virgin().slope(1e-6), 9.0e6, 1.0);
}

TEST(PlasticLaw, OwnDamagedSetIsUsed) {
  ContactSpec s = example_spec();
  PlasticSetSpec damaged;
  damaged.loading.form = LoadingSpec::Form::Table;
  damaged.loading.deformation = {0, 5e-4, 1e-3};
  damaged.loading.force_per_length = {0, 200, 300};
  damaged.plasticity.lambda_p = 0.3;
  s.damaged = damaged;
  const PlasticLaw law(s, kSection, wheat());
  EXPECT_NE(&law.curves(true), &law.curves(false));
  EXPECT_NEAR(law.curves(true).virgin().force(5e-4), 200.0, 1e-9);
  EXPECT_NEAR(law.curves(true).residual(1e-3), 3e-4, 1e-15);
}

TEST(PlasticLaw, DerivedDefaultsUseTheStemSection) {
  ContactSpec s = example_spec();
  s.intact.loading = {};
  s.intact.loading.form = LoadingSpec::Form::Derived;
  const PlasticLaw law(s, kSection, wheat());
  const double tr = 0.5 / 1.75;
  EXPECT_NEAR(law.curves(false).virgin().slope(1e-8), 1.12 * 5.0e9 * tr * tr * tr, 1e3);
}

TEST(PlasticLaw, WithoutDamageNeverCracks) {
  ContactSpec s = example_spec();
  s.has_damage = false;
  s.crack_deformation = 0.0;
  const PlasticLaw law(s, kSection, wheat());
  EXPECT_FALSE(law.cracks(1.0));
}

TEST(PlasticLawErrors, EachBadParameterIsRefusedWithItsKey) {
  auto refused = [](void (*edit)(ContactSpec&), const std::string& message) {
    ContactSpec s = example_spec();
    edit(s);
    test::expect_input_error([&] { PlasticLaw(s, kSection, wheat()); }, message);
  };
  refused([](ContactSpec& s) { s.intact.loading.curve.d_touch = 4e-3; },
          kAt +
              "loading.curve.d_touch': expected a deformation below the outer diameter "
              "D = 0.0035 m, got 0.004");
  refused(
      [](ContactSpec& s) {
        s.intact.loading.form = LoadingSpec::Form::Table;
        s.intact.loading.deformation = {0, 1e-4, 2e-4};
        s.intact.loading.force_per_length = {0, 500, 400};
      },
      kAt +
          "loading.table.force_per_length': expected non-decreasing values (a monotone "
          "loading curve), got 400 after 500");
  refused([](ContactSpec& s) { s.intact.loading.curve.k_d = -5.0; },
          kAt + "loading.curve.k_d': expected a value >= 0, got -5");
  refused([](ContactSpec& s) { s.intact.loading.curve.k_e = -9.0e6; },
          kAt + "loading.curve.k_e': expected a value > 0, got -9e+06");
  refused([](ContactSpec& s) { s.intact.plasticity.lambda_p = 1.2; },
          kAt + "plasticity.lambda_p': expected a value in [0, 1), got 1.2");
  refused([](ContactSpec& s) { s.intact.plasticity.unload_exponent = -1.0; },
          kAt + "plasticity.unload_exponent': expected a value > 0, got -1");
  refused([](ContactSpec& s) { s.crack_deformation = 0.0; },
          kAt + "damage.crack_deformation': expected a deformation > 0 (m), got 0");
  refused([](ContactSpec& s) { s.bending_factor = 0.0; },
          kAt + "damage.bending_factor': expected a factor in (0, 1], got 0");
  refused([](ContactSpec& s) { s.bending_factor = 1.5; },
          kAt + "damage.bending_factor': expected a factor in (0, 1], got 1.5");
  refused([](ContactSpec& s) { s.damping.value = 1.5; },
          kAt + "damping.restitution': expected a coefficient in (0, 1], got 1.5");
  refused(
      [](ContactSpec& s) {
        PlasticSetSpec damaged;
        damaged.plasticity.lambda_p = 1.0;
        s.damaged = damaged;
      },
      kAt + "damaged.plasticity.lambda_p': expected a value in [0, 1), got 1");
}

TEST(PlasticLawErrors, BlocksWithTheirOwnSourceAreBlamedThere) {
  ContactSpec s = example_spec();
  s.intact.plasticity.source = {"wheat-steel.yaml", 30, "materials.wheat.contact.steel.plasticity"};
  s.intact.plasticity.lambda_p = 2.0;
  test::expect_input_error([&] { PlasticLaw(s, kSection, wheat()); },
                           "wheat-steel.yaml:30: key 'materials.wheat.contact.steel.plasticity."
                           "lambda_p': expected a value in [0, 1), got 2");
}

TEST(PlasticLawErrors, DerivedCurveNeedsAModulus) {
  ContactSpec s = example_spec();
  s.intact.loading = {};
  MaterialSpec m = wheat();
  m.youngs_modulus = 0.0;
  test::expect_input_error(
      [&] { PlasticLaw(s, kSection, m); },
      "scenario.yaml:4: key 'materials.wheat.youngs_modulus': expected a modulus > 0 (Pa) to "
      "derive the contact curve from ring theory, got 0");
}

}  // namespace
}  // namespace stemsim
