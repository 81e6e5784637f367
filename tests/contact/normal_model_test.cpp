// The keyword registration table of normal contact models.
#include "contact/normal_model.hpp"

#include <gtest/gtest.h>

#include "contact/damping.hpp"
#include "contact_test_support.hpp"

namespace stemsim {
namespace {

TEST(NormalModels, TableDescribesEachModel) {
  ASSERT_EQ(normal_models().size(), 3u);
  ContactSpec s;
  s.source = test::contact_source();
  s.model = "plastic";
  EXPECT_TRUE(find_normal_model(s).is_line_law);
  EXPECT_EQ(find_normal_model(s).history_size, 2);
  s.model = "linear";
  EXPECT_FALSE(find_normal_model(s).is_line_law);
  EXPECT_EQ(find_normal_model(s).history_size, 0);
  s.model = "hertz";
  EXPECT_FALSE(find_normal_model(s).is_line_law);
}

TEST(NormalModels, UnknownKeywordListsTheKnownOnes) {
  ContactSpec s;
  s.source = test::contact_source();
  s.model = "jkr";
  test::expect_input_error([&] { find_normal_model(s); },
                           "wheat-steel.yaml:12: key 'materials.wheat.contact.steel.model': "
                           "expected one of linear, hertz, plastic, got 'jkr'");
}

TEST(NormalModels, FactoriesBuildTheRightLaw) {
  ContactSpec s;
  s.source = test::contact_source();
  s.model = "linear";
  s.k = 1.0e4;
  s.damping = {DampingSpec::Kind::Restitution, 0.5};
  NormalLaw law = make_normal_law(s, {}, {});
  ASSERT_TRUE(std::holds_alternative<LinearLaw>(law));
  EXPECT_NEAR(std::get<LinearLaw>(law).damping_ratio(), damping_ratio_from_restitution(0.5), 1e-15);
  s.model = "hertz";
  law = make_normal_law(s, {}, {});
  ASSERT_TRUE(std::holds_alternative<HertzLaw>(law));
  EXPECT_EQ(std::get<HertzLaw>(law).restitution(), 0.5);
  s.k = 0.0;
  test::expect_input_error([&] { make_normal_law(s, {}, {}); },
                           "wheat-steel.yaml:12: key 'materials.wheat.contact.steel.k': expected "
                           "a stiffness > 0 (N/m^1.5), got 0");
  s.model = "plastic";
  s.intact.loading.form = LoadingSpec::Form::Curve;
  s.intact.loading.curve = {9.0e6, 600, 2.0e4, 1.25e-3, 5.0e9};
  law = make_normal_law(s, {3.5e-3, 0.5e-3}, {});
  EXPECT_TRUE(std::holds_alternative<PlasticLaw>(law));
}

}  // namespace
}  // namespace stemsim
