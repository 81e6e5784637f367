// The Faborode-O'Callaghan fit recovers K0, b and rho0 from a pressure-density curve made here
// with the formula P = K0/b (exp(b (rho - rho0)) - 1) (physics.md §6), within 2 %.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bulk/faborode_fit.hpp"

namespace stemsim {
namespace {

struct Curve {
  std::vector<double> rho, p;
};

/// The law written out here, not taken from the code under test.
Curve synthetic(double K0, double b, double rho0, double rho_lo, double rho_hi, int n,
                double noise = 0.0) {
  Curve c;
  for (int i = 0; i < n; ++i) {
    const double rho = rho_lo + (rho_hi - rho_lo) * i / (n - 1);
    const double p = K0 / b * (std::exp(b * (rho - rho0)) - 1.0);
    // Deterministic "noise": alternating +-noise of the local pressure.
    c.rho.push_back(rho);
    c.p.push_back(p * (1.0 + (i % 2 == 0 ? noise : -noise)));
  }
  return c;
}

void expect_recovers(double K0, double b, double rho0, const Curve& c, double tol) {
  const FaborodeFit fit = fit_faborode(c.rho, c.p);
  ASSERT_TRUE(fit.ok);
  EXPECT_NEAR(fit.K0, K0, tol * K0);
  EXPECT_NEAR(fit.b, b, tol * b);
  EXPECT_NEAR(fit.rho0, rho0, tol * rho0);
  EXPECT_GT(fit.r2, 0.99);
}

TEST(FaborodeFit, RecoversStrawLikeParameters) {
  // Straw-like: 40 kg/m^3 loose, P of a few hundred kPa at 200 kg/m^3.
  const double K0 = 300.0, b = 0.02, rho0 = 40.0;
  expect_recovers(K0, b, rho0, synthetic(K0, b, rho0, 42.0, 200.0, 60), 0.02);
}

TEST(FaborodeFit, RecoversAStifferBulkFromFewPoints) {
  const double K0 = 2.0e3, b = 0.045, rho0 = 70.0;
  expect_recovers(K0, b, rho0, synthetic(K0, b, rho0, 75.0, 160.0, 12), 0.02);
}

TEST(FaborodeFit, RecoversWithOnePercentScatter) {
  const double K0 = 300.0, b = 0.02, rho0 = 40.0;
  expect_recovers(K0, b, rho0, synthetic(K0, b, rho0, 45.0, 200.0, 80, 0.01), 0.02);
}

TEST(FaborodeFit, RefusesTooFewPoints) {
  const Curve c = synthetic(300.0, 0.02, 40.0, 45.0, 60.0, 3);
  EXPECT_FALSE(fit_faborode(c.rho, c.p).ok);
}

TEST(FaborodeFit, LoadingPartStartsAtContactAndKeepsNewMaxima) {
  // Approach (P = 0), loading with a small dip in density, unloading, and a held sample.
  const std::vector<double> rho{30, 31, 32, 33, 34, 33.5, 35, 36, 35, 34};
  const std::vector<double> p{0, 0, 0, 50, 100, 90, 160, 230, 100, 0};
  const std::vector<char> loading{1, 1, 1, 1, 1, 1, 1, 1, 1, 0};
  const std::vector<std::size_t> expected{3, 4, 6, 7};
  EXPECT_EQ(loading_samples(rho, p, loading), expected);
}

}  // namespace
}  // namespace stemsim
