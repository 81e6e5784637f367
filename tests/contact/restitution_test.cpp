// Damping from restitution: integrate 1-DOF collisions independently of the code under test
// and measure the coefficient of restitution.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "contact/damping.hpp"
#include "contact/point_laws.hpp"

namespace stemsim {
namespace {

/// A mass m hits at speed v0 (overlap x from 0). force(x, x_dot) acts against the overlap.
/// Semi-implicit (symplectic) Euler with a step 1/4000 of the contact time scale. The contact
/// ends when x returns to 0 or the force has stayed 0 with the mass receding (free flight).
double measured_restitution(const std::function<double(double, double)>& force, double m, double v0,
                            double time_scale) {
  const double dt = time_scale / 4000.0;
  double x = 0.0, v = v0;
  for (int step = 0; step < 10000000; ++step) {
    v += -force(x, v) / m * dt;
    x += v * dt;
    if (x <= 0.0) return -v / v0;
  }
  return NAN;
}

class LinearRestitution : public ::testing::TestWithParam<double> {};

TEST_P(LinearRestitution, SpringDashpotReboundsWithTheRequestedCoefficient) {
  const double e = GetParam(), k = 2.0e4, m = 3.0e-4;  // N/m, kg
  const double c = restitution_damping(e, k, m);
  EXPECT_NEAR(c, 2.0 * damping_ratio_from_restitution(e) * std::sqrt(k * m), 1e-15);
  // The classic oscillator the formula is defined for (may pull at the end).
  const double measured = measured_restitution([&](double x, double v) { return k * x + c * v; }, m,
                                               0.7, std::sqrt(m / k));
  EXPECT_NEAR(measured, e, 0.01 * e);
  // LinearLaw: same gamma.
  const LinearLaw law(k, damping_ratio_from_restitution(e));
  EXPECT_NEAR(law.damping_coefficient(m), c, 1e-12 * c);
}

TEST_P(LinearRestitution, NoAttractionVariantReboundsWithTheRequestedCoefficient) {
  const double e = GetParam(), k = 2.0e4, m = 3.0e-4;
  const double zeta = damping_ratio_from_restitution_no_attraction(e);
  const double c = 2.0 * zeta * std::sqrt(k * m);
  const LinearLaw law(k, zeta);
  const double measured = measured_restitution(
      [&](double x, double v) { return law.force(x, v, c); }, m, 0.7, std::sqrt(m / k));
  EXPECT_NEAR(measured, e, 0.01 * e);
  // Clamping raises e, so reaching the same e takes more damping.
  if (e < 1.0) {
    EXPECT_GT(zeta, damping_ratio_from_restitution(e));
  }
}

INSTANTIATE_TEST_SUITE_P(Coefficients, LinearRestitution, ::testing::Values(0.2, 0.5, 0.8, 0.95));

TEST(DampingRatio, KnownValuesAndInverse) {
  EXPECT_EQ(damping_ratio_from_restitution(1.0), 0.0);
  EXPECT_NEAR(damping_ratio_from_restitution(std::exp(-M_PI)), 1.0 / std::sqrt(2.0), 1e-15);
  for (double e : {0.1, 0.5, 0.9})
    EXPECT_NEAR(restitution_from_damping_ratio(damping_ratio_from_restitution(e)), e, 1e-14);
}

class HertzRestitution : public ::testing::TestWithParam<double> {};

TEST_P(HertzRestitution, EquationTwoReboundsWithTheRequestedCoefficient) {
  const double e = GetParam(), k = 5.0e7, m = 2.0e-4;  // N/m^1.5, kg
  const HertzLaw law(k, e);
  for (double v0 : {0.05, 1.0, 5.0}) {
    const double gamma = law.damping_coefficient(m, v0);
    const double delta_max = std::pow(5.0 * m * v0 * v0 / (4.0 * k), 0.4);
    const double measured = measured_restitution(
        [&](double x, double v) { return law.force(x, v, gamma); }, m, v0, delta_max / v0);
    EXPECT_NEAR(measured, e, 0.01 * e) << "v0 = " << v0;
  }
}

INSTANTIATE_TEST_SUITE_P(Coefficients, HertzRestitution, ::testing::Values(0.3, 0.6, 0.9));

TEST(PointLaws, StoredEnergyIsTheIntegralOfTheElasticForce) {
  const LinearLaw lin(2e4, 0.0);
  const HertzLaw hertz(5e7, 1.0);
  const double d = 1e-4;
  EXPECT_NEAR(lin.stored_energy(d), 0.5 * 2e4 * d * d, 1e-18);
  EXPECT_NEAR(hertz.stored_energy(d), 0.4 * 5e7 * std::pow(d, 2.5), 1e-18);
  const double h = 1e-10;
  EXPECT_NEAR((hertz.stored_energy(d + h) - hertz.stored_energy(d - h)) / (2 * h),
              hertz.elastic_force(d), 1e-6 * hertz.elastic_force(d));
  EXPECT_NEAR(hertz.slope(d), 1.5 * 5e7 * std::sqrt(d), 1e-9);
  EXPECT_EQ(hertz.force(1e-4, -100.0, 1e3), 0.0);  // never attractive
  EXPECT_EQ(lin.force(-1e-6, 1.0, 0.0), 0.0);
}

}  // namespace
}  // namespace stemsim
