// Distribution sampling: seeded reproducibility, moments, truncation (physics.md §1).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "scenario/scenario.hpp"
#include "test_files.hpp"

namespace stemsim::test {
namespace {

struct Moments {
  double mean = 0, sd = 0, lo = 1e300, hi = -1e300;
};

Moments sample_moments(const Distribution& d, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  double sum = 0, sum2 = 0;
  Moments m;
  for (int i = 0; i < n; ++i) {
    const double x = d.sample(rng);
    sum += x;
    sum2 += x * x;
    m.lo = std::min(m.lo, x);
    m.hi = std::max(m.hi, x);
  }
  m.mean = sum / n;
  m.sd = std::sqrt(std::max(0.0, sum2 / n - m.mean * m.mean));
  return m;
}

Distribution normal(double mean, double sd) {
  Distribution d;
  d.kind = Distribution::Kind::Normal;
  d.mean = mean;
  d.sd = sd;
  return d;
}

/// The distribution a scenario reads for `outer_diameter: <yaml>`.
Distribution read_diameter(const std::string& yaml) {
  TempDir dir;
  const auto file = dir.write("d.yaml",
                              "name: d\nmaterials:\n  wheat: {wall_density: 1500, "
                              "youngs_modulus: 5e9}\nstems:\n  - material: wheat\n"
                              "    length: 0.05\n    wall_thickness: 0.0001\n"
                              "    outer_diameter: " +
                                  yaml + "\nsimulation: {duration: 1}\n");
  return read_scenario(file).stems.at(0).outer_diameter;
}

constexpr int kN = 200000;

TEST(Distribution, SameSeedSameSequence) {
  const Distribution d = normal(3.5e-3, 0.3e-3);
  std::mt19937_64 a(11), b(11), c(12);
  std::vector<double> xa, xb, xc;
  for (int i = 0; i < 100; ++i) {
    xa.push_back(d.sample(a));
    xb.push_back(d.sample(b));
    xc.push_back(d.sample(c));
  }
  EXPECT_EQ(xa, xb);
  EXPECT_NE(xa, xc);
}

TEST(Distribution, ConstantConsumesNoRandomNumbers) {
  std::mt19937_64 a(5), b(5);
  EXPECT_DOUBLE_EQ(Distribution::constant(2.5).sample(a), 2.5);
  EXPECT_EQ(a(), b());
}

TEST(Distribution, NormalMomentsWithinStatisticalTolerance) {
  const Distribution d = normal(3.5e-3, 0.3e-3);
  const Moments m = sample_moments(d, kN, 1);
  // Standard errors: sd / sqrt(n) for the mean, sd / sqrt(2 n) for the sd; allow 5 of them.
  EXPECT_NEAR(m.mean, 3.5e-3, 5 * 0.3e-3 / std::sqrt(kN));
  EXPECT_NEAR(m.sd, 0.3e-3, 5 * 0.3e-3 / std::sqrt(2.0 * kN));
  EXPECT_DOUBLE_EQ(d.nominal(), 3.5e-3);
}

TEST(Distribution, LognormalMeanAndSdAreOfTheVariable) {
  Distribution d = normal(2.0, 0.5);
  d.kind = Distribution::Kind::Lognormal;
  const Moments m = sample_moments(d, kN, 2);
  EXPECT_NEAR(m.mean, 2.0, 5 * 0.5 / std::sqrt(kN));
  EXPECT_NEAR(m.sd, 0.5, 0.01);
  EXPECT_GT(m.lo, 0.0);
  EXPECT_DOUBLE_EQ(d.lowest(), 0.0);
}

TEST(Distribution, TruncationRespectedAndNominalIsTheTruncatedMean) {
  Distribution d = normal(3.5e-3, 0.3e-3);
  d.truncated = true;
  d.min = 3.3e-3;
  d.max = 4.2e-3;
  const Moments m = sample_moments(d, kN, 3);
  EXPECT_GE(m.lo, d.min);
  EXPECT_LE(m.hi, d.max);
  EXPECT_DOUBLE_EQ(d.lowest(), 3.3e-3);
  EXPECT_DOUBLE_EQ(d.highest(), 4.2e-3);
  // Closed-form truncated mean vs brute force; the truncated mean lies above the mean here.
  EXPECT_NEAR(d.nominal(), m.mean, 5 * 0.3e-3 / std::sqrt(kN));
  EXPECT_GT(d.nominal(), 3.5e-3 + 1e-5);
}

TEST(Distribution, TruncatedLognormalNominalMatchesSampling) {
  Distribution d = normal(1.0, 0.6);
  d.kind = Distribution::Kind::Lognormal;
  d.truncated = true;
  d.min = 0.5;
  d.max = 1.5;
  const Moments m = sample_moments(d, kN, 4);
  EXPECT_GE(m.lo, 0.5);
  EXPECT_LE(m.hi, 1.5);
  EXPECT_NEAR(d.nominal(), m.mean, 5 * 0.6 / std::sqrt(kN));
}

TEST(Distribution, UniformAndEmpirical) {
  Distribution u;
  u.kind = Distribution::Kind::Uniform;
  u.min = 1.0;
  u.max = 3.0;
  const Moments mu = sample_moments(u, kN, 5);
  EXPECT_GE(mu.lo, 1.0);
  EXPECT_LT(mu.hi, 3.0);
  EXPECT_NEAR(mu.mean, 2.0, 0.01);
  EXPECT_NEAR(mu.sd, 2.0 / std::sqrt(12.0), 0.01);

  Distribution e;
  e.kind = Distribution::Kind::Empirical;
  e.values = {1.0, 2.0, 4.0};
  e.weights = {1.0, 2.0, 1.0};
  std::mt19937_64 rng(6);
  int ones = 0, twos = 0, fours = 0;
  for (int i = 0; i < kN; ++i) {
    const double x = e.sample(rng);
    ones += x == 1.0;
    twos += x == 2.0;
    fours += x == 4.0;
  }
  EXPECT_EQ(ones + twos + fours, kN);
  EXPECT_NEAR(twos / double(kN), 0.5, 0.01);
  EXPECT_NEAR(ones / double(kN), 0.25, 0.01);
  EXPECT_DOUBLE_EQ(e.nominal(), 2.25);
  EXPECT_DOUBLE_EQ(e.lowest(), 1.0);
  EXPECT_DOUBLE_EQ(e.highest(), 4.0);
}

TEST(Distribution, PhysicalNormalWithoutBoundsIsTruncatedAtZero) {
  // A wide normal of a positive quantity: about 12 % of the raw draws would be negative.
  const Distribution d = read_diameter("{dist: normal, mean: 0.0035, sd: 0.003}");
  EXPECT_TRUE(d.truncated);
  EXPECT_GT(d.lowest(), 0.0);
  const Moments m = sample_moments(d, 50000, 7);
  EXPECT_GT(m.lo, 0.0);
  EXPECT_GT(d.nominal(), 0.0035);  // cutting the negative tail raises the mean
}

TEST(Distribution, ReaderKeepsExplicitBounds) {
  const Distribution d =
      read_diameter("{dist: normal, mean: 0.0035, sd: 0.0003, min: 0.003, max: 0.004}");
  EXPECT_TRUE(d.truncated);
  EXPECT_DOUBLE_EQ(d.lowest(), 0.003);
  EXPECT_DOUBLE_EQ(d.highest(), 0.004);
  const Moments m = sample_moments(d, 50000, 8);
  EXPECT_GE(m.lo, 0.003);
  EXPECT_LE(m.hi, 0.004);
}

}  // namespace
}  // namespace stemsim::test
