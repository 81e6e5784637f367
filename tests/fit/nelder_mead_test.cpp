// The minimiser finds known minima.
#include "fit/nelder_mead.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace stemsim {
namespace {

TEST(NelderMead, Rosenbrock) {
  auto rosenbrock = [](const std::vector<double>& p) {
    return 100.0 * std::pow(p[1] - p[0] * p[0], 2) + std::pow(1.0 - p[0], 2);
  };
  const auto r = nelder_mead(rosenbrock, {-1.2, 1.0}, {0.5, 1e-14, 5000, 10});
  EXPECT_NEAR(r.x[0], 1.0, 1e-4);
  EXPECT_NEAR(r.x[1], 1.0, 1e-4);
  EXPECT_LT(r.value, 1e-8);
}

TEST(NelderMead, RespectsInfiniteWalls) {
  // Minimum of (x - 2)^2 + y^2 restricted to x <= 1 is at (1, 0).
  auto cost = [](const std::vector<double>& p) {
    if (p[0] > 1.0) return std::numeric_limits<double>::infinity();
    return std::pow(p[0] - 2.0, 2) + p[1] * p[1];
  };
  const auto r = nelder_mead(cost, {0.0, 0.5});
  EXPECT_NEAR(r.x[0], 1.0, 1e-4);
  EXPECT_NEAR(r.x[1], 0.0, 1e-4);
}

}  // namespace
}  // namespace stemsim
