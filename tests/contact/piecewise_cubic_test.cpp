// PCHIP: through the points, monotone, never overshooting; exact integral and max slope.
#include "contact/piecewise_cubic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "contact_test_support.hpp"

namespace stemsim {
namespace {

struct RandomTable {
  std::vector<double> x, y;
};

RandomTable random_monotone(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> step(1e-3, 1.0), rise(0.0, 1.0);
  std::bernoulli_distribution flat(0.25);  // flat stretches are the hard case for overshoot
  RandomTable t;
  t.x.push_back(0.0);
  t.y.push_back(0.0);
  for (int i = 1; i < n; ++i) {
    t.x.push_back(t.x.back() + step(rng));
    t.y.push_back(t.y.back() + (flat(rng) ? 0.0 : std::pow(rise(rng), 3) * 10.0));
  }
  return t;
}

TEST(Pchip, PassesThroughPointsMonotoneWithoutOvershoot) {
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 200; ++trial) {
    const RandomTable t = random_monotone(rng, 2 + trial % 12);
    const PiecewiseCubic pc = PiecewiseCubic::pchip(t.x, t.y);
    for (std::size_t i = 0; i < t.x.size(); ++i)
      EXPECT_NEAR(pc.value(t.x[i]), t.y[i], 1e-12 * (1.0 + t.y.back()));
    for (std::size_t i = 0; i + 1 < t.x.size(); ++i) {
      double previous = pc.value(t.x[i]);
      for (int k = 1; k <= 50; ++k) {
        const double xs = t.x[i] + (t.x[i + 1] - t.x[i]) * k / 50.0;
        const double v = pc.value(xs);
        EXPECT_GE(v, t.y[i] - 1e-12) << "undershoot, trial " << trial;
        EXPECT_LE(v, t.y[i + 1] + 1e-12) << "overshoot, trial " << trial;
        EXPECT_GE(v, previous - 1e-12) << "not monotone, trial " << trial;
        EXPECT_GE(pc.slope(xs), -1e-12);
        previous = v;
      }
    }
  }
}

TEST(Pchip, IsC1AtInteriorKnots) {
  const std::vector<double> x{0, 1, 2.5, 3, 5}, y{0, 1, 1.5, 4, 4.5};
  const PiecewiseCubic pc = PiecewiseCubic::pchip(x, y);
  for (std::size_t i = 1; i + 1 < x.size(); ++i) {
    const double h = 1e-7;
    EXPECT_NEAR(pc.value(x[i] + h) - pc.value(x[i]), pc.value(x[i]) - pc.value(x[i] - h), 1e-12);
  }
}

TEST(Pchip, ReproducesALineExactly) {
  const std::vector<double> x{0, 0.3, 1, 2}, y{1, 1.6, 3, 5};  // y = 1 + 2 x
  const PiecewiseCubic pc = PiecewiseCubic::pchip(x, y);
  for (double xs : {0.1, 0.5, 1.7, 3.0}) {
    EXPECT_NEAR(pc.value(xs), 1.0 + 2.0 * xs, 1e-12);
    EXPECT_NEAR(pc.slope(xs), 2.0, 1e-12);
  }
}

TEST(Pchip, IntegralMatchesSimpsonIncludingExtrapolation) {
  std::mt19937_64 rng(7);
  const RandomTable t = random_monotone(rng, 9);
  const PiecewiseCubic pc = PiecewiseCubic::pchip(t.x, t.y);
  const double end = t.x.back() * 1.3;
  for (double upper : {0.37 * end, 0.81 * end, end}) {
    const double brute = test::simpson([&](double s) { return pc.value(s); }, 0.0, upper, 200000);
    EXPECT_NEAR(pc.integral(upper), brute, 1e-8 * std::max(1.0, std::abs(brute)));
  }
}

TEST(Pchip, MaxSlopeIsTheLargestSampledSlope) {
  std::mt19937_64 rng(3);
  const RandomTable t = random_monotone(rng, 8);
  const PiecewiseCubic pc = PiecewiseCubic::pchip(t.x, t.y);
  const double limit = 0.6 * t.x.back();
  double sampled = 0.0;
  for (int k = 0; k <= 100000; ++k) sampled = std::max(sampled, pc.slope(limit * k / 100000.0));
  EXPECT_GE(pc.max_slope(limit), sampled - 1e-12);
  EXPECT_NEAR(pc.max_slope(limit), sampled, 1e-6 * sampled);
}

TEST(Pchip, LinearFirstPieceIsStraight) {
  const std::vector<double> x{0, 1, 2, 3}, y{0, 2, 5, 6};
  const PiecewiseCubic pc = PiecewiseCubic::pchip(x, y, /*linear_first_piece=*/true);
  EXPECT_NEAR(pc.value(0.25), 0.5, 1e-14);
  EXPECT_NEAR(pc.value(0.75), 1.5, 1e-14);
  EXPECT_NEAR(pc.value(2.0), 5.0, 1e-14);
}

}  // namespace
}  // namespace stemsim
